// Resumable training state: the model file's tensors (current weights, fp32) plus optimizer
// moments and the loop position, in one safetensors file written atomically.
#pragma once

#include <filesystem>
#include <string>

#include "core/io/model_file.hpp"
#include "core/nn/optimizer.hpp"

namespace inbetween {

struct CheckpointState {
  int epochs_done = 0;      // completed epochs
  int next_batch = 0;       // minibatch to run next within epoch epochs_done + 1
  double loss_sum = 0;      // training loss summed over that epoch's finished minibatches
  double best_val_loss = 0;
  int best_epoch = 0;
  int epochs_since_best = 0;
  std::string options_json;  // the training options the checkpoint was made with
  // The weight average w̄ (TrainOptions::average_decay) in the parameter layout; empty = off.
  nn::Vector<float> weight_average;
};

Status save_checkpoint(const std::filesystem::path& path, const Model& m, const nn::Optimizer<float>& opt,
                       const CheckpointState& s);
// Loads weights into m.net (shapes must match), the optimizer state and the loop position.
Status load_checkpoint(const std::filesystem::path& path, Model& m, nn::Optimizer<float>& opt, CheckpointState& s);

}  // namespace inbetween
