// `inbetween baseline DIR...`: the classical methods' average Eq. 1 error over every window of the
// clips, in each named space, plus MPJPE (paper Table 2, INTER column, without a split): INTER and
// HERMITE with both end tangents (the measurement that chose kHermiteEnd, core/hermite.hpp).
#include <cstdio>
#include <iterator>
#include <string>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "core/hermite.hpp"
#include "core/inter.hpp"
#include "core/io/json.hpp"
#include "core/data/metrics.hpp"
#include "core/transition.hpp"

namespace inbetween::cli {

namespace {

const char* kHelp =
    "usage: inbetween baseline DIR_OR_BVH... [--frames F] [--stride 15] [--fps N] [--json]\n\n"
    "INTER (linear interpolation of global positions between x_1 and x_f) and HERMITE (a cubic\n"
    "Hermite curve per coordinate from x_1 to x_f, start tangent g_2·(f−1) for every joint, end\n"
    "tangent 'rest' = 0 or 'chord' = x_f − x_1; both are measured) on every window of F frames of\n"
    "the clips (no split). Prints the average Eq. 1 error, (1/f) Σ_t ||x̂_t − x_t||, in\n"
    "unnormalized features (cm, the paper's scale), global positions (cm) and normalized features\n"
    "(μ, σ of these windows), and the mean per-joint position error (cm).\n"
    "--json prints one object: {command, inputs, frames, stride, fps, windows,\n"
    "eq1: {features, global, normalized}, mpjpe_cm (both INTER),\n"
    "hermite: {shipped, rest: {eq1: {...}, mpjpe_cm}, chord: {...}}}.\n";

// The help with the shipped end option named (it is a constant of core/hermite.hpp).
std::string help_text() {
  return std::string(kHelp) + "Shipped HERMITE end tangent (kHermiteEnd, used by eval, generate, render): " +
         hermite_end_key(kHermiteEnd) + ".";
}

constexpr int kSpaceTotal = 3;
constexpr int kEndCount = static_cast<int>(std::size(kHermiteEnds));

// Sums over windows of one method: Eq. 1 error per space and MPJPE.
struct ErrorSums {
  double eq1[kSpaceTotal] = {};
  double mpjpe_cm = 0;
};

}  // namespace

int cmd_baseline(const Argv& argv) {
  FlagSet set("inbetween baseline", help_text());
  const DatasetFlags dataset(set, DatasetOptions{}, /*seed_and_split=*/false);
  bool json = false;
  std::vector<std::string> inputs;
  set.toggle("--json", json, "print one JSON object");
  set.positionals("DIR_OR_BVH", inputs, "folders of .bvh clips or .bvh files");
  if (auto exit = parse_flags(set, argv, "baseline")) return *exit;
  auto options = dataset.over(DatasetOptions{});
  if (!options) return usage_error("baseline", options.message());
  auto paths = input_paths(inputs);
  if (!paths) return usage_error("baseline", paths.message());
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
  const ErrorSpace spaces[kSpaceTotal] = {ErrorSpace::kFeatures, ErrorSpace::kGlobal, ErrorSpace::kNormalized};
  ErrorSums inter_sum, hermite_sum[kEndCount];
  auto add = [&](ErrorSums& sum, const JointPositions& motion, const JointPositions& truth) {
    for (int s = 0; s < kSpaceTotal; ++s)
      sum.eq1[s] += eq1_error(in_space(motion, spaces[s], &z), in_space(truth, spaces[s], &z));
    sum.mpjpe_cm += mpjpe_cm(motion, truth);
  };
  for (const auto& w : windows) {
    const JointPositions truth = window_positions(*clips, w, f);
    add(inter_sum, interpolate_linear(truth.row(0), truth.row(f - 1), f), truth);
    const TransitionKeys keys = keys_of(truth);
    for (int e = 0; e < kEndCount; ++e) add(hermite_sum[e], interpolate_hermite(keys, kHermiteEnds[e]), truth);
  }
  const double n = static_cast<double>(windows.size());
  if (json) {
    auto eq1_of = [&](const ErrorSums& sum) {
      Json eq1 = Json::object();
      for (int s = 0; s < kSpaceTotal; ++s) eq1.set(space_key(spaces[s]), sum.eq1[s] / n);
      return eq1;
    };
    Json inputs = Json::array();
    for (const auto& p : *paths) inputs.push_back(p.string());
    Json hermite = Json::object();
    hermite.set("shipped", hermite_end_key(kHermiteEnd));
    for (int e = 0; e < kEndCount; ++e) {
      Json one = Json::object();
      one.set("eq1", eq1_of(hermite_sum[e]));
      one.set("mpjpe_cm", hermite_sum[e].mpjpe_cm / n);
      hermite.set(hermite_end_key(kHermiteEnds[e]), one);
    }
    Json j = Json::object();
    j.set("command", "baseline");
    j.set("inputs", inputs);
    j.set("frames", f);
    j.set("stride", options->stride);
    j.set("fps", clips->front().fps);
    j.set("windows", n);
    j.set("eq1", eq1_of(inter_sum));
    j.set("mpjpe_cm", inter_sum.mpjpe_cm / n);
    j.set("hermite", hermite);
    std::printf("%s\n", write_json(j).c_str());
    return 0;
  }
  std::printf("INTER and HERMITE over %zu windows of f = %d frames (stride %d, %.6g fps):\n", windows.size(), f,
              options->stride, clips->front().fps);
  std::printf("  %-54s %10s", "", "INTER");
  for (int e = 0; e < kEndCount; ++e)
    std::printf(" %16s", ("HERMITE " + std::string(hermite_end_key(kHermiteEnds[e])) +
                          (kHermiteEnds[e] == kHermiteEnd ? "*" : ""))
                             .c_str());
  std::printf("\n");
  auto row = [&](const std::string& label, double inter, auto hermite_of) {
    std::printf("  %-54s %10.4f", (label + ":").c_str(), inter / n);
    for (int e = 0; e < kEndCount; ++e) std::printf(" %16.4f", hermite_of(hermite_sum[e]) / n);
    std::printf("\n");
  };
  for (int s = 0; s < kSpaceTotal; ++s)
    row("average Eq. 1 error, " + std::string(space_name(spaces[s])), inter_sum.eq1[s],
        [s](const ErrorSums& sum) { return sum.eq1[s]; });
  row("mean per-joint position error, global positions (cm)", inter_sum.mpjpe_cm,
      [](const ErrorSums& sum) { return sum.mpjpe_cm; });
  std::printf("  * shipped HERMITE end tangent (kHermiteEnd in core/hermite.hpp)\n");
  return 0;
}

}  // namespace inbetween::cli
