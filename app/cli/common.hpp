// Helpers shared by the `inbetween` subcommands: the default data folder, the dataset flags
// (--frames --stride --fps --split --seed) and error printing. Not for: any one command.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/args.hpp"
#include "core/data/dataset.hpp"
#include "core/io/model_file.hpp"
#include "core/method.hpp"

namespace inbetween::cli {

// $INBETWEEN_DATA, else the folder configured at build time (../shared/data/cmu-aclstm).
std::filesystem::path default_data_dir();

// The shipped model for a style and f: assets/models/<style>-<f>.safetensors ($INBETWEEN_MODELS
// overrides the folder).
std::filesystem::path shipped_model_path(const std::string& style, int frames);

// Flags every dataset-reading command accepts.
inline const std::set<std::string> kDatasetFlags = {"--frames", "--stride", "--fps", "--split", "--seed",
                                                    "--validation-clips", "--test-clip", "--validation-clip"};

// Reads the dataset flags into options, each absent flag keeping `base`'s value; errors name the
// flag.
Result<DatasetOptions> dataset_options(const Args& a, const DatasetOptions& base = {});

// The dataset options a model was trained with (f, stride, fps, split and its seed, named and
// validation clips, from its training config; a file-split model's stride is the default 15,
// since its held-out clips do not depend on it), then any of --stride, --fps, --split, --seed
// given; --frames is refused (f is the model's). So `eval` and `select` see the model's own
// test, validation and training clips.
Result<DatasetOptions> model_dataset_options(const ModelInfo& info, const Args& a);

// Positionals as paths; errors if none.
Result<std::vector<std::filesystem::path>> input_paths(const Args& a);

// "inbetween <command>: <message>" on stderr; returns the exit code 1.
int fail(const char* command, const std::string& message);

// A transition method named by `flag` (core/method.hpp keys or aliases, case-insensitive),
// `fallback` when absent; ground truth is refused ("flag --method: 'gt' is not one of ...").
Result<Method> method_flag(const Args& a, const char* flag, Method fallback);

const char* split_name(SplitMode s);

}  // namespace inbetween::cli
