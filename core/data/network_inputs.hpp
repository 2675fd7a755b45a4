// What the network reads for one transition, prepared the same way for training and for
// generation: the conditioning target c, INTER's frames (the residual base) and the model's
// recipe-dependent preparation (canonical facing). Not for: batching or the trainer (core/train).
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI
#include <vector>

#include "core/motion/body_frame.hpp"
#include "core/data/dataset.hpp"
#include "core/data/features.hpp"
#include "core/data/recipe.hpp"

namespace inbetween {

// How a transition is prepared for the network, from the model's recipe (shared by training and
// generation, so both see the same inputs).
struct InputPrep {
  bool canonical_facing = false;  // turn each transition so x_1 faces +Z (body_frame.hpp)
  AcrossPairs across;             // the profile joints that define the facing
  bool residual = false;          // also give the network INTER's frames (SequenceBatch::base)
};
InputPrep input_prep(const Recipe& recipe, const JointProfile& profile);

// The window's positions (f, 3J) as the network sees them: turned to face +Z when canonical.
JointPositions prepared_positions(const Dataset& d, const Window& w, const InputPrep& prep);

// The conditioning target c of one transition in normalized space (docs/artn.md).
Eigen::RowVectorXf normalized_target(const Eigen::Ref<const Eigen::RowVectorXf>& first,
                                     const Eigen::Ref<const Eigen::RowVectorXf>& last, int frames,
                                     const Normalizer& z);

// INTER's frames (Definition 3's keys, linear in global positions) in normalized features,
// (f, D): the residual base. Row 0's root slot is INTER's mean velocity (the base's row 0 is unread).
FeatureMatrix normalized_inter(const Eigen::Ref<const Eigen::RowVectorXf>& first,
                               const Eigen::Ref<const Eigen::RowVectorXf>& last, int frames, const Normalizer& z);

}  // namespace inbetween
