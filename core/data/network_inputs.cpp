// Network inputs of a transition (see network_inputs.hpp).
#include "core/data/network_inputs.hpp"

#include "core/inter.hpp"

namespace inbetween {

Eigen::RowVectorXf normalized_target(const Eigen::Ref<const Eigen::RowVectorXf>& first,
                                     const Eigen::Ref<const Eigen::RowVectorXf>& last, int frames,
                                     const Normalizer& z) {
  return z.normalize_row(target_features(first, last, frames));
}

FeatureMatrix normalized_inter(const Eigen::Ref<const Eigen::RowVectorXf>& first,
                               const Eigen::Ref<const Eigen::RowVectorXf>& last, int frames, const Normalizer& z) {
  return z.normalize(to_features(interpolate_linear(first, last, frames)));
}

InputPrep input_prep(const Recipe& recipe, const JointProfile& profile) {
  InputPrep p;
  p.canonical_facing = recipe.canonical_facing;
  p.across = across_pairs(profile);
  p.residual = recipe.residual;
  return p;
}

JointPositions prepared_positions(const Dataset& d, const Window& w, const InputPrep& prep) {
  JointPositions p = window_positions(d, w);
  return prep.canonical_facing ? turn(p, facing_turn(p.row(0), prep.across)) : p;
}

}  // namespace inbetween
