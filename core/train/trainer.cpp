// The training loop (see trainer.hpp). Everything random is derived from (seed, epoch, batch), so
// a run resumed from a checkpoint produces the same weights as an uninterrupted one.
#include "core/train/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <optional>

#include "core/io/json.hpp"
#include "core/nn/optimizer.hpp"
#include "core/nn/threads.hpp"
#include "core/random.hpp"
#include "core/train/checkpoint.hpp"
#include "core/train/sampled_sequences.hpp"
#include "core/train/sequence_set.hpp"

namespace inbetween {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Seeds of the epoch's shuffle and of one minibatch's teacher mask.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  SplitMix64 r(seed ^ (a * 0x9E3779B97F4A7C15ull) ^ (b * 0xC2B2AE3D27D4EB4Full));
  r.next();
  return r.next();
}


// Free-running loss over every sequence of the set, in minibatches of B (last one smaller), with
// the loss settings of `batch` (set_loss), which is also the gather buffer.
double validation_loss(const nn::Artn<float>& net, const SequenceSet& set, int B, nn::ArtnWorkspace<float>& ws,
                       nn::SequenceBatch<float>& batch, const TrainCallbacks& cb) {
  if (set.size() == 0) return 0;
  std::vector<int> ids(set.size());
  std::iota(ids.begin(), ids.end(), 0);
  double sum = 0;
  for (int start = 0; start < set.size(); start += B) {
    const int n = std::min(B, set.size() - start);
    set.gather(ids.data() + start, n, batch);
    if (cb.on_validation_batch) cb.on_validation_batch(batch);
    sum += static_cast<double>(net.loss_only(batch, nn::Feedback::kFreeRunning, ws)) * n;
  }
  return sum / set.size();
}

// The same over the validation cuts of a variable-length run: consecutive cuts of one length
// make a minibatch (at most B), the mean over every cut.
double validation_loss(const nn::Artn<float>& net, const SampledSequences& set, const std::vector<Cut>& cuts, int B,
                       nn::ArtnWorkspace<float>& ws, nn::SequenceBatch<float>& batch, const TrainCallbacks& cb) {
  if (cuts.empty()) return 0;
  double sum = 0;
  for (size_t start = 0; start < cuts.size();) {
    size_t n = 1;
    while (start + n < cuts.size() && n < static_cast<size_t>(B) && cuts[start + n].frames == cuts[start].frames) ++n;
    set.gather(cuts.data() + start, static_cast<int>(n), batch);
    if (cb.on_validation_batch) cb.on_validation_batch(batch);
    sum += static_cast<double>(net.loss_only(batch, nn::Feedback::kFreeRunning, ws)) * static_cast<double>(n);
    start += n;
  }
  return sum / static_cast<double>(cuts.size());
}

// Every k-th window so that at most `most` remain (the normalizer of a large variable-length run
// is fitted on a thinned set: consecutive windows overlap almost entirely).
std::vector<Window> thinned(const std::vector<Window>& windows, size_t most) {
  if (windows.size() <= most) return windows;
  std::vector<Window> kept;
  const size_t step = (windows.size() + most - 1) / most;
  for (size_t k = 0; k < windows.size(); k += step) kept.push_back(windows[k]);
  return kept;
}
constexpr size_t kNormalizerWindows = 20000;

// With a weight average (TrainOptions::average_decay), exchanges the network's parameters and
// w̄ (a swap of two buffers): called before validation and again after it.
void swap_average(nn::Artn<float>& net, nn::Vector<float>& average) {
  if (average.size() > 0) net.params().values().swap(average);
}

// w̄ ← d·w̄ + (1 − d)·w with d = min(decay, (1 + t)/(10 + t)), t = optimizer steps taken.
void update_average(nn::Vector<float>& average, const nn::Vector<float>& weights, double decay, std::int64_t t) {
  const double d = std::min(decay, (1.0 + static_cast<double>(t)) / (10.0 + static_cast<double>(t)));
  average += static_cast<float>(1 - d) * (weights - average);
}

// The data rows of a training log whose epoch (first column) is at most `epochs_done`. A missing
// or unreadable log gives no rows.
std::vector<std::string> log_rows_up_to(const std::filesystem::path& csv, int epochs_done) {
  std::vector<std::string> rows;
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line)) return rows;  // header
  while (std::getline(in, line)) {
    const int epoch = std::atoi(line.c_str());
    if (epoch >= 1 && epoch <= epochs_done) rows.push_back(line);
  }
  return rows;
}

Json options_json(const TrainOptions& o, const DatasetOptions& d) {
  Json j = Json::object();
  j.set("epochs", o.epochs);
  j.set("batch", o.batch);
  j.set("learning_rate", o.learning_rate);
  j.set("optimizer", o.optimizer);
  j.set("momentum", o.momentum);
  j.set("clip_norm", o.clip_norm);
  j.set("teacher_probability", o.teacher_probability);
  j.set("seed", static_cast<double>(o.seed));
  j.set("threads", o.threads);
  j.set("patience", o.patience);
  j.set("frames", d.frames);
  if (d.min_frames != 0) j.set("min_frames", d.min_frames);
  j.set("stride", d.stride);
  j.set("fps", d.fps);
  j.set("split", d.split == SplitMode::kWindow ? "window" : d.split == SplitMode::kFile ? "file" : "take");
  j.set("split_seed", static_cast<double>(d.seed));
  j.set("augment", d.augment);
  // Fields of the generalizing recipe, written only when they differ from the paper's so that
  // checkpoints of paper runs resume as before.
  if (!d.mirror_map.empty()) j.set("mirror", true);
  if (d.validation_clips != 0) j.set("validation_clips", d.validation_clips);
  if (!d.test_clip.empty()) j.set("test_clip", d.test_clip);
  if (!d.validation_clip.empty()) j.set("validation_clip", d.validation_clip);
  if (!(o.recipe == Recipe::paper())) j.set("recipe", recipe_json(o.recipe));
  if (!o.init_from.empty()) j.set("init_from", o.init_from.filename().string());
  if (o.average_decay > 0) j.set("average_decay", o.average_decay);
  return j;
}

}  // namespace

std::vector<int> epoch_order(int n, std::uint64_t seed, int epoch) {
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  SplitMix64 rng(mix_seed(seed, static_cast<std::uint64_t>(epoch), 0xE90C));
  for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  return order;
}

std::uint64_t cut_seed(std::uint64_t seed, int epoch, int batch) {
  return mix_seed(seed ^ 0xC075ull, static_cast<std::uint64_t>(epoch) + 1, static_cast<std::uint64_t>(batch) + 1);
}

std::uint64_t teacher_mask_seed(std::uint64_t seed, int epoch, int batch) {
  return mix_seed(seed, static_cast<std::uint64_t>(epoch) + 1, static_cast<std::uint64_t>(batch) + 1);
}

// Unnormalized error e_d = σ_d ê_d: w = σ² for Eq. 1, σ²/mean(σ²) for the weighted MSE.
void set_loss(const Recipe& recipe, const Normalizer& z, nn::SequenceBatch<float>& batch) {
  const Eigen::VectorXf var = z.std.transpose().array().square();
  switch (recipe.loss) {
    case LossSpace::kNormalized:
      batch.loss = nn::LossKind::kSquared;
      batch.loss_weight.resize(0);
      break;
    case LossSpace::kFeatures:
      batch.loss = nn::LossKind::kSquared;
      batch.loss_weight = var / var.mean();
      break;
    case LossSpace::kEq1:
      batch.loss = nn::LossKind::kFrameNorm;
      batch.loss_weight = var;
      break;
  }
}

Status validate(const TrainOptions& o) {
  if (o.epochs < 1) return Error{"--epochs must be at least 1"};
  if (o.batch < 1 || o.batch > 4096) return Error{"--batch must be in [1, 4096]"};
  if (!(o.learning_rate > 0) || !std::isfinite(o.learning_rate)) return Error{"--lr must be positive"};
  if (o.optimizer != "adam" && o.optimizer != "sgd") return Error{"--optimizer must be adam or sgd"};
  if (o.momentum < 0 || o.momentum >= 1) return Error{"--momentum must be in [0, 1)"};
  if (o.clip_norm < 0) return Error{"--clip must be ≥ 0"};
  if (o.teacher_probability < 0 || o.teacher_probability > 1) return Error{"--teacher-p must be in [0, 1]"};
  if (o.threads < 1 || o.threads > 256) return Error{"--threads must be in [1, 256]"};
  if (o.checkpoint_every < 1) return Error{"--checkpoint-every must be at least 1"};
  if (o.patience < 0) return Error{"--patience must be ≥ 0"};
  if (!(o.average_decay >= 0 && o.average_decay < 1)) return Error{"--average must be in [0, 1)"};
  if (o.out.empty()) return Error{"--out is required"};
  return Status::ok();
}

Result<TrainingPlan> plan_training(const Dataset& d, const JointProfile& profile_names, const TrainOptions& o) {
  const int f = d.options.frames;
  const bool variable = d.options.min_frames > 0;
  // Model description: profile with rest offsets from the first clip's skeleton is supplied by
  // the caller (profile_names carries offsets already); μ, σ from the augmented training windows.
  ModelInfo info;
  info.style = o.style;
  info.training_data = o.training_data;
  info.licence = o.licence;
  info.frames = f;
  info.min_frames = d.options.min_frames;
  info.fps = d.clips.empty() ? 120.0 : d.clips.front().fps;
  info.optimizer = o.optimizer;
  info.training_command = o.command_line;
  info.training_config = write_json(options_json(o, d.options));
  info.data_fingerprint = fingerprint(d.clips, d.options);
  info.profile = profile_names;
  info.recipe = o.recipe;
  const InputPrep prep = input_prep(o.recipe, profile_names);
  info.normalizer = fit_normalizer(d, variable ? thinned(d.augmented, kNormalizerWindows) : d.augmented, prep);
  nn::ArtnShape shape = o.shape;
  shape.feature_dim = profile_names.feature_dim();
  shape.tta = variable ? f - 1 : 0;
  std::optional<Model> start;
  if (!o.init_from.empty()) {
    auto loaded = load_model(o.init_from);
    if (!loaded) return Error{"--init-from: " + loaded.message()};
    const nn::ArtnShape& s = loaded->net.shape();
    const std::string where = "--init-from " + o.init_from.string() + ": ";
    if (s.feature_dim != shape.feature_dim || s.hidden != shape.hidden || s.encoder != shape.encoder ||
        s.dec1 != shape.dec1 || s.dec2 != shape.dec2)
      return Error{where + "width " + std::to_string(s.hidden) + " differs from this run's " + std::to_string(shape.hidden) +
                   " (pass the same --hidden)"};
    if (s.tta != shape.tta)
      return Error{where + "its time-to-arrival table has " + std::to_string(s.tta) + " rows, this run's " +
                   std::to_string(shape.tta) + " (pass the --frames and --min-frames it was trained with)"};
    if (loaded->info.profile.joint_names != profile_names.joint_names)
      return Error{where + "its profile " + loaded->info.profile.name + " is not this run's " + profile_names.name};
    // The recipe fixes what the weights mean (time warps and root pinning do not).
    if (!(weights_meaning(loaded->info.recipe) == weights_meaning(o.recipe)))
      return Error{where + "its recipe " + write_json(recipe_json(loaded->info.recipe)) + " differs from this run's " +
                   write_json(recipe_json(o.recipe))};
    info.normalizer = loaded->info.normalizer;  // the weights expect the inputs they were trained on
    start = std::move(*loaded);
  }

  TrainingPlan plan;
  plan.info = std::move(info);
  plan.shape = shape;
  plan.prep = prep;
  plan.variable = variable;
  plan.start = std::move(start);
  return plan;
}

Model initial_model(const TrainingPlan& plan, const TrainOptions& o) {
  Model model{plan.info, nn::Artn<float>(plan.shape)};
  nn::Artn<float>& net = model.net;
  net.init(o.seed);
  if (plan.start) {
    net.params().values() = plan.start->net.params().values();
  } else if (o.recipe.residual) {
    // The last decoder layer starts at zero: the untrained network is INTER (epoch 0).
    net.params().matrix(net.ids().d1_2_w).setZero();
    net.params().vector(net.ids().d1_2_b).setZero();
  }
  return model;
}

Result<TrainSummary> train(const Dataset& d, const JointProfile& profile_names, const TrainOptions& o,
                           const TrainCallbacks& cb, const std::atomic<bool>* stop) {
  if (auto s = validate(o); !s) return Error{s.message()};
  if (d.augmented.size() < static_cast<size_t>(o.batch))
    return Error{"only " + std::to_string(d.augmented.size()) + " training windows: fewer than one minibatch of " +
                 std::to_string(o.batch)};
  auto say = [&](const std::string& m) {
    if (cb.on_message) cb.on_message(m);
  };
  nn::set_threads(o.threads);
  const int f = d.options.frames, B = o.batch;
  // Variable length (README "The general model"): cuts of every length in [min_frames, f], the
  // network told the time to arrival (ArtnShape::tta).
  const bool variable = d.options.min_frames > 0;

  auto planned = plan_training(d, profile_names, o);
  if (!planned) return Error{planned.message()};
  TrainingPlan& plan = *planned;
  ModelInfo& info = plan.info;
  const InputPrep& prep = plan.prep;
  const std::optional<Model>& start = plan.start;

  const auto t_prep = Clock::now();
  std::optional<SequenceSet> train_set, val_set;  // fixed length: precomputed
  std::optional<SampledSequences> train_cuts, val_cuts;  // variable length: cut on the fly
  std::vector<Cut> val_list;
  if (variable) {
    train_cuts.emplace(d, d.augmented, info.normalizer, prep);
    val_cuts.emplace(d, d.validation_or_test(), info.normalizer, prep);
    val_list = validation_cuts(val_cuts->size(), d.options.min_frames, f);
  } else {
    train_set.emplace(d, d.augmented, info.normalizer, prep);
    val_set.emplace(d, d.validation_or_test(), info.normalizer, prep);
  }
  const int n_train = variable ? train_cuts->size() : train_set->size();
  const int n_val = variable ? val_cuts->size() : val_set->size();
  if (n_val == 0)
    return Error{"no validation windows: early stopping needs held-out windows (a file split needs at least two "
                 "clips, three with a validation clip; or use --split window)"};
  say("prepared " + std::to_string(n_train) + " training and " + std::to_string(n_val) + " validation " +
      (variable ? "windows of " + std::to_string(f) + " frames, cut to " + std::to_string(d.options.min_frames) + "–" +
                      std::to_string(f) + " frames,"
                : "sequences of " + std::to_string(f) + " frames") +
      " in " + std::to_string(seconds_since(t_prep)).substr(0, 4) + " s");

  Model model = initial_model(plan, o);
  nn::Artn<float>& net = model.net;
  nn::Optimizer<float> opt(o.optimizer == "adam" ? nn::OptimizerKind::kAdam : nn::OptimizerKind::kSgd,
                           net.params().size(), static_cast<float>(o.learning_rate), static_cast<float>(o.momentum));
  opt.set_weight_decay(static_cast<float>(o.recipe.weight_decay));

  CheckpointState state;
  if (o.resume) {
    auto loaded = load_checkpoint(o.checkpoint, model, opt, state);
    if (!loaded) return Error{loaded.message()};
    if (model.info.data_fingerprint != info.data_fingerprint)
      return Error{o.checkpoint.string() + ": checkpoint was made on other data or dataset options (fingerprint differs)"};
    if (state.options_json != info.training_config) {
      // Epoch count and thread count may change on resume; nothing else may. Every key of either
      // side is compared: options written only when set (the recipe of a non-paper run,
      // min_frames, mirroring, …) are absent on the other side when they were not set there.
      auto a = parse_json(state.options_json);
      auto b = parse_json(info.training_config);
      if (!a || !b || !a->is_object() || !b->is_object())
        return Error{o.checkpoint.string() + ": its training options cannot be read, so a resume cannot be checked"};
      std::vector<std::string> keys;
      for (const Json* side : {&*a, &*b})
        for (const auto& [key, value] : side->as_object())
          if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
      for (const std::string& key : keys) {
        if (key == "epochs" || key == "threads" || key == "patience") continue;
        if (key == "average_decay") continue;  // checked below, with the weight average's own message
        const Json* there = a->find(key);
        const Json* now = b->find(key);
        if (there && now && *there == *now) continue;
        return Error{o.checkpoint.string() + ": option " + key + " differs from the checkpoint (" +
                     (there ? write_json(*there) : std::string("not set")) + " there, " +
                     (now ? write_json(*now) : std::string("not set")) + " now)"};
      }
    }
    model.info.training_config = info.training_config;
    model.info.training_command = info.training_command;
    if ((o.average_decay > 0) != (state.weight_average.size() > 0))
      return Error{o.checkpoint.string() + (o.average_decay > 0 ? ": checkpoint has no weight average (it was made without --average)"
                                                                : ": checkpoint has a weight average: resume with its --average")};
    say("resumed from " + o.checkpoint.string() + " at epoch " + std::to_string(state.epochs_done + 1) + ", batch " +
        std::to_string(state.next_batch + 1));
  } else {
    state.best_val_loss = std::numeric_limits<double>::infinity();
    if (o.average_decay > 0) state.weight_average = net.params().values();
  }

  std::ofstream log;
  if (!o.log_csv.empty()) {
    // On resume, keep the rows of the epochs the checkpoint holds: a run killed after its last
    // checkpoint logged epochs that will now run again, and they must not appear twice.
    std::vector<std::string> kept;
    if (o.resume) kept = log_rows_up_to(o.log_csv, state.epochs_done);
    log.open(o.log_csv, std::ios::trunc);
    if (!log) return Error{o.log_csv.string() + ": cannot open the training log for writing"};
    log << "epoch,train_loss,val_loss,best_val_loss,samples_per_s,elapsed_s\n";
    for (const auto& row : kept) log << row << '\n';
    log << std::flush;
  }

  nn::ArtnWorkspace<float> ws, val_ws;
  nn::SequenceBatch<float> batch, val_batch;  // sized (and given their base) by SequenceSet::gather
  set_loss(o.recipe, info.normalizer, batch);
  set_loss(o.recipe, info.normalizer, val_batch);
  auto validate_now = [&]() {
    return variable ? validation_loss(net, *val_cuts, val_list, B, val_ws, val_batch, cb)
                    : validation_loss(net, *val_set, B, val_ws, val_batch, cb);
  };
  if (!o.resume && (o.recipe.residual || start)) {
    // Epoch 0: INTER itself (or the starting model); later epochs must beat it to replace it.
    const double val0 = validate_now();
    if (!std::isfinite(val0)) return Error{"validation loss of the untrained network is not finite"};
    state.best_val_loss = val0;
    state.best_epoch = 0;
    model.info.best_epoch = 0;
    model.info.val_loss = val0;
    if (auto s = save_model(o.out, model); !s) return Error{s.message()};
    say(std::string(start ? "epoch 0 (the --init-from model)" : "epoch 0 (INTER, the untrained residual network)") +
        ": val " + std::to_string(val0));
  }
  const int batches = n_train / B;  // the remainder is dropped; shuffles differ per epoch
  const auto t_run = Clock::now();
  long samples_run = 0;
  TrainSummary summary;
  summary.outcome = TrainOutcome::kFinished;

  auto save_state = [&](const CheckpointState& s) -> Status {
    model.info.epochs = s.epochs_done;
    if (o.checkpoint.empty()) return Status::ok();
    return save_checkpoint(o.checkpoint, model, opt, s);
  };

  // Rates and the ETA count only this run's work: a resumed run starts mid-epoch, and the
  // batches done before the resume took no time here.
  long batches_run = 0;
  for (int epoch = state.epochs_done; epoch < o.epochs; ++epoch) {
    const auto t_epoch = Clock::now();
    const int first_batch = state.next_batch;  // > 0 only in the epoch a resume lands in
    const std::vector<int> order = epoch_order(n_train, o.seed, epoch);
    for (int b = state.next_batch; b < batches; ++b) {
      const int* ids = order.data() + static_cast<size_t>(b) * B;
      if (variable) {
        const std::vector<Cut> cuts = draw_cuts(cut_seed(o.seed, epoch, b), ids, B, d.options.min_frames, f, f);
        train_cuts->gather(cuts.data(), B, batch);
      } else {
        train_set->gather(ids, B, batch);
      }
      nn::draw_teacher_mask(teacher_mask_seed(o.seed, epoch, b), o.teacher_probability, batch.teacher_mask);
      if (cb.on_train_batch) cb.on_train_batch(epoch, b, ids, batch);
      net.zero_grad();
      const float loss = net.forward_backward(batch, ws);
      if (!std::isfinite(loss))
        return Error{"training diverged: loss is " + std::to_string(loss) + " at epoch " + std::to_string(epoch + 1) +
                     ", batch " + std::to_string(b + 1) + "; the last good checkpoint (" + o.checkpoint.string() +
                     ") and model (" + o.out.string() + ") are kept. Try a lower --lr or --clip."};
      if (o.clip_norm > 0) nn::clip_grad_norm(net.params(), static_cast<float>(o.clip_norm));
      opt.step(net.params());
      if (o.average_decay > 0) update_average(state.weight_average, net.params().values(), o.average_decay, opt.step_count());
      state.loss_sum += loss;
      state.next_batch = b + 1;
      samples_run += B;
      ++batches_run;
      if (cb.on_batch)
        cb.on_batch({epoch + 1, o.epochs, b + 1, batches, loss, samples_run / std::max(1e-9, seconds_since(t_run))});
      if (stop && stop->load()) {
        if (auto s = save_state(state); !s) return Error{s.message()};
        say("interrupted: checkpoint written to " + o.checkpoint.string() + " (epoch " + std::to_string(epoch + 1) +
            ", batch " + std::to_string(b + 1) + "); continue with --resume");
        summary.outcome = TrainOutcome::kInterrupted;
        summary.epochs_done = state.epochs_done;
        summary.best_epoch = state.best_epoch;
        summary.best_val_loss = state.best_val_loss;
        return summary;
      }
    }
    const double train_loss = state.loss_sum / std::max(1, batches);
    swap_average(net, state.weight_average);  // validated, and saved when best, with w̄ (if any)
    const double val = validate_now();
    state.epochs_done = epoch + 1;
    state.next_batch = 0;
    state.loss_sum = 0;
    if (!std::isfinite(val)) return Error{"validation loss is not finite at epoch " + std::to_string(epoch + 1)};
    if (val < state.best_val_loss) {
      state.best_val_loss = val;
      state.best_epoch = epoch + 1;
      state.epochs_since_best = 0;
      model.info.best_epoch = epoch + 1;
      model.info.val_loss = val;
      model.info.epochs = epoch + 1;
      if (auto s = save_model(o.out, model); !s) return Error{s.message()};
    } else {
      ++state.epochs_since_best;
    }
    swap_average(net, state.weight_average);  // back to w for training
    EpochReport r;
    r.epoch = epoch + 1;
    r.epochs = o.epochs;
    r.train_loss = train_loss;
    r.val_loss = val;
    r.best_val_loss = state.best_val_loss;
    r.best_epoch = state.best_epoch;
    r.elapsed_s = seconds_since(t_run);
    r.samples_per_s = static_cast<double>(batches - first_batch) * B / std::max(1e-9, seconds_since(t_epoch));
    // Seconds per batch of this run (validation included) times the batches still to run.
    const double remaining_batches = static_cast<double>(batches) * (o.epochs - epoch - 1);
    r.eta_s = batches_run > 0 ? r.elapsed_s / static_cast<double>(batches_run) * remaining_batches : 0.0;
    if (log) log << r.epoch << ',' << r.train_loss << ',' << r.val_loss << ',' << r.best_val_loss << ',' << r.samples_per_s
                 << ',' << r.elapsed_s << '\n' << std::flush;
    if (cb.on_epoch) cb.on_epoch(r);
    const bool last = epoch + 1 == o.epochs;
    const bool patience_out = o.patience > 0 && state.epochs_since_best >= o.patience;
    if (last || patience_out || (epoch + 1) % o.checkpoint_every == 0)
      if (auto s = save_state(state); !s) return Error{s.message()};
    if (patience_out) {
      say("early stop: no better validation loss for " + std::to_string(o.patience) + " epochs (best " +
          std::to_string(state.best_val_loss) + " at epoch " + std::to_string(state.best_epoch) + ")");
      summary.outcome = TrainOutcome::kEarlyStopped;
      break;
    }
  }
  summary.epochs_done = state.epochs_done;
  summary.best_epoch = state.best_epoch;
  summary.best_val_loss = state.best_val_loss;
  return summary;
}

}  // namespace inbetween
