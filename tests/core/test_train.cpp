// The trainer: a falling loss, exact resume after an interruption, a clear stop on divergence
// with the last good files kept, and the model file written with every field.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>

#include "core/artn_plus.hpp"
#include "core/inter.hpp"
#include "core/train/sequence_set.hpp"
#include "core/motion/synthetic.hpp"
#include "core/train/trainer.hpp"
#include "core/transition.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

// A small network and dataset so a few epochs run in about a second.
struct Fixture {
  Dataset data;
  JointProfile profile;
  TrainOptions options;
};

Fixture make_fixture(const std::string& name) {
  const Clip clip = synthetic_clip(900);
  Fixture fx;
  fx.profile = *profile_from_skeleton(clip.skeleton, cmu_aclstm_22_names().joint_names, "cmu-aclstm-22");
  auto m = map_profile(clip.skeleton, fx.profile, "synthetic");
  MotionClip mc;
  mc.source = "synthetic";
  mc.fps = 120;
  mc.positions = select_joints(forward_kinematics(clip), *m);
  DatasetOptions d;
  d.frames = 10;
  d.stride = 15;
  fx.data = make_dataset({mc}, d);
  const auto dir = test::scratch_dir(name);
  fx.options.epochs = 4;
  fx.options.batch = 8;
  fx.options.learning_rate = 1e-3;
  fx.options.shape = {66, 16, 16, 12, 8};
  fx.options.checkpoint_every = 1;
  fx.options.out = dir / "model.safetensors";
  fx.options.checkpoint = dir / "model.ckpt";
  fx.options.log_csv = dir / "log.csv";
  fx.options.style = "synthetic";
  return fx;
}

std::vector<float> weights(const std::filesystem::path& p) {
  auto m = load_model(p);
  EXPECT_TRUE(m) << m.message();
  const auto& v = m->net.params().values();
  return std::vector<float>(v.data(), v.data() + v.size());
}

TEST(Train, LossFallsAndModelFileHoldsEveryField) {
  Fixture fx = make_fixture("train-falls");
  std::vector<double> losses;
  TrainCallbacks cb;
  cb.on_epoch = [&](const EpochReport& r) { losses.push_back(r.train_loss); };
  fx.options.epochs = 6;
  auto s = train(fx.data, fx.profile, fx.options, cb, nullptr);
  ASSERT_TRUE(s) << s.message();
  ASSERT_EQ(losses.size(), 6u);
  EXPECT_LT(losses.back(), 0.5 * losses.front());
  auto m = load_model(fx.options.out);
  ASSERT_TRUE(m) << m.message();
  EXPECT_EQ(m->info.frames, 10);
  EXPECT_EQ(m->info.style, "synthetic");
  EXPECT_EQ(m->info.profile.joint_count(), 22);
  EXPECT_EQ(m->info.best_epoch, s->best_epoch);
  EXPECT_EQ(m->info.data_fingerprint, fingerprint(fx.data.clips, fx.data.options));
  EXPECT_NE(m->info.training_config.find("\"batch\":8"), std::string::npos) << m->info.training_config;
  std::ifstream log(fx.options.log_csv);
  std::string line;
  int rows = 0;
  while (std::getline(log, line)) ++rows;
  EXPECT_EQ(rows, 7);  // header + one row per epoch
}

TEST(Train, ResumeAfterInterruptGivesTheSameWeights) {
  Fixture straight = make_fixture("train-straight");
  ASSERT_TRUE(train(straight.data, straight.profile, straight.options, {}, nullptr));
  const auto w_straight = weights(straight.options.checkpoint);

  Fixture split = make_fixture("train-split");
  std::atomic<bool> stop{false};
  TrainCallbacks cb;
  cb.on_batch = [&](const BatchReport& r) {
    if (r.epoch == 2 && r.batch == 3) stop = true;  // mid-epoch, as Ctrl-C would
  };
  auto first = train(split.data, split.profile, split.options, cb, &stop);
  ASSERT_TRUE(first) << first.message();
  ASSERT_EQ(first->outcome, TrainOutcome::kInterrupted);
  split.options.resume = true;
  auto second = train(split.data, split.profile, split.options, {}, nullptr);
  ASSERT_TRUE(second) << second.message();
  EXPECT_EQ(second->epochs_done, 4);
  const auto w_split = weights(split.options.checkpoint);
  ASSERT_EQ(w_split.size(), w_straight.size());
  EXPECT_EQ(w_split, w_straight);  // bit for bit
}

// The same with two OpenMP threads (the ThreadSanitizer run's threaded trainer test): the split
// of each product over threads is fixed, so two runs with two threads agree bit for bit.
TEST(Train, TwoThreadResumeGivesTheSameWeights) {
  Fixture straight = make_fixture("train-straight-2t");
  straight.options.threads = 2;
  straight.options.epochs = 2;
  ASSERT_TRUE(train(straight.data, straight.profile, straight.options, {}, nullptr));
  Fixture split = make_fixture("train-split-2t");
  split.options.threads = 2;
  split.options.epochs = 2;
  std::atomic<bool> stop{false};
  TrainCallbacks cb;
  cb.on_batch = [&](const BatchReport& r) {
    if (r.epoch == 2 && r.batch == 2) stop = true;
  };
  auto first = train(split.data, split.profile, split.options, cb, &stop);
  ASSERT_TRUE(first) << first.message();
  ASSERT_EQ(first->outcome, TrainOutcome::kInterrupted);
  split.options.resume = true;
  ASSERT_TRUE(train(split.data, split.profile, split.options, {}, nullptr));
  EXPECT_EQ(weights(split.options.checkpoint), weights(straight.options.checkpoint));
}

std::vector<std::string> log_lines(const std::filesystem::path& p) {
  std::vector<std::string> lines;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The first four columns (epoch, losses) of a log row; speed and elapsed time differ per run.
std::string loss_columns(const std::string& row) {
  size_t cut = 0;
  for (int commas = 0; commas < 4 && cut != std::string::npos; ++commas) cut = row.find(',', cut + 1);
  return row.substr(0, cut);
}

TEST(Train, ResumeAfterAKillLogsEachEpochOnce) {
  // A kill after epoch 3 is logged but before its checkpoint: the checkpoint still holds epoch 2.
  Fixture fx = make_fixture("train-killed");
  fx.options.epochs = 3;
  const auto stale = fx.options.checkpoint.string() + ".epoch2";
  TrainCallbacks cb;
  cb.on_epoch = [&](const EpochReport& r) {  // runs before the epoch's own checkpoint is written
    if (r.epoch == 3) std::filesystem::copy_file(fx.options.checkpoint, stale, std::filesystem::copy_options::overwrite_existing);
  };
  ASSERT_TRUE(train(fx.data, fx.profile, fx.options, cb, nullptr));
  const auto straight = log_lines(fx.options.log_csv);
  ASSERT_EQ(straight.size(), 4u);
  std::filesystem::copy_file(stale, fx.options.checkpoint, std::filesystem::copy_options::overwrite_existing);
  fx.options.resume = true;
  ASSERT_TRUE(train(fx.data, fx.profile, fx.options, {}, nullptr));
  const auto resumed = log_lines(fx.options.log_csv);
  ASSERT_EQ(resumed.size(), 4u);  // header + epochs 1, 2, 3: epoch 3 once
  EXPECT_EQ(resumed[0], straight[0]);
  for (size_t i = 1; i < resumed.size(); ++i) EXPECT_EQ(loss_columns(resumed[i]), loss_columns(straight[i])) << i;
}

// Trains `fx` for one epoch, then resumes it for a second with `change` applied to its options:
// the resume must be refused, with a message that contains `expected`.
void expect_resume_refused(Fixture fx, const std::function<void(TrainOptions&)>& change, const std::string& expected) {
  fx.options.epochs = 1;
  ASSERT_TRUE(train(fx.data, fx.profile, fx.options, {}, nullptr));
  fx.options.resume = true;
  fx.options.epochs = 2;
  change(fx.options);
  auto r = train(fx.data, fx.profile, fx.options, {}, nullptr);
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find(expected), std::string::npos) << r.message();
}

TEST(Train, ResumeRefusesChangedOptions) {
  expect_resume_refused(make_fixture("train-changed"), [](TrainOptions& o) { o.learning_rate = 0.5; }, "learning_rate");
}

// A recipe field changed in either direction, also where the checkpoint has no "recipe" key (the
// paper's recipe is not written) or the run has none: refused, so a resumed run's model file never
// describes another recipe than the one it trained with.
TEST(Train, ResumeRefusesAChangedRecipeEitherWay) {
  expect_resume_refused(make_fixture("train-recipe-on"), [](TrainOptions& o) { o.recipe.residual = true; }, "option recipe");
  Fixture general = make_fixture("train-recipe-off");
  general.options.recipe = Recipe::generalizing();
  expect_resume_refused(general, [](TrainOptions& o) { o.recipe = Recipe::paper(); }, "not set now");
  Fixture warped = make_fixture("train-recipe-field");
  warped.options.recipe = Recipe::generalizing();
  expect_resume_refused(warped, [](TrainOptions& o) { o.recipe.weight_decay = 0.25; }, "option recipe");
}

TEST(Train, DivergenceStopsAndKeepsLastGoodFiles) {
  Fixture fx = make_fixture("train-nan");
  fx.options.epochs = 1;
  ASSERT_TRUE(train(fx.data, fx.profile, fx.options, {}, nullptr));
  const auto good = weights(fx.options.out);
  fx.options.resume = true;
  fx.options.epochs = 3;
  // An absurd SGD step overflows the weights to Inf within a few minibatches.
  Fixture bad = fx;
  bad.options.resume = false;
  bad.options.optimizer = "sgd";
  bad.options.learning_rate = 1e30;
  bad.options.clip_norm = 0;
  bad.options.out = fx.options.out;
  bad.options.checkpoint = test::scratch_dir("train-nan-ckpt") / "bad.ckpt";
  auto r = train(bad.data, bad.profile, bad.options, {}, nullptr);
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("diverged"), std::string::npos) << r.message();
  EXPECT_EQ(weights(fx.options.out), good);
}

TEST(Train, InvalidOptionsAreNamed) {
  TrainOptions o;
  o.out = "x";
  o.optimizer = "rmsprop";
  auto s = validate(o);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("--optimizer"), std::string::npos);
}

// Algorithm 1's average errors computed independently here: ARTN+ built by hand from ARTN's
// frames (Algorithm 2: ARTN up to the index, then a straight line to x_f) and Eq. 1 written out,
// error_a = (1/f) Σ_t ||â_t − a_t||_2, in double.
std::vector<double> independent_averages(const Model& m, const Dataset& d, const std::vector<Window>& windows,
                                         ErrorSpace space) {
  const int f = d.options.frames, lo = f / 2;
  std::vector<double> sum(f - lo + 1, 0.0);
  TransitionGenerator gen(m);
  for (const Window& w : windows) {
    const JointPositions truth = window_positions(d, w);
    const TransitionKeys keys = keys_of(truth);
    const JointPositions artn = gen.generate(keys).artn;
    const FeatureMatrix truth_features = in_space(truth, space, &m.info.normalizer);
    for (int trans = lo; trans <= f; ++trans) {
      JointPositions plus = artn;
      const int n = f - trans;  // interpolated steps after frame `trans`
      for (int r = trans; r < f; ++r) {
        const double a = static_cast<double>(r - (trans - 1)) / n;
        for (Eigen::Index c = 0; c < plus.cols(); ++c)
          plus(r, c) = static_cast<float>((1.0 - a) * artn(trans - 1, c) + a * keys.last[c]);
      }
      const FeatureMatrix p = in_space(plus, space, &m.info.normalizer);
      double e = 0;
      for (Eigen::Index t = 0; t < p.rows(); ++t) {
        double sq = 0;
        for (Eigen::Index c = 0; c < p.cols(); ++c) {
          const double diff = static_cast<double>(p(t, c)) - truth_features(t, c);
          sq += diff * diff;
        }
        e += std::sqrt(sq);
      }
      sum[trans - lo] += e / f;
    }
  }
  for (double& v : sum) v /= static_cast<double>(windows.size());
  return sum;
}

TEST(ArtnPlus, SelectionMatchesAnIndependentEq1AndStoresTheArgMin) {
  // Batched (B = 32) and single (B = 1) network passes round differently in float.
  constexpr double kRelTol = 1e-4;
  Fixture fx = make_fixture("train-select");
  fx.options.epochs = 2;
  ASSERT_TRUE(train(fx.data, fx.profile, fx.options, {}, nullptr));
  auto sel = select_and_store_index(fx.options.out, fx.data, 1, nullptr);
  ASSERT_TRUE(sel) << sel.message();
  auto m = load_model(fx.options.out);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->info.artn_plus_index, sel->index);
  const int f = fx.data.options.frames;
  ASSERT_EQ(sel->average_error.size(), static_cast<size_t>(f - f / 2 + 1));
  ASSERT_FALSE(fx.data.train.empty());
  // The paper recipe: the training windows, normalized features.
  ASSERT_EQ(sel->space, ErrorSpace::kNormalized);
  const std::vector<double> expected = independent_averages(*m, fx.data, fx.data.train, ErrorSpace::kNormalized);
  for (size_t k = 0; k < expected.size(); ++k)
    EXPECT_NEAR(sel->average_error[k], expected[k], kRelTol * expected[k]) << "trans = " << f / 2 + k;
  const int best = static_cast<int>(std::min_element(expected.begin(), expected.end()) - expected.begin());
  EXPECT_EQ(sel->index, f / 2 + best);  // line 12 of Algorithm 1
  // Unnormalized features (cm), the generalizing recipe's space.
  const FrameSelection cm = select_frame_index(*m, fx.data, fx.data.train, ErrorSpace::kFeatures);
  const std::vector<double> expected_cm = independent_averages(*m, fx.data, fx.data.train, ErrorSpace::kFeatures);
  for (size_t k = 0; k < expected_cm.size(); ++k)
    EXPECT_NEAR(cm.average_error[k], expected_cm[k], kRelTol * expected_cm[k]) << "trans = " << f / 2 + k;
}

// select_and_store_index's pin_root sets the recipe's root pinning and chooses the index for the
// pinned motion; a paper model with pinning still selects as the paper (training windows,
// normalized features).
TEST(ArtnPlus, SelectionSetsRootPinningAndChoosesForIt) {
  constexpr double kRelTol = 1e-4;
  Fixture fx = make_fixture("train-select-pin");
  fx.options.epochs = 2;
  ASSERT_TRUE(train(fx.data, fx.profile, fx.options, {}, nullptr));
  auto sel = select_and_store_index(fx.options.out, fx.data, 1, nullptr, true);
  ASSERT_TRUE(sel) << sel.message();
  auto m = load_model(fx.options.out);
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->info.recipe.pin_root);
  EXPECT_EQ(m->info.artn_plus_index, sel->index);
  ASSERT_EQ(sel->space, ErrorSpace::kNormalized);
  const std::vector<double> pinned = independent_averages(*m, fx.data, fx.data.train, ErrorSpace::kNormalized);
  for (size_t k = 0; k < pinned.size(); ++k) EXPECT_NEAR(sel->average_error[k], pinned[k], kRelTol * pinned[k]);
  auto off = select_and_store_index(fx.options.out, fx.data, 1, nullptr, false);
  ASSERT_TRUE(off) << off.message();
  EXPECT_FALSE(load_model(fx.options.out)->info.recipe.pin_root);
  // The pinned errors are the pinned motion's, not the free one's.
  double moved = 0;
  for (size_t k = 0; k < pinned.size(); ++k) moved = std::max(moved, std::abs(off->average_error[k] - pinned[k]));
  EXPECT_GT(moved, 1e-3);
}

// After a resume, samples/s and the ETA count only the work of this run: resumed at the last
// batch of epoch 1 of 4, the first report ran 1 batch (not the whole epoch) and 3 epochs remain.
TEST(Train, ResumeRatesCountOnlyTheWorkSinceTheResume) {
  Fixture fx = make_fixture("train-resume-rate");
  std::atomic<bool> stop{false};
  int batches = 0;
  TrainCallbacks cb;
  cb.on_batch = [&](const BatchReport& r) {
    batches = r.batches;
    if (r.epoch == 1 && r.batch == r.batches - 1) stop = true;
  };
  auto first = train(fx.data, fx.profile, fx.options, cb, &stop);
  ASSERT_TRUE(first) << first.message();
  ASSERT_EQ(first->outcome, TrainOutcome::kInterrupted);
  ASSERT_GE(batches, 4);
  fx.options.resume = true;
  std::vector<EpochReport> reports;
  TrainCallbacks cb2;
  cb2.on_epoch = [&](const EpochReport& r) { reports.push_back(r); };
  ASSERT_TRUE(train(fx.data, fx.profile, fx.options, cb2, nullptr));
  ASSERT_EQ(reports.size(), 4u);  // the rest of epoch 1, then epochs 2-4
  const EpochReport& r = reports.front();
  ASSERT_GT(r.elapsed_s, 0.0);
  // One batch of B samples ran in this report's time (counting the whole epoch's `batches` would
  // give `batches` × B); the two clocks are read microseconds apart, hence the margins.
  ASSERT_GE(batches, 4);
  const double samples = r.samples_per_s * r.elapsed_s;
  EXPECT_GT(samples, 0.5 * fx.options.batch) << r.samples_per_s << " samples/s over " << r.elapsed_s << " s";
  EXPECT_LT(samples, 2.0 * fx.options.batch) << r.samples_per_s << " samples/s over " << r.elapsed_s << " s";
  // 3 epochs of `batches` batches remain at this run's seconds per batch (one so far).
  EXPECT_NEAR(r.eta_s, r.elapsed_s * 3 * batches, 1e-9 + 1e-6 * r.eta_s);
}

// The generalizing recipe: stored in the model, epoch 0 = INTER with its validation loss (Eq. 1,
// cm) computed independently here, and a run that trains keeps the better of the two.
TEST(Train, ResidualRecipeStartsFromInterAndIsStored) {
  Fixture fx = make_fixture("train-recipe");
  fx.options.recipe = Recipe::generalizing();
  fx.options.epochs = 2;
  std::vector<std::string> messages;
  TrainCallbacks cb;
  cb.on_message = [&](const std::string& m) { messages.push_back(m); };
  auto r = train(fx.data, fx.profile, fx.options, cb, nullptr);
  ASSERT_TRUE(r) << r.message();
  auto m = load_model(fx.options.out);
  ASSERT_TRUE(m) << m.message();
  EXPECT_EQ(m->info.recipe, Recipe::generalizing());
  // INTER's Eq. 1 error over frames 2 … f of the test windows, in cm, from the positions.
  const InputPrep prep = input_prep(Recipe::generalizing(), fx.profile);
  double inter = 0;
  int terms = 0;
  for (const Window& w : fx.data.test) {
    const JointPositions p = prepared_positions(fx.data, w, prep);
    const FeatureMatrix truth = to_features(p);
    const FeatureMatrix lin = to_features(interpolate_linear(p.row(0), p.row(p.rows() - 1), static_cast<int>(p.rows())));
    for (Eigen::Index t = 1; t < p.rows(); ++t, ++terms) inter += (lin.row(t) - truth.row(t)).norm();
  }
  inter /= terms;
  bool found = false;
  for (const auto& msg : messages)
    if (msg.rfind("epoch 0", 0) == 0) {
      found = true;
      const double val0 = std::stod(msg.substr(msg.rfind(' ') + 1));
      EXPECT_NEAR(val0, inter, 1e-3 * inter) << msg;
    }
  EXPECT_TRUE(found) << "no epoch-0 message";
  EXPECT_LE(m->info.val_loss, inter * (1 + 1e-3));
  EXPECT_LE(r->best_val_loss, inter * (1 + 1e-3));
}

TEST(Train, InitFromChecksWidthAndRecipe) {
  Fixture fx = make_fixture("train-init-from");
  fx.options.recipe = Recipe::generalizing();
  fx.options.epochs = 1;
  ASSERT_TRUE(train(fx.data, fx.profile, fx.options, {}, nullptr));
  const auto first = fx.options.out;
  Fixture again = make_fixture("train-init-from-2");
  again.options.recipe = Recipe::generalizing();
  again.options.epochs = 1;
  again.options.init_from = first;
  auto ok = train(again.data, again.profile, again.options, {}, nullptr);
  ASSERT_TRUE(ok) << ok.message();
  // It starts from the first model: its epoch 0 is that model, so the result is no worse.
  EXPECT_LE(load_model(again.options.out)->info.val_loss, load_model(first)->info.val_loss * (1 + 1e-6));
  // Root pinning only bends the generated path: a fine-tune may turn it off (and keeps it off).
  Fixture unpinned = make_fixture("train-init-from-5");
  unpinned.options.recipe = Recipe::generalizing();
  unpinned.options.recipe.pin_root = false;
  unpinned.options.epochs = 1;
  unpinned.options.init_from = first;
  auto up = train(unpinned.data, unpinned.profile, unpinned.options, {}, nullptr);
  ASSERT_TRUE(up) << up.message();
  EXPECT_FALSE(load_model(unpinned.options.out)->info.recipe.pin_root);
  Fixture wider = make_fixture("train-init-from-3");
  wider.options.recipe = Recipe::generalizing();
  wider.options.shape = {66, 24, 24, 12, 8};
  wider.options.init_from = first;
  auto bad = train(wider.data, wider.profile, wider.options, {}, nullptr);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("width"), std::string::npos) << bad.message();
  Fixture paper = make_fixture("train-init-from-4");
  paper.options.init_from = first;
  auto other = train(paper.data, paper.profile, paper.options, {}, nullptr);
  ASSERT_FALSE(other);
  EXPECT_NE(other.message().find("recipe"), std::string::npos) << other.message();
}

// The current weights w and the weight average w̄ a checkpoint holds (w̄ empty when off).
std::pair<std::vector<float>, std::vector<float>> checkpoint_weights(const std::filesystem::path& p) {
  auto d = read_safetensors(p);
  EXPECT_TRUE(d) << d.message();
  std::vector<float> avg;
  if (d && d->tensors.count("train.weight_average")) {
    const auto n = static_cast<std::int64_t>(d->tensors.at("train.weight_average").shape.at(0));
    avg = *get_float_tensor(*d, "train.weight_average", {n});
  }
  return {weights(p), avg};
}

// Polyak averaging, recomputed here in double from the weights after every minibatch (the run is
// interrupted after each one and resumed): w̄_t = d_t w̄_{t−1} + (1 − d_t) w_t with
// d_t = min(decay, (1 + t)/(10 + t)); the model written at the end of an improving epoch holds w̄.
TEST(Train, WeightAverageFollowsEveryStepAndIsWhatIsSaved) {
  Fixture fx = make_fixture("train-average");
  fx.options.recipe = Recipe::generalizing();
  fx.options.epochs = 1;
  fx.options.average_decay = 0.6;
  std::atomic<bool> stop{false};
  TrainCallbacks cb;
  cb.on_batch = [&](const BatchReport&) { stop = true; };
  std::vector<std::vector<float>> w, avg;  // after step t = 1, 2, …
  for (int run = 0; run < 100; ++run) {
    stop = false;
    auto r = train(fx.data, fx.profile, fx.options, cb, &stop);
    ASSERT_TRUE(r) << r.message();
    fx.options.resume = true;
    if (r->outcome != TrainOutcome::kInterrupted) break;
    auto [wt, at] = checkpoint_weights(fx.options.checkpoint);
    ASSERT_EQ(at.size(), wt.size());
    w.push_back(wt);
    avg.push_back(at);
  }
  ASSERT_GE(w.size(), 4u);
  for (size_t t = 2; t <= w.size(); ++t) {
    const double d = std::min(0.6, (1.0 + t) / (10.0 + t));
    double worst = 0, moved = 0;
    for (size_t i = 0; i < w[t - 1].size(); ++i) {
      const double want = d * avg[t - 2][i] + (1 - d) * w[t - 1][i];
      worst = std::max(worst, std::abs(want - avg[t - 1][i]));
      moved = std::max(moved, std::abs(static_cast<double>(w[t - 1][i]) - avg[t - 1][i]));
    }
    EXPECT_LT(worst, 1e-6) << "step " << t;
    EXPECT_GT(moved, 1e-6) << "step " << t << ": the average is the weights themselves";
  }
  // The single epoch improved on INTER (epoch 0), so the model file holds the average.
  auto m = load_model(fx.options.out);
  ASSERT_TRUE(m) << m.message();
  ASSERT_EQ(m->info.best_epoch, 1);
  const auto [w_end, avg_end] = checkpoint_weights(fx.options.checkpoint);
  EXPECT_EQ(weights(fx.options.out), avg_end);
  EXPECT_NE(weights(fx.options.out), w_end);
}

// The average is only looked at: training goes on with the weights, so after several epochs (and
// their validations) the weights are bit for bit those of a run without it.
TEST(Train, WeightAverageLeavesTheTrainingItself) {
  Fixture plain = make_fixture("train-average-plain");
  plain.options.recipe = Recipe::generalizing();
  plain.options.epochs = 3;
  ASSERT_TRUE(train(plain.data, plain.profile, plain.options, {}, nullptr));
  Fixture averaged = make_fixture("train-average-averaged");
  averaged.options.recipe = Recipe::generalizing();
  averaged.options.epochs = 3;
  averaged.options.average_decay = 0.6;
  ASSERT_TRUE(train(averaged.data, averaged.profile, averaged.options, {}, nullptr));
  const auto [w_plain, none] = checkpoint_weights(plain.options.checkpoint);
  const auto [w_averaged, average] = checkpoint_weights(averaged.options.checkpoint);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(average.size(), w_averaged.size());
  EXPECT_EQ(w_averaged, w_plain);
}

TEST(Train, WeightAverageResumesExactlyAndMustMatchTheCheckpoint) {
  Fixture straight = make_fixture("train-average-straight");
  straight.options.average_decay = 0.9;
  ASSERT_TRUE(train(straight.data, straight.profile, straight.options, {}, nullptr));
  Fixture split = make_fixture("train-average-split");
  split.options.average_decay = 0.9;
  std::atomic<bool> stop{false};
  TrainCallbacks cb;
  cb.on_batch = [&](const BatchReport& r) {
    if (r.epoch == 2 && r.batch == 3) stop = true;
  };
  ASSERT_EQ(train(split.data, split.profile, split.options, cb, &stop)->outcome, TrainOutcome::kInterrupted);
  Fixture plain = split;  // the same checkpoint resumed without --average is refused, and vice versa
  plain.options.average_decay = 0;
  plain.options.resume = true;
  auto refused = train(plain.data, plain.profile, plain.options, {}, nullptr);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.message().find("weight average"), std::string::npos) << refused.message();
  split.options.resume = true;
  ASSERT_TRUE(train(split.data, split.profile, split.options, {}, nullptr));
  EXPECT_EQ(checkpoint_weights(split.options.checkpoint), checkpoint_weights(straight.options.checkpoint));
  EXPECT_EQ(weights(split.options.out), weights(straight.options.out));

  expect_resume_refused(make_fixture("train-average-none"), [](TrainOptions& o) { o.average_decay = 0.9; },
                        "no weight average");

  TrainOptions o;
  o.out = "x";
  o.average_decay = 1;
  auto s = validate(o);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("--average"), std::string::npos);
}
}  // namespace
}  // namespace inbetween
