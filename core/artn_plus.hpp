// ARTN+ frame selection (paper §4, Algorithm 1): the switch index in [f/2, f] with the lowest
// average Eq. 1 error over the training animations. One ARTN pass per animation; the
// interpolated tails for every candidate index are cheap. Not for: generation (transition.hpp).
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/data/dataset.hpp"
#include "core/data/metrics.hpp"
#include "core/io/model_file.hpp"

namespace inbetween {

// The hand-over blends select_and_store_index chooses among (ModelInfo::artn_plus_blend,
// transition.hpp artn_plus_from_artn): fractions of the frames after the index; never 0, the
// paper's hard switch, which only the paper's recipe keeps.
inline constexpr double kBlendCandidates[] = {0.25, 0.5, 0.75, 1.0};
inline constexpr int kBlendCount = 4;

struct FrameSelection {
  int index = 0;                      // 1-based, f/2 ≤ index ≤ f
  std::vector<double> average_error;  // per candidate trans = f/2 + k, in `space` (hard switch)
  // Per candidate trans, the average error of each kBlendCandidates hand-over at that index.
  std::vector<std::array<double, kBlendCount>> blend_error;
  ErrorSpace space = ErrorSpace::kNormalized;
  double seconds = 0;                 // wall time of the selection
  int animations = 0;
};

// Algorithm 1 over `windows` of d (the original training windows). The error is Eq. 1 in
// normalized features, î vs i, as the algorithm writes it.
FrameSelection select_frame_index(const Model& m, const Dataset& d, const std::vector<Window>& windows,
                                  ErrorSpace space = ErrorSpace::kNormalized);

// The lengths at which a variable-length model's index is chosen (ModelInfo::artn_plus_indices;
// other lengths interpolate the switch fraction): the shortest, 10, 15, 20, 25, 30, 40, 45, 50,
// 60, 75, 90, 120 frames inside the range, and the longest.
std::vector<int> selection_lengths(int shortest, int longest);

// Loads the model file, selects (paper recipe: on d.train in normalized features; any other recipe:
// on d.validation when there is one, in unnormalized features), writes the index back
// (atomically), reports; a variable-length model gets one index per selection_lengths. pin_root, when given, first sets the recipe's root pinning, so the index
// is chosen for the motion the model will generate; both are written together.
Result<FrameSelection> select_and_store_index(const std::filesystem::path& model_path, const Dataset& d, int threads,
                                              const std::function<void(const std::string&)>& say,
                                              std::optional<bool> pin_root = std::nullopt);

}  // namespace inbetween
