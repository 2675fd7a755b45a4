// fp16 drift measurements (see half_precision.hpp).
#include "core/data/half_precision.hpp"

#include <algorithm>
#include <cmath>

#include "core/data/features.hpp"
#include "core/io/half.hpp"
#include "core/transition.hpp"

namespace inbetween {

namespace {

// Accumulates the difference of two ARTN motions (f, 3J) of the same window.
struct DriftSum {
  HalfDrift d;
  double sum = 0;
  size_t count = 0;
  void add(const Normalizer& z, const JointPositions& a, const JointPositions& b) {
    const FeatureMatrix na = z.normalize(to_features(a)), nb = z.normalize(to_features(b));
    const auto diff = (na.bottomRows(na.rows() - 1) - nb.bottomRows(nb.rows() - 1)).cwiseAbs();
    d.max_abs_normalized = std::max(d.max_abs_normalized, static_cast<double>(diff.maxCoeff()));
    sum += diff.cast<double>().sum();
    count += static_cast<size_t>(diff.size());
    d.max_global_cm = std::max(d.max_global_cm, static_cast<double>((a - b).cwiseAbs().maxCoeff()));
    ++d.windows;
  }
  HalfDrift result() {
    d.mean_abs_normalized = count ? sum / static_cast<double>(count) : 0;
    return d;
  }
};

}  // namespace

Model with_half_weights(const Model& m) {
  Model h = m;
  float* p = h.net.params().data();
  for (size_t i = 0; i < h.net.params().size(); ++i) p[i] = half_to_float(float_to_half(p[i]));
  return h;
}

Model with_bf16_weights(const Model& m) {
  Model b = m;
  float* p = b.net.params().data();
  for (size_t i = 0; i < b.net.params().size(); ++i) p[i] = round_to_bf16(p[i]);
  return b;
}

HalfDrift measure_drift(const Model& exact, const Model& candidate, const Dataset& d,
                        const std::vector<Window>& windows) {
  std::vector<JointPositions> reference(windows.size());
  for_each_artn_window(exact, d, windows, [&](size_t n, const JointPositions&, const TransitionKeys&,
                                              const JointPositions& artn) { reference[n] = artn; });
  DriftSum s;
  for_each_artn_window(candidate, d, windows, [&](size_t n, const JointPositions&, const TransitionKeys&,
                                                  const JointPositions& artn) {
    s.add(exact.info.normalizer, reference[n], artn);
  });
  return s.result();
}

HalfDrift measure_snapshot_drift(const Model& m, const Dataset& d, const std::vector<Window>& windows) {
  TransitionGenerator exact(m), half(m, nn::InferencePrecision::kHalf);
  DriftSum s;
  std::vector<JointPositions> a, b;
  for (const Window& w : windows) {
    const TransitionKeys k = keys_of(window_positions(d, w));
    exact.artn({k}, a);
    half.artn({k}, b);
    s.add(m.info.normalizer, a.front(), b.front());
  }
  return s.result();
}

}  // namespace inbetween
