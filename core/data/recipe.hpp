// The training recipe a model was made with: what its outputs mean and how its inputs are
// prepared (residual on INTER, loss space, canonical facing, mirroring, weight decay). Stored in
// the model file (metadata "recipe") so generation, eval and the studio prepare inputs exactly as
// training did. Not for: options that leave the model's meaning alone (epochs, lr, batch).
#pragma once

#include <string>
#include <vector>

#include "core/io/json.hpp"
#include "core/result.hpp"

namespace inbetween {

// The space the training loss is measured in (the metric of Table 2 is Eq. 1 on unnormalized
// features, in cm).
enum class LossSpace {
  kNormalized,  // MSE on z-scored features, the paper's (every coordinate weighs the same)
  kFeatures,    // MSE on unnormalized features: weights σ_d² / mean σ² (cm², rescaled)
  kEq1,         // Eq. 1 itself: the mean over frames of the frame's error norm in cm
};

const char* loss_space_name(LossSpace s);  // "normalized", "features", "eq1"
Result<LossSpace> parse_loss_space(const std::string& name);

struct Recipe {
  // î_{t+1} = INTER's frame t+1 + D1(h_t) (docs/artn.md "Residual on interpolation"); the last
  // decoder layer starts at zero, so the untrained network is INTER.
  bool residual = false;
  LossSpace loss = LossSpace::kNormalized;
  // Each transition is turned about the vertical axis so that x_1 faces +Z (body_frame.hpp),
  // generated there and turned back: the model never sees a heading.
  bool canonical_facing = false;
  // Training windows are also used mirrored left/right (body_frame.hpp).
  bool mirror = false;
  // AdamW's decoupled weight decay λ (0 = off).
  double weight_decay = 0;
  // Time-warp augmentation: every training clip is also used played s× as fast for each speed
  // factor s here (resampled linearly, dataset.hpp time_warped); empty = off. Validation and test
  // clips are never warped.
  std::vector<double> time_warp;
  // ARTN's root path is bent so that its frame f lands on x_f's root (transition.hpp
  // pin_root_path); the pose relative to the root stays the network's. Applied when generating
  // (so also by Algorithm 1 and eval), not seen by the training loss.
  bool pin_root = false;

  static Recipe paper();         // everything off: the paper's protocol
  static Recipe generalizing();  // the default of `inbetween train` (README "Generalization")
  bool operator==(const Recipe&) const = default;
};

// The recipe without the fields that leave what the weights mean alone: time warps (they only add
// training data) and root pinning (it only bends the generated path). Two models whose meanings
// are equal can be fine-tuned one from the other.
Recipe weights_meaning(Recipe r);

// A usable time-warp speed factor: finite, in [0.25, 4] and not 1.
bool valid_time_warp(double speed);

Json recipe_json(const Recipe& r);
// Errors name `where` and the field. Absent fields keep the paper's value.
Result<Recipe> recipe_from_json(const Json& j, const std::string& where);

}  // namespace inbetween
