// Evaluation of INTER, ARTN and ARTN+ on a set of windows (paper §6): per-animation Eq. 1 errors
// over whole transitions (Table 2) and from the ARTN+ index to f (Table 3), in every named space,
// and per-frame error curves (Figures 5, 6). Not for: printing or plotting (app/cli/cmd_eval.cpp).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/dataset.hpp"
#include "core/metrics.hpp"
#include "core/model_file.hpp"

namespace inbetween {

enum class Method { kInter = 0, kArtn = 1, kArtnPlus = 2 };
inline constexpr std::array<Method, 3> kMethods = {Method::kInter, Method::kArtn, Method::kArtnPlus};
inline constexpr std::array<ErrorSpace, 3> kSpaces = {ErrorSpace::kFeatures, ErrorSpace::kGlobal,
                                                      ErrorSpace::kNormalized};
const char* method_name(Method m);  // "INTER", "ARTN", "ARTN+"
const char* method_key(Method m);   // "inter", "artn", "artnplus"

// One test animation: errors[space][method] over the whole transition and over index … f.
struct AnimationErrors {
  Window window;
  std::string source;  // clip file
  double whole[3][3] = {};
  double tail[3][3] = {};
  double mpjpe_cm[3] = {};
  // Per-frame error e_t (the paper's Figures 5–6), [space][method](f).
  std::array<std::array<Eigen::VectorXf, 3>, 3> curve;
};

struct Evaluation {
  int frames = 0;
  int index = 0;  // ARTN+ index used (1-based)
  std::vector<AnimationErrors> animations;
  // Averages over animations: [space][method].
  double whole[3][3] = {};
  double tail[3][3] = {};
  double mpjpe_cm[3] = {};
};

// Runs the three methods on every window (batched ARTN) and measures them.
Evaluation evaluate(const Model& m, const Dataset& d, const std::vector<Window>& windows);

}  // namespace inbetween
