// `inbetween convert --model M --out OUT [--dtype f16|f32] [DIR...]`: rewrites a model file with
// fp16 (or fp32) weights after measuring, on real windows, how far fp16 weights move ARTN's
// outputs (they must stay within 1e-3 normalized of fp32). Also reports the fp16 inference snapshot that
// the studio's live regeneration uses. Refuses to write an fp16 file outside the tolerance.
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
    "difference of the generated frames in normalized features (and the largest in cm). Above\n"
    "1e-3 normalized it writes nothing and exits 1, unless --force. It also prints the same\n"
    "measurement for the fp16 inference snapshot (live regeneration in the studio).\n";

void print_drift(const char* what, const HalfDrift& d) {
  std::printf("  %-26s max |d| %.2e normalized (mean %.2e), max %.4f cm over %zu windows: %s 1e-3\n", what,
              d.max_abs_normalized, d.mean_abs_normalized, d.max_global_cm, d.windows,
              d.within_tolerance() ? "within" : "OUTSIDE");
}

}  // namespace

int cmd_convert(const Argv& argv) {
  auto parsed = Args::parse(argv, {"--model", "--out", "--dtype", "--stride"}, {"--help", "--force"});
  if (!parsed) return fail("convert", parsed.message());
  const Args& a = *parsed;
  if (a.has("--help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (!a.get("--model")) return fail("convert", "--model is required");
  if (!a.get("--out")) return fail("convert", "--out is required");
  const std::string dtype = a.get_or("--dtype", "f16");
  if (dtype != "f16" && dtype != "f32") return fail("convert", "flag --dtype: '" + dtype + "' is not one of f16, f32");
  auto stride = a.get_int("--stride", 15, 1, 100000);
  if (!stride) return fail("convert", stride.message());
  auto model = load_model(*a.get("--model"));
  if (!model) return fail("convert", model.message());
  const std::filesystem::path out = *a.get("--out");

  if (dtype == "f16") {
    std::vector<std::filesystem::path> paths(a.positionals().begin(), a.positionals().end());
    if (paths.empty()) paths.push_back(default_data_dir() / model->info.style);
    auto clips = load_clips(paths, model->info.profile);
    if (!clips) return fail("convert", clips.message());
    DatasetOptions o;
    o.frames = model->info.frames;
    o.stride = static_cast<int>(*stride);
    o.fps = model->info.fps;  // windows at the model's frame rate, as training saw them
    const Dataset d = make_dataset(std::move(*clips), o);
    const std::vector<Window> windows = all_windows(d.clips, o.frames, o.stride);
    if (windows.empty()) return fail("convert", "the clips have no window of f = " + std::to_string(o.frames) + " frames");
    std::printf("convert %s: fp16 against fp32 ARTN, every window (stride %ld) of %zu clips\n",
                a.get("--model")->c_str(), *stride, d.clips.size());
    const HalfDrift file = measure_drift(*model, with_half_weights(*model), d, windows);
    print_drift("fp16 weights (file):", file);
    print_drift("fp16 inference snapshot:", measure_snapshot_drift(*model, d, windows));
    std::fflush(stdout);
    if (!file.within_tolerance() && !a.has("--force"))
      return fail("convert", "fp16 weights move the outputs by more than 1e-3 normalized; nothing written (--force writes anyway)");
  }
  if (auto s = save_model(out, *model, dtype == "f16" ? DType::kF16 : DType::kF32); !s) return fail("convert", s.message());
  std::printf("wrote %s (%s weights, %.1f MB)\n", out.string().c_str(), dtype.c_str(),
              static_cast<double>(std::filesystem::file_size(out)) / 1e6);
  return 0;
}

}  // namespace inbetween::cli
