// `inbetween baseline DIR...`: INTER's average Eq. 1 error over every window of the clips, in
// each named space, plus MPJPE (paper Table 2, INTER column, without a split).
#include <cstdio>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "core/inter.hpp"
#include "core/json.hpp"
#include "core/metrics.hpp"

namespace inbetween::cli {

namespace {

const char* kHelp =
    "usage: inbetween baseline DIR_OR_BVH... [--frames F] [--stride 15] [--fps N] [--json]\n\n"
    "INTER (linear interpolation of global positions between x_1 and x_f) on every window of F\n"
    "frames of the clips (no split). Prints the average Eq. 1 error, (1/f) Σ_t ||x̂_t − x_t||, in\n"
    "unnormalized features (cm, the paper's scale), global positions (cm) and normalized features\n"
    "(μ, σ of these windows), and the mean per-joint position error (cm).\n"
    "--json prints one object: {command, inputs, frames, stride, fps, windows,\n"
    "eq1: {features, global, normalized}, mpjpe_cm}.\n";

}  // namespace

int cmd_baseline(const Argv& argv) {
  auto parsed = Args::parse(argv, kDatasetFlags, {"--json", "--help"});
  if (!parsed) return fail("baseline", parsed.message());
  const Args& a = *parsed;
  if (a.has("--help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (a.has("--split") || a.has("--seed")) return fail("baseline", "--split and --seed do not apply: every window is used");
  auto options = dataset_options(a);
  if (!options) return fail("baseline", options.message());
  auto paths = input_paths(a);
  if (!paths) return fail("baseline", paths.message());
  auto clips = load_clips(*paths, cmu_aclstm_22_names());
  if (!clips) return fail("baseline", clips.message());
  if (options->fps > 0)
    for (auto& c : *clips) c = resample(c, options->fps);
  const int f = options->frames;
  const auto windows = all_windows(*clips, f, options->stride);
  if (windows.empty()) return fail("baseline", "no window of " + std::to_string(f) + " frames fits in these clips");

  std::vector<FeatureMatrix> truth_features;
  for (const auto& w : windows) truth_features.push_back(to_features(window_positions(*clips, w, f)));
  const Normalizer z = Normalizer::fit(truth_features);
  double sum[3] = {0, 0, 0}, mpjpe = 0;
  const ErrorSpace spaces[3] = {ErrorSpace::kFeatures, ErrorSpace::kGlobal, ErrorSpace::kNormalized};
  for (const auto& w : windows) {
    const JointPositions truth = window_positions(*clips, w, f);
    const JointPositions inter = interpolate_linear(truth.row(0), truth.row(f - 1), f);
    for (int s = 0; s < 3; ++s)
      sum[s] += eq1_error(in_space(inter, spaces[s], &z), in_space(truth, spaces[s], &z));
    mpjpe += mpjpe_cm(inter, truth);
  }
  const double n = static_cast<double>(windows.size());
  if (a.has("--json")) {
    Json inputs = Json::array();
    for (const auto& p : *paths) inputs.push_back(p.string());
    Json eq1 = Json::object();
    for (int s = 0; s < 3; ++s) eq1.set(space_key(spaces[s]), sum[s] / n);
    Json j = Json::object();
    j.set("command", "baseline");
    j.set("inputs", inputs);
    j.set("frames", f);
    j.set("stride", options->stride);
    j.set("fps", clips->front().fps);
    j.set("windows", n);
    j.set("eq1", eq1);
    j.set("mpjpe_cm", mpjpe / n);
    std::printf("%s\n", write_json(j).c_str());
    return 0;
  }
  std::printf("INTER over %zu windows of f = %d frames (stride %d, %.6g fps):\n", windows.size(), f, options->stride,
              clips->front().fps);
  for (int s = 0; s < 3; ++s)
    std::printf("  average Eq. 1 error, %-28s %10.4f\n", (std::string(space_name(spaces[s])) + ":").c_str(), sum[s] / n);
  std::printf("  mean per-joint position error, %-20s %10.4f\n", "global positions (cm):", mpjpe / n);
  return 0;
}

}  // namespace inbetween::cli
