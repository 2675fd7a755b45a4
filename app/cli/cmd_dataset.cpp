// `inbetween dataset DIR...`: Table-1 counts (paper §6) for the given clips; with --export, the
// training data of `inbetween train` for the same flags (cmd_train.cpp).
#include <cstdio>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/cli/rig_input.hpp"
#include "core/data/any_rig_clips.hpp"
#include "core/io/json.hpp"

namespace inbetween::cli {

namespace {

const char* kHelp =
    "usage: inbetween dataset DIR_OR_BVH... [--frames F] [--stride 15] [--fps N] [--split window|file]\n"
    "                         [--seed S] [--json]\n\n"
    "Cuts every clip into windows of F frames (default 30) every --stride frames (Δ = 15), splits\n"
    "them 90/10 with the seed (--split window: the paper's protocol; file: whole clips, so no frame\n"
    "is shared) and augments the training windows ×4 by quarter turns about the vertical axis.\n"
    "Prints the counts of the paper's Table 1. --fps resamples (default: native rate).\n"
    "--json prints one object: {command, inputs, clips, frames_total, fps, frames, stride, split,\n"
    "seed, windows, train, augmented, test}.\n"
    "--export OUTDIR takes every flag of `inbetween train` instead and writes the sequences it would\n"
    "train on (see `inbetween dataset --export --help`).";

}  // namespace

int cmd_dataset(const Argv& argv) {
  for (const auto& a : argv)
    if (a == "--export" || a.rfind("--export=", 0) == 0) return cmd_dataset_export(argv);
  FlagSet set("inbetween dataset", kHelp);
  const DatasetFlags dataset(set, DatasetOptions{});
  const RigFlags rig(set);
  bool json = false;
  std::vector<std::string> inputs;
  set.toggle("--json", json, "print one JSON object");
  set.positionals("DIR_OR_BVH", inputs, "folders of .bvh clips or .bvh files");
  if (auto exit = parse_flags(set, argv, "dataset")) return *exit;
  auto options = dataset.over(DatasetOptions{});
  if (!options) return usage_error("dataset", options.message());
  auto paths = input_paths(inputs);
  if (!paths) return usage_error("dataset", paths.message());
  auto profile = profile_for_inputs(*paths, cmu_aclstm_22_names());
  if (!profile) return fail("dataset", profile.message());
  auto clips = read_rig_inputs(*paths, *profile, rig);
  if (!clips) return fail("dataset", clips.message());
  if (auto s = check_named_clips(*clips, *options); !s) return fail("dataset", s.message());
  const Dataset d = make_dataset(std::move(*clips), *options);
  const double fps = d.clips.empty() ? 0 : d.clips.front().fps;
  long resampled_frames = 0;
  for (const auto& c : d.clips) resampled_frames += c.frame_count();

  if (json) {
    Json inputs = Json::array();
    for (const auto& p : *paths) inputs.push_back(p.string());
    Json j = Json::object();
    j.set("command", "dataset");
    j.set("inputs", inputs);
    j.set("clips", static_cast<double>(d.clips.size()));
    j.set("frames_total", static_cast<double>(resampled_frames));
    j.set("fps", fps);
    j.set("frames", d.options.frames);
    j.set("stride", d.options.stride);
    j.set("split", split_name(d.options.split));
    j.set("seed", static_cast<double>(d.options.seed));
    j.set("windows", d.window_count());
    j.set("train", static_cast<double>(d.train.size()));
    j.set("augmented", static_cast<double>(d.augmented.size()));
    j.set("validation", static_cast<double>(d.validation.size()));
    j.set("test", static_cast<double>(d.test.size()));
    j.set("min_frames", d.options.min_frames);
    std::printf("%s\n", write_json(j).c_str());
    return 0;
  }
  std::printf("%zu clips, %ld frames at %.6g fps; windows of f = %d frames (%.3g s), stride %d, %s-level split, seed %llu\n",
              d.clips.size(), resampled_frames, fps, d.options.frames, d.options.frames / fps, d.options.stride,
              split_name(d.options.split), static_cast<unsigned long long>(d.options.seed));
  std::printf("\n| windows | training set | augmented training set | validation set | test set |\n|---:|---:|---:|---:|---:|\n");
  std::printf("| %zu | %zu | %zu | %zu | %zu |\n", d.train.size() + d.validation.size() + d.test.size(), d.train.size(),
              d.augmented.size(), d.validation.size(), d.test.size());
  return 0;
}

}  // namespace inbetween::cli
