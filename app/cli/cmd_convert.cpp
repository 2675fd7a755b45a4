// `inbetween convert --model M --out OUT [--dtype f16|f32] [DIR...]`: rewrites a model file with
// fp16 (or fp32) weights after measuring, on real windows, how far fp16 weights move ARTN's
// outputs (every joint must stay within 0.05 cm of fp32). Also reports bf16 weights and the fp16
// inference snapshot that the studio's live regeneration uses. Refuses to write an fp16 file
// outside the tolerance.
#include <cstdio>
#include <filesystem>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "core/data/half_precision.hpp"

namespace inbetween::cli {

namespace {

const char* kHelp =
    "usage: inbetween convert --model MODEL.safetensors --out OUT.safetensors [--dtype f16|f32]\n"
    "                         [DIR_OR_BVH...] [--stride N] [--force]\n\n"
    "Writes the model with its weights stored as f16 (default) or f32. Before writing f16 it runs\n"
    "ARTN with the fp32 and the fp16-rounded weights on every window of the given clips (default:\n"
    "the model's style folder under the data directory) and prints the largest and mean absolute\n"
    "difference of the generated frames in normalized features and the largest in cm (after the\n"
    "inverse feature transform). At 0.05 cm or more it writes nothing and exits 1, unless --force.\n"
    "It also prints the same measurement for bf16 weights and for the fp16 inference snapshot\n"
    "(live regeneration in the studio).";

void print_drift(const char* what, const HalfDrift& d) {
  std::printf("  %-26s max |d| %.2e normalized (mean %.2e), max %.4f cm over %zu windows: %s %.2f cm\n", what,
              d.max_abs_normalized, d.mean_abs_normalized, d.max_global_cm, d.windows,
              d.within_tolerance() ? "within" : "OUTSIDE", kExactToleranceCm);
}

}  // namespace

int cmd_convert(const Argv& argv) {
  FlagSet set("inbetween convert", kHelp);
  std::string model_path, out_path, dtype = "f16";
  int stride = 15;
  bool force = false;
  std::vector<std::string> inputs;
  set.text("--model", model_path, "M.safetensors", "the model to rewrite");
  set.text("--out", out_path, "OUT.safetensors", "where to write it");
  set.choice("--dtype", dtype, {"f16", "f32"}, "how the weights are stored");
  set.whole("--stride", stride, 1, 100000, "frames between the windows of the drift measurement");
  set.toggle("--force", force, "write f16 even when the drift is outside the tolerance");
  set.positionals("DIR_OR_BVH", inputs, "clips of the drift measurement (default: the model's style folder)");
  if (auto exit = parse_flags(set, argv, "convert")) return *exit;
  if (model_path.empty()) return usage_error("convert", "--model is required");
  if (out_path.empty()) return usage_error("convert", "--out is required");
  auto model = load_model(model_path);
  if (!model) return fail("convert", model.message());
  const std::filesystem::path out = out_path;

  if (dtype == "f16") {
    std::vector<std::filesystem::path> paths(inputs.begin(), inputs.end());
    if (paths.empty()) paths.push_back(default_data_dir() / model->info.style);
    auto clips = load_clips(paths, model->info.profile);
    if (!clips) return fail("convert", clips.message());
    DatasetOptions o;
    o.frames = model->info.frames;
    o.stride = stride;
    o.fps = model->info.fps;  // windows at the model's frame rate, as training saw them
    const Dataset d = make_dataset(std::move(*clips), o);
    const std::vector<Window> windows = all_windows(d.clips, o.frames, o.stride);
    if (windows.empty()) return fail("convert", "the clips have no window of f = " + std::to_string(o.frames) + " frames");
    std::printf("convert %s: fp16 against fp32 ARTN, every window (stride %d) of %zu clips\n", model_path.c_str(),
                stride, d.clips.size());
    const HalfDrift file = measure_drift(*model, with_half_weights(*model), d, windows);
    print_drift("fp16 weights (file):", file);
    print_drift("bf16 weights (comparison):", measure_drift(*model, with_bf16_weights(*model), d, windows));
    print_drift("fp16 inference snapshot:", measure_snapshot_drift(*model, d, windows));
    std::fflush(stdout);
    if (!file.within_tolerance() && !force)
      return fail("convert", "fp16 weights move a joint by 0.05 cm or more; nothing written (--force writes anyway)");
  }
  if (auto s = save_model(out, *model, dtype == "f16" ? DType::kF16 : DType::kF32); !s) return fail("convert", s.message());
  std::printf("wrote %s (%s weights, %.1f MB)\n", out.string().c_str(), dtype.c_str(),
              static_cast<double>(std::filesystem::file_size(out)) / 1e6);
  return 0;
}

}  // namespace inbetween::cli
