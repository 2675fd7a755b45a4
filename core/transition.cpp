// INTER / ARTN / ARTN+ generation (see transition.hpp).
#include "core/transition.hpp"

#include "core/motion/foot_cleanup.hpp"

#include <algorithm>
#include <array>
#include <cassert>

#include "core/hermite.hpp"
#include "core/inter.hpp"
#include "core/slerp.hpp"

namespace inbetween {

TransitionKeys keys_of(const JointPositions& w) {
  assert(w.rows() >= 2);
  TransitionKeys k;
  k.first = w.row(0);
  k.last = w.row(w.rows() - 1);
  k.root_velocity = (w.row(1).head<3>() - w.row(0).head<3>()).transpose();
  k.frames = static_cast<int>(w.rows());
  return k;
}

namespace {

// Every method's frames of `t` with its name.
std::array<std::pair<Method, JointPositions*>, 5> method_frames(Transition& t) {
  return {{{Method::kInter, &t.inter}, {Method::kHermite, &t.hermite}, {Method::kSlerp, &t.slerp},
           {Method::kArtn, &t.artn}, {Method::kArtnPlus, &t.artn_plus}}};
}

}  // namespace

JointPositions artn_plus_from_artn(const JointPositions& artn, const Eigen::Ref<const Eigen::RowVectorXf>& last,
                                   int index, double blend) {
  const int f = static_cast<int>(artn.rows());
  assert(index >= 1 && index <= f && blend >= 0 && blend <= 1);
  JointPositions out = artn;
  if (index >= f) return out;
  const JointPositions tail = interpolate_linear(artn.row(index - 1), last, f - index + 1);
  const double window = blend * (f - index);  // W frames after the index
  if (window <= 0) {
    out.bottomRows(f - index + 1) = tail;
    return out;
  }
  for (int k = 0; k <= f - index; ++k) {  // row index − 1 + k, t = index + k (1-based)
    const double u = std::min(1.0, k / window);
    const float s = static_cast<float>(u * u * (3 - 2 * u));
    out.row(index - 1 + k) = (1 - s) * artn.row(index - 1 + k) + s * tail.row(k);
  }
  out.row(f - 1) = last;  // exactly, whatever the rounding of s
  return out;
}

void pin_root_path(JointPositions& motion, const Eigen::Ref<const Eigen::RowVectorXf>& last) {
  const Eigen::Index f = motion.rows(), D = motion.cols();
  assert(last.size() == D && D % 3 == 0);
  if (f < 3) return;
  const Eigen::RowVector3f miss = last.head<3>() - motion.row(f - 1).head<3>();  // cm
  for (Eigen::Index t = 2; t < f; ++t) {  // 0-based rows: x_1 and x_2 stay
    const Eigen::RowVector3f shift = miss * (static_cast<float>(t - 1) / static_cast<float>(f - 2));
    for (Eigen::Index j = 0; j < D; j += 3) motion.row(t).segment<3>(j) += shift;
  }
}

TransitionGenerator::TransitionGenerator(const Model& model, nn::InferencePrecision precision)
    : model_(model), prep_(input_prep(model.info.recipe, model.info.profile)) {
  // Even in float the snapshot pays: panels stream in one pass per step (bench_infer: ~1.4× at B = 1).
  ws_.snapshot_inference_weights(model.net, precision);
}

void TransitionGenerator::artn(const std::vector<TransitionKeys>& keys, std::vector<JointPositions>& out) {
  const int B = static_cast<int>(keys.size());
  out.resize(B);
  if (B == 0) return;
  const int f = keys.front().frames, D = model_.net.shape().feature_dim;
  const Normalizer& z = model_.info.normalizer;
  first_.resize(D, B);
  target_.resize(D, B);
  out_.resize(D, static_cast<Eigen::Index>(f) * B);
  if (prep_.residual) base_.resize(D, static_cast<Eigen::Index>(f) * B);
  turns_.resize(B);
  for (int b = 0; b < B; ++b) {
    const TransitionKeys& k = keys[b];
    assert(k.frames == f && k.first.size() == D && k.last.size() == D);
    // The keys as the network sees them: turned to face +Z under the canonical-facing recipe.
    turns_[b] = prep_.canonical_facing ? facing_turn(k.first, prep_.across) : VerticalTurn{};
    const Eigen::RowVectorXf first = turn(k.first, turns_[b]), last = turn(k.last, turns_[b]);
    const Eigen::Vector3f g2 = turns_[b].apply(k.root_velocity);
    // i_1 = normalized [g_1 = g_2 of Definition 3, joints relative to the root of x_1].
    Eigen::RowVectorXf x1(D);
    for (int j = 3; j < D; j += 3) x1.segment<3>(j) = first.segment<3>(j) - first.head<3>();
    x1.head<3>() = g2.transpose();
    first_.col(b) = z.normalize_row(x1).transpose();
    target_.col(b) = normalized_target(first, last, f, z).transpose();
    if (prep_.residual) {
      const FeatureMatrix base = normalized_inter(first, last, f, z);
      for (int t = 0; t < f; ++t) base_.col(static_cast<Eigen::Index>(t) * B + b) = base.row(t).transpose();
    }
  }
  if (prep_.residual)
    model_.net.generate(first_, target_, base_, f, ws_, out_);
  else
    model_.net.generate(first_, target_, f, ws_, out_);
  for (int b = 0; b < B; ++b) {
    FeatureMatrix i(f, D);
    for (int t = 0; t < f; ++t) i.row(t) = out_.col(static_cast<Eigen::Index>(t) * B + b).transpose();
    const Eigen::Vector3f root = turns_[b].apply(keys[b].first.head<3>().transpose());
    out[b] = turn(from_features(z.denormalize(i), root), turns_[b].inverse());
    if (model_.info.recipe.pin_root) pin_root_path(out[b], keys[b].last);
  }
}

Transition TransitionGenerator::generate(const TransitionKeys& keys, int index, bool clean_feet) {
  Transition t;
  t.inter = interpolate_linear(keys.first, keys.last, keys.frames);
  t.hermite = interpolate_hermite(keys);
  t.slerp = slerp_profile_positions(model_.info.profile, keys.first, keys.last, keys.frames);
  std::vector<JointPositions> artn;
  this->artn({keys}, artn);
  t.artn = std::move(artn.front());
  if (index <= 0) {
    const int stored = artn_plus_index_for(model_.info, keys.frames);
    index = stored > 0 ? stored : keys.frames;
  }
  t.index = std::clamp(index, 2, keys.frames);
  t.artn_plus = artn_plus_from_artn(t.artn, keys.last, t.index, model_.info.artn_plus_blend);
  if (clean_feet) clean_transition_feet(t, model_.info.profile, model_.info.fps);
  for (auto [method, m] : method_frames(t)) arrive_with_key_velocities(method, *m, keys, model_.info.fps);
  return t;
}

void arrive_with_key_velocities(Method method, JointPositions& motion, const TransitionKeys& keys, double fps,
                                double window_s, bool every_length) {
  const int f = static_cast<int>(motion.rows());
  if (!keys.velocities.any() || f < 3 || !(every_length || key_velocity_applies(method, (f - 1) / fps))) return;
  // ARTN's own last frame is a prediction near x_f (ARTN+'s too at index f) and its first x_1
  // turned to the canonical facing and back: both land on the keys exactly, as in a splice.
  if (method == Method::kArtn || method == Method::kArtnPlus) motion.row(0) = keys.first, motion.row(f - 1) = keys.last;
  motion = match_key_velocities(motion, keys.velocities, key_velocity_window_frames(fps, f, window_s));
}

void clean_transition_feet(Transition& t, const JointProfile& profile, double fps) {
  for (auto [method, m] : method_frames(t))
    if (m->rows() >= 3)
      *m = clean_foot_contacts(*m, profile, fps, foot_cleanup_default(method, static_cast<int>(m->rows())));
}

void for_each_artn_window(const Model& m, const Dataset& d, const std::vector<Window>& windows,
                          const WindowVisitor& visit) {
  constexpr size_t kBatch = 32;  // one network pass per 32 windows
  TransitionGenerator gen(m);
  std::vector<TransitionKeys> keys;
  std::vector<JointPositions> truths, artn;
  for (size_t start = 0; start < windows.size(); start += kBatch) {
    keys.clear();
    truths.clear();
    for (size_t n = start; n < std::min(windows.size(), start + kBatch); ++n) {
      truths.push_back(window_positions(d, windows[n]));
      keys.push_back(keys_of(truths.back()));
    }
    gen.artn(keys, artn);
    for (size_t b = 0; b < keys.size(); ++b) visit(start + b, truths[b], keys[b], artn[b]);
  }
}

}  // namespace inbetween
