// Helpers shared by the `inbetween` subcommands: flag parsing with the CLI's exit codes, the
// dataset flags (--frames --stride --fps --split --seed and the held-out clips), the method flag,
// the default data and model folders, error printing. Not for: any one command.
#pragma once

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/commands.hpp"
#include "app/flags/flag_set.hpp"
#include "core/data/dataset.hpp"
#include "core/io/model_file.hpp"
#include "core/transition.hpp"
#include "core/method.hpp"

namespace inbetween::cli {

using flags::FlagSet;

// $INBETWEEN_DATA, else the folder configured at build time (../shared/data/cmu-aclstm).
std::filesystem::path default_data_dir();

// The shipped model for a style and f: assets/models/<style>-<f>.safetensors ($INBETWEEN_MODELS
// overrides the folder).
std::filesystem::path shipped_model_path(const std::string& style, int frames);
// The shipped general model (every length 5–60 frames at 30 fps, the studio's default).
std::filesystem::path shipped_general_model_path();
// A frame rate as printed in messages: 30, 120, 29.97.
std::string fps_text(double fps);

// Parses a command's flags. nullopt: go on. Otherwise the exit code: 0 after printing --help on
// stdout, 2 after printing "inbetween <command>: <error naming the flag>" on stderr.
std::optional<int> parse_flags(FlagSet& set, const Argv& argv, const char* command);

// "inbetween <command>: <message>" on stderr; returns 1 (a file or data error).
int fail(const char* command, const std::string& message);
// The same for a wrong or missing flag; returns 2, as a parse error does.
int usage_error(const char* command, const std::string& message);

// "flag --start: 800 is out of range [0, 700]" unless min <= value <= max; for ranges known only
// once the input is read (a clip's frame count).
Status check_range(const char* flag, long value, long min, long max);

// The flags every dataset-reading command accepts, declared once; each keeps the value of
// `defaults` unless given.
class DatasetFlags {
 public:
  // `seed_and_split` = false for commands that use every window (baseline): giving --split or
  // --seed is refused with the reason. Commands whose f comes from a model use of_model().
  DatasetFlags(FlagSet& set, const DatasetOptions& defaults, bool seed_and_split = true);
  // `base` with every given flag on top; errors name the flag.
  Result<DatasetOptions> over(DatasetOptions base) const;
  // The dataset options a model was trained with (f, stride, fps, split and its seed, named and
  // validation clips, from its training config; a file-split model's stride is the default 15,
  // since its held-out clips do not depend on it), then any flag given; --frames is refused (f is
  // the model's). So `eval` and `select` see the model's own test, validation and training clips.
  // as_trained: the training stride for every clip, as training built its dataset (`select`
  // reruns Algorithm 1 on the same windows as `train`).
  Result<DatasetOptions> of_model(const ModelInfo& info, bool as_trained = false) const;
  bool given(const char* flag) const { return set_.given(flag); }

 private:
  FlagSet& set_;
  bool seed_and_split_;
  int frames_, min_frames_, stride_, validation_clips_;
  double fps_;
  long seed_;
  std::string split_, test_clip_, validation_clip_;
};

// Declares a transition-method flag (core/method.hpp keys or aliases, case-insensitive; ground
// truth refused). `text` holds the default key before parse; method_named(text) after it.
CLI::Option* method_flag(FlagSet& set, const char* flag, std::string& text, const std::string& help);
Method method_named(const std::string& text);

// The positionals as paths; errors if none.
Result<std::vector<std::filesystem::path>> input_paths(const std::vector<std::string>& inputs);

const char* split_name(SplitMode s);

// --handover hard|blend: ARTN+'s switch from the network to the interpolation (core/transition.hpp
// artn_plus_from_artn). Default: the model's (its stored artn_plus_blend; 0 = hard). hard: the
// paper's switch; blend: the model's blend, or kDefaultBlend for a model that stores none.
struct HandoverFlag {
  static constexpr double kDefaultBlend = 0.5;
  explicit HandoverFlag(FlagSet& set);
  void apply(Model& m) const;
  std::string mode;  // "" = the model's
};

// --key-velocity clip|none: with keys from a clip, every method leaves x_1 and arrives at x_f with
// the clip's velocity (its frames just outside the span; core/key_velocity.hpp), so the transition
// spliced into the clip does not jump at the keys. Default clip; none: the paper's keys only.
void declare_key_velocity(FlagSet& set, std::string& mode);  // binds --key-velocity to `mode`
struct KeyVelocityFlag {
  explicit KeyVelocityFlag(FlagSet& set) { declare_key_velocity(set, mode); }
  bool clip() const { return mode != "none"; }
  // Keys from clip_keys: their velocities kept (clip) or cleared (none).
  void apply(TransitionKeys& keys) const;
  std::string mode = "clip";
};

// --feet default|none: the foot-contact clean-up (core/motion/foot_cleanup.hpp) with each method's
// default options (foot_cleanup_default: where it lowers skate without raising Eq. 1 by more than
// 2 % on the validation takes), or none. Default: default.
void declare_feet(FlagSet& set, std::string& mode);
struct FeetFlag {
  explicit FeetFlag(FlagSet& set) { declare_feet(set, mode); }
  bool clean() const { return mode != "none"; }
  std::string mode = "default";
};

}  // namespace inbetween::cli
