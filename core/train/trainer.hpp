// ARTN training (paper §5.2–5.3, plus the generalizing recipe of recipe.hpp): minibatches of
// 32, lr 5e-4, scheduled sampling p = 0.2, validation loss each epoch, checkpoints that resume
// exactly, NaN/Inf stop, early stopping on the validation loss. Not for: printing (the CLI draws
// the progress bar from the callbacks) or the ARTN+ index (artn_plus.hpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "core/data/dataset.hpp"
#include "core/io/model_file.hpp"
#include "core/data/recipe.hpp"
#include "core/result.hpp"

namespace inbetween {

struct TrainOptions {
  int epochs = 400;              // paper §5.3
  int batch = 32;                // paper §5.3
  double learning_rate = 5e-4;   // paper §5.3
  std::string optimizer = "adam";  // "adam" or "sgd" (plain SGD, the paper's wording)
  double momentum = 0;           // SGD only
  double clip_norm = 5.0;        // gradient-norm clip (0 = off); a guard against LSTM blow-ups
  double teacher_probability = 0.2;  // paper §5.2: p of feeding the ground truth
  std::uint64_t seed = 1;        // weights, shuffles and masks
  int threads = 1;
  int checkpoint_every = 1;      // epochs; a kill loses at most one epoch
  int patience = 0;              // stop after this many epochs without a better val loss (0 = off)
  // Polyak averaging: an exponential moving average of the weights, w̄ ← d·w̄ + (1 − d)·w after
  // every minibatch, with d = min(average_decay, (1 + t)/(10 + t)) at step t so it leaves the
  // initial weights quickly. Validation, the best model and Algorithm 1 use w̄; training goes on
  // with w. 0 = off (the weights themselves are validated and saved).
  double average_decay = 0;
  std::filesystem::path out;         // best model so far (by validation loss)
  std::filesystem::path checkpoint;  // resumable state
  std::filesystem::path log_csv;     // one row per epoch; on resume, rows after the checkpoint are dropped
  bool resume = false;
  nn::ArtnShape shape;           // feature_dim is set from the profile
  Recipe recipe = Recipe::paper();  // stored in the model; the data side (mirroring) is the dataset's
  // Non-empty: start from this model's weights and μ, σ instead of a seeded initialisation and a
  // fit (fine-tuning, e.g. a model of both styles on one style). Its width, profile and recipe
  // must be this run's.
  std::filesystem::path init_from;
  std::string style;
  std::string command_line;
  std::string training_data, licence;  // stored in the model (ModelInfo)
};

Status validate(const TrainOptions& o);

struct EpochReport {
  int epoch = 0;          // 1-based, just finished
  int epochs = 0;
  double train_loss = 0;  // mean over the epoch's minibatches (teacher mask as drawn)
  double val_loss = 0;    // free-running, over the validation windows (test when there are none)
  double best_val_loss = 0;
  int best_epoch = 0;
  double samples_per_s = 0;
  double elapsed_s = 0;   // this run
  double eta_s = 0;
};

struct BatchReport {
  int epoch = 0, epochs = 0, batch = 0, batches = 0;
  double loss = 0, samples_per_s = 0;
};

struct TrainCallbacks {
  std::function<void(const BatchReport&)> on_batch;
  std::function<void(const EpochReport&)> on_epoch;
  std::function<void(const std::string&)> on_message;
};

enum class TrainOutcome { kFinished, kEarlyStopped, kInterrupted };

struct TrainSummary {
  TrainOutcome outcome = TrainOutcome::kFinished;
  int epochs_done = 0;
  int best_epoch = 0;
  double best_val_loss = 0;
};

// Trains on d.augmented, validates on d.validation_or_test() with the recipe's loss. In residual
// mode the untrained network (= INTER) is epoch 0: a run no epoch of which beats it keeps it. `stop` (set by Ctrl-C) makes it checkpoint after
// the current minibatch and return kInterrupted. A non-finite loss returns an error and leaves the
// last good checkpoint and model untouched.
Result<TrainSummary> train(const Dataset& d, const JointProfile& profile, const TrainOptions& o,
                           const TrainCallbacks& cb, const std::atomic<bool>* stop);

}  // namespace inbetween
