// ARTN training (paper §5.2–5.3, plus the generalizing recipe of recipe.hpp): minibatches of
// 32, lr 5e-4, scheduled sampling p = 0.2, validation loss each epoch, checkpoints that resume
// exactly, NaN/Inf stop, early stopping on the validation loss. Not for: printing (the CLI draws
// the progress bar from the callbacks) or the ARTN+ index (artn_plus.hpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>
#include <string>

#include "core/data/dataset.hpp"
#include "core/io/model_file.hpp"
#include "core/data/network_inputs.hpp"
#include "core/data/recipe.hpp"
#include "core/nn/batch.hpp"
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
  // What a minibatch holds when the step is taken (after the gather and the teacher mask, before
  // forward_backward): epoch and batch 0-based, ids[0 … B) the training sequences (fixed length:
  // rows of the sequence set; variable length: windows, cut as the batch's frames say). For
  // tests that compare other consumers of the data (the export) with the trainer's own.
  std::function<void(int epoch, int batch, const int* ids, const nn::SequenceBatch<float>&)> on_train_batch;
  // Each validation minibatch as the loss is taken, in order (once per validation).
  std::function<void(const nn::SequenceBatch<float>&)> on_validation_batch;
};

enum class TrainOutcome { kFinished, kEarlyStopped, kInterrupted };

struct TrainSummary {
  TrainOutcome outcome = TrainOutcome::kFinished;
  int epochs_done = 0;
  int best_epoch = 0;
  double best_val_loss = 0;
};

// What train() sets up before its first step, shared with the export of its data
// (core/train/export.hpp) so that both prepare the same sequences: the model description with
// μ, σ fitted as train() fits them, the network's shape, the input preparation and the start
// model of --init-from.
struct TrainingPlan {
  ModelInfo info;
  nn::ArtnShape shape;
  InputPrep prep;
  bool variable = false;  // d.options.min_frames > 0: cuts of every length, a time-to-arrival table
  std::optional<Model> start;
};
Result<TrainingPlan> plan_training(const Dataset& d, const JointProfile& profile, const TrainOptions& o);

// The untrained model as train() starts it: seeded initialisation, d1.2 zero in residual mode,
// or the --init-from weights.
Model initial_model(const TrainingPlan& plan, const TrainOptions& o);

// The loss settings of `recipe` on a batch (docs/artn.md "Loss"): kind and weights w (D) from σ.
void set_loss(const Recipe& recipe, const Normalizer& z, nn::SequenceBatch<float>& batch);

// The trainer's randomness, all derived from (seed, epoch, batch) with epoch and batch 0-based:
// the epoch's order of the training sequences, the seed of a variable-length batch's cuts
// (draw_cuts) and that of its teacher mask (nn::draw_teacher_mask).
std::vector<int> epoch_order(int n, std::uint64_t seed, int epoch);
std::uint64_t cut_seed(std::uint64_t seed, int epoch, int batch);
std::uint64_t teacher_mask_seed(std::uint64_t seed, int epoch, int batch);

// Trains on d.augmented, validates on d.validation_or_test() with the recipe's loss. In residual
// mode the untrained network (= INTER) is epoch 0: a run no epoch of which beats it keeps it. `stop` (set by Ctrl-C) makes it checkpoint after
// the current minibatch and return kInterrupted. A non-finite loss returns an error and leaves the
// last good checkpoint and model untouched.
Result<TrainSummary> train(const Dataset& d, const JointProfile& profile, const TrainOptions& o,
                           const TrainCallbacks& cb, const std::atomic<bool>* stop);

}  // namespace inbetween
