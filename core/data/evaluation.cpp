// INTER / HERMITE / ARTN / ARTN+ evaluation over windows (see evaluation.hpp).
#include "core/data/evaluation.hpp"

#include "core/hermite.hpp"
#include "core/inter.hpp"
#include "core/transition.hpp"

namespace inbetween {

Evaluation evaluate(const Model& m, const Dataset& d, const std::vector<Window>& windows) {
  Evaluation ev;
  const int f = d.options.frames;
  ev.frames = f;
  const int stored = artn_plus_index_for(m.info, f);  // per length for a variable-length model
  ev.index = stored > 0 ? stored : f;
  const Normalizer& z = m.info.normalizer;
  for_each_artn_window(m, d, windows, [&](size_t n, const JointPositions& truth_pos, const TransitionKeys& keys,
                                          const JointPositions& artn) {
    AnimationErrors a;
    a.window = windows[n];
    a.source = d.clips[a.window.clip].source;
    JointPositions motions[kMethodCount];  // each (f, 3J), global cm, in kMethods order
    for (int k = 0; k < kMethodCount; ++k) {
      switch (kMethods[k]) {
        case Method::kInter: motions[k] = interpolate_linear(keys.first, keys.last, f); break;
        case Method::kHermite: motions[k] = interpolate_hermite(keys); break;
        case Method::kArtn: motions[k] = artn; break;
        case Method::kArtnPlus: motions[k] = artn_plus_from_artn(artn, keys.last, ev.index); break;
        case Method::kGroundTruth: motions[k] = truth_pos; break;  // not in kMethods
      }
    }
    for (int s = 0; s < kSpaceCount; ++s) {
      const FeatureMatrix truth = in_space(truth_pos, kSpaces[s], &z);
      for (int k = 0; k < kMethodCount; ++k) {
        const FeatureMatrix pred = in_space(motions[k], kSpaces[s], &z);
        a.whole[s][k] = eq1_error(pred, truth);
        a.tail[s][k] = eq1_error(pred, truth, ev.index - 1, f - 1);  // Table 3: j = index … f
        a.curve[s][k] = frame_errors(pred, truth);
      }
    }
    for (int k = 0; k < kMethodCount; ++k) a.mpjpe_cm[k] = mpjpe_cm(motions[k], truth_pos);
    ev.animations.push_back(std::move(a));
  });
  const double n = std::max<size_t>(1, ev.animations.size());
  for (const auto& a : ev.animations)
    for (int k = 0; k < kMethodCount; ++k) {
      for (int s = 0; s < kSpaceCount; ++s) {
        ev.whole[s][k] += a.whole[s][k] / n;
        ev.tail[s][k] += a.tail[s][k] / n;
      }
      ev.mpjpe_cm[k] += a.mpjpe_cm[k] / n;
    }
  return ev;
}

}  // namespace inbetween
