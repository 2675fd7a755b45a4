// The training data of a run written out for another trainer (tools/torch_train.py, PyTorch DDP):
// exactly the sequences train() builds for the same dataset and options, in the network's
// normalized units, as safetensors shards of bounded size plus a JSON manifest, and the untrained
// model file (weights, μ, σ, profile, recipe, configuration) the other trainer starts from and
// writes back. Not for: training (trainer.hpp) or the counts of `inbetween dataset`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "core/train/trainer.hpp"

namespace inbetween {

inline constexpr const char* kExportFormat = "inbetween-training-export/1";

struct ExportOptions {
  std::filesystem::path dir;                  // created if missing; existing shards are replaced
  std::int64_t shard_bytes = 256ll << 20;     // at most this many bytes of tensors per shard
  // The trainer's schedule of epochs 0 … epochs − 1: variable length, its batches (cuts and
  // lengths drawn as train() draws them, each with its teacher mask), which a longer run reuses
  // in turn; fixed length (the set is written once), each epoch's order and masks.
  int epochs = 10;
  std::string command;                        // stored in the manifest
};

struct ExportSummary {
  int shards = 0;
  std::int64_t train_sequences = 0;  // fixed: the set's size; variable: epochs × batches × B
  std::int64_t validation_sequences = 0;
  std::int64_t bytes = 0;            // tensor bytes over every shard
};

// Layout (manifest.json names every file and group; docs in README "Training at scale"):
//   init.safetensors          the untrained model (initial_model), a loadable model file
//   common.safetensors        norm.mean, norm.std (D), loss.weight (D; w of the loss, ones for w = 1)
//   shard-NNNNN.safetensors   groups: <g>.truth (n, L, D) i_1 … i_L, <g>.target (n, D) c,
//                             <g>.base (n, L, D) INTER's frames (residual recipe only),
//                             <g>.tta (L − 1) I32, the lstm.tta row of each step, and
//                             <g>.teacher_mask (n, L) U8, train()'s mask (variable, training only);
//                             fixed length: schedule.<e>.order (N) I32, train()'s epoch_order, and
//                             schedule.<e>.teacher_mask (batches, B, f) U8, its masks.
// Train groups of a fixed-length run are consecutive rows of the sequence set (train() shuffles
// them with epoch_order); a variable-length run's are its minibatches, one group per (epoch,
// batch). Validation groups are the minibatches of train()'s validation loss, in its order.
Result<ExportSummary> export_training_data(const Dataset& d, const JointProfile& profile, const TrainOptions& o,
                                           const ExportOptions& e,
                                           const std::function<void(const std::string&)>& say = {});

}  // namespace inbetween
