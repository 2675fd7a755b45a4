// The export of the training data (core/train/export.hpp) holds, bit for bit, the sequences the
// trainer itself trains and validates on: each is compared with the minibatches train() hands to
// the network (TrainCallbacks::on_train_batch, on_validation_batch), for a fixed-length and a
// variable-length run of the generalizing recipe (residual, Eq. 1 loss, canonical facing,
// mirroring), with shards small enough that the data spans several of them.
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <set>

#include "core/io/json.hpp"
#include "core/io/text_file.hpp"
#include "core/motion/body_frame.hpp"
#include "core/motion/synthetic.hpp"
#include "core/nn/artn_params.hpp"
#include "core/train/export.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

constexpr std::int64_t kSmallShardBytes = 96 << 10;  // forces several shards on the fixture

struct Fixture {
  Dataset data;
  JointProfile profile;
  TrainOptions options;
  std::filesystem::path dir;
};

Fixture make_fixture(const std::string& name, int min_frames) {
  const Clip clip = synthetic_clip(900);
  Fixture fx;
  fx.profile = *profile_from_skeleton(clip.skeleton, cmu_aclstm_22_names().joint_names, "cmu-aclstm-22");
  MotionClip mc;
  mc.source = "synthetic";
  mc.fps = 120;
  mc.positions = select_joints(forward_kinematics(clip), *map_profile(clip.skeleton, fx.profile, "synthetic"));
  DatasetOptions d;
  d.frames = 14;
  d.min_frames = min_frames;
  d.stride = 9;
  d.mirror_map = *mirror_map(fx.profile);
  fx.data = make_dataset({mc}, d);
  fx.dir = test::scratch_dir(name);
  TrainOptions& o = fx.options;
  o.epochs = 2;
  o.batch = 8;
  o.shape = {66, 8, 8, 8, 8};
  o.recipe = Recipe::generalizing();
  o.out = fx.dir / "model.safetensors";
  o.checkpoint = fx.dir / "model.ckpt";
  o.log_csv = fx.dir / "log.csv";
  o.style = "synthetic";
  return fx;
}

// One minibatch as the trainer held it: truth, target, base (frame-major, as SequenceBatch).
struct Seen {
  int epoch = 0, batch = 0;
  std::vector<int> ids;
  nn::SequenceBatch<float> data;
};

struct Exported {
  Json manifest;
  std::map<std::string, TensorDict> shards;
  const Tensor& tensor(const Json& group, const std::string& suffix) const {
    const TensorDict& d = shards.at(group.find("shard")->as_string());
    return d.tensors.at(group.find("name")->as_string() + suffix);
  }
};

Exported read_export(const std::filesystem::path& dir, std::int64_t limit) {
  Exported e;
  auto text = read_text_file(dir / "manifest.json");
  EXPECT_TRUE(text) << text.message();
  e.manifest = *parse_json(*text);
  for (const Json& s : e.manifest.find("shards")->as_array()) {
    const std::string file = s.find("file")->as_string();
    auto d = read_safetensors(dir / file);
    EXPECT_TRUE(d) << d.message();
    std::int64_t bytes = 0;
    for (const auto& [name, t] : d->tensors) bytes += static_cast<std::int64_t>(t.bytes.size());
    EXPECT_LE(bytes, limit) << file;
    e.shards[file] = std::move(*d);
  }
  return e;
}

// Row `row` of an exported (n, L, D) tensor against column b of a frame-major (D, L·B) matrix.
bool same_sequence(const Tensor& t, int row, const nn::Matrix<float>& m, int b, int B) {
  const int L = static_cast<int>(t.shape[1]), D = static_cast<int>(t.shape[2]);
  for (int k = 0; k < L; ++k)
    if (std::memcmp(t.bytes.data() + (static_cast<size_t>(row) * L + k) * D * 4, m.col(static_cast<Eigen::Index>(k) * B + b).data(),
                    static_cast<size_t>(D) * 4) != 0)
      return false;
  return true;
}

bool same_target(const Tensor& t, int row, const nn::Matrix<float>& target, int b) {
  const int D = static_cast<int>(t.shape[1]);
  return std::memcmp(t.bytes.data() + static_cast<size_t>(row) * D * 4, target.col(b).data(), static_cast<size_t>(D) * 4) == 0;
}

struct WatchedRun {
  std::vector<Seen> train, validation;
};

WatchedRun train_and_watch(Fixture& fx) {
  WatchedRun run;
  int validations = 0;
  TrainCallbacks cb;
  cb.on_train_batch = [&](int epoch, int b, const int* ids, const nn::SequenceBatch<float>& batch) {
    run.train.push_back({epoch, b, std::vector<int>(ids, ids + batch.batch), batch});
  };
  cb.on_validation_batch = [&](const nn::SequenceBatch<float>& batch) {
    if (validations == 0) run.validation.push_back({0, 0, {}, batch});
  };
  cb.on_epoch = [&](const EpochReport&) { ++validations; };
  cb.on_message = [&](const std::string& m) {
    if (m.rfind("epoch 0", 0) == 0) ++validations;  // the untrained network's validation came first
  };
  auto s = train(fx.data, fx.profile, fx.options, cb, nullptr);
  EXPECT_TRUE(s) << s.message();
  return run;
}

// The validation groups, in order, are the trainer's validation minibatches.
void expect_validation_matches(const Exported& e, const WatchedRun& run) {
  const auto& groups = e.manifest.find("parts")->find("validation")->find("groups")->as_array();
  std::vector<std::pair<const Json*, int>> rows;  // (group, row) in order
  for (const Json& g : groups)
    for (int r = 0; r < static_cast<int>(g.find("count")->as_number()); ++r) rows.emplace_back(&g, r);
  size_t k = 0;
  for (const Seen& s : run.validation)
    for (int b = 0; b < s.data.batch; ++b, ++k) {
      ASSERT_LT(k, rows.size());
      const auto [g, r] = rows[k];
      EXPECT_EQ(static_cast<int>(g->find("frames")->as_number()), s.data.frames);
      EXPECT_TRUE(same_sequence(e.tensor(*g, ".truth"), r, s.data.truth, b, s.data.batch)) << "validation sequence " << k;
      EXPECT_TRUE(same_sequence(e.tensor(*g, ".base"), r, s.data.base, b, s.data.batch)) << "validation sequence " << k;
      EXPECT_TRUE(same_target(e.tensor(*g, ".target"), r, s.data.target, b)) << "validation sequence " << k;
    }
  EXPECT_EQ(k, rows.size());
  EXPECT_GT(k, 0u);
}

// μ, σ and the loss weights are the model's: w = σ² (Eq. 1).
void expect_normalization_matches(const std::filesystem::path& dir, const std::filesystem::path& model) {
  auto m = load_model(model);
  ASSERT_TRUE(m) << m.message();
  auto common = read_safetensors(dir / "common.safetensors");
  ASSERT_TRUE(common) << common.message();
  const int D = m->info.normalizer.dim();
  auto mean = get_float_tensor(*common, "norm.mean", {D});
  auto sd = get_float_tensor(*common, "norm.std", {D});
  auto w = get_float_tensor(*common, "loss.weight", {D});
  ASSERT_TRUE(mean && sd && w);
  for (int d = 0; d < D; ++d) {
    EXPECT_EQ((*mean)[d], m->info.normalizer.mean(d));
    EXPECT_EQ((*sd)[d], m->info.normalizer.std(d));
    EXPECT_EQ((*w)[d], m->info.normalizer.std(d) * m->info.normalizer.std(d));
  }
  auto init = load_model(dir / "init.safetensors");
  ASSERT_TRUE(init) << init.message();
  EXPECT_EQ(init->info.training_config, m->info.training_config);
  EXPECT_EQ(init->info.data_fingerprint, m->info.data_fingerprint);
  EXPECT_EQ(init->net.shape().tta, m->net.shape().tta);
}

TEST(TrainExport, FixedLengthHoldsTheTrainersSequencesBitForBit) {
  Fixture fx = make_fixture("train-export-fixed", 0);
  ExportOptions eo;
  eo.dir = fx.dir / "export";
  eo.shard_bytes = kSmallShardBytes;
  auto written = export_training_data(fx.data, fx.profile, fx.options, eo);
  ASSERT_TRUE(written) << written.message();
  EXPECT_GT(written->shards, 1);
  EXPECT_EQ(written->train_sequences, static_cast<std::int64_t>(fx.data.augmented.size()));
  const Exported e = read_export(eo.dir, eo.shard_bytes);
  const WatchedRun run = train_and_watch(fx);
  ASSERT_FALSE(run.train.empty());
  // Training: the set's row ids[b] is what the trainer fed as sequence b of the batch.
  const auto& groups = e.manifest.find("parts")->find("train")->find("groups")->as_array();
  auto locate = [&](int id) {
    for (const Json& g : groups) {
      const int first = static_cast<int>(g.find("first")->as_number());
      if (id >= first && id < first + static_cast<int>(g.find("count")->as_number())) return std::pair{&g, id - first};
    }
    return std::pair<const Json*, int>{nullptr, 0};
  };
  int compared = 0;
  for (const Seen& s : run.train)
    for (int b = 0; b < s.data.batch; ++b, ++compared) {
      auto [g, r] = locate(s.ids[static_cast<size_t>(b)]);
      ASSERT_NE(g, nullptr) << "sequence " << s.ids[static_cast<size_t>(b)] << " is not in the export";
      EXPECT_TRUE(same_sequence(e.tensor(*g, ".truth"), r, s.data.truth, b, s.data.batch));
      EXPECT_TRUE(same_sequence(e.tensor(*g, ".base"), r, s.data.base, b, s.data.batch));
      EXPECT_TRUE(same_target(e.tensor(*g, ".target"), r, s.data.target, b));
    }
  EXPECT_EQ(compared, 2 * static_cast<int>(fx.data.augmented.size() / 8) * 8);
  // The schedule of each epoch: the trainer's order of the set and its teacher masks.
  const auto& schedule = e.manifest.find("parts")->find("train")->find("schedule")->as_array();
  ASSERT_EQ(schedule.size(), 2u * 10u);  // order and masks of the default 10 epochs
  for (const Seen& s : run.train) {
    const Json& order = schedule[static_cast<size_t>(2 * s.epoch)];
    const Json& masks = schedule[static_cast<size_t>(2 * s.epoch + 1)];
    const Tensor& ot = e.shards.at(order.find("shard")->as_string()).tensors.at(order.find("name")->as_string());
    const Tensor& mt = e.shards.at(masks.find("shard")->as_string()).tensors.at(masks.find("name")->as_string());
    const int B = s.data.batch, f = s.data.frames;
    for (int b = 0; b < B; ++b) {
      std::int32_t id = 0;
      std::memcpy(&id, ot.bytes.data() + (static_cast<size_t>(s.batch) * B + b) * 4, 4);
      EXPECT_EQ(id, s.ids[static_cast<size_t>(b)]) << "epoch " << s.epoch << " batch " << s.batch;
      for (int t = 0; t < f; ++t)
        EXPECT_EQ(mt.bytes[(static_cast<size_t>(s.batch) * B + b) * f + t], s.data.teacher_mask(t, b))
            << "epoch " << s.epoch << " batch " << s.batch;
    }
  }
  expect_validation_matches(e, run);
  expect_normalization_matches(eo.dir, fx.options.out);
}

TEST(TrainExport, VariableLengthHoldsEachEpochsCutsAndTimeToArrival) {
  Fixture fx = make_fixture("train-export-variable", 5);
  ExportOptions eo;
  eo.dir = fx.dir / "export";
  eo.shard_bytes = kSmallShardBytes;
  eo.epochs = 2;
  auto written = export_training_data(fx.data, fx.profile, fx.options, eo);
  ASSERT_TRUE(written) << written.message();
  EXPECT_GT(written->shards, 1);
  const Exported e = read_export(eo.dir, eo.shard_bytes);
  const WatchedRun run = train_and_watch(fx);
  const auto& groups = e.manifest.find("parts")->find("train")->find("groups")->as_array();
  ASSERT_EQ(groups.size(), run.train.size());
  std::set<int> lengths;
  for (size_t k = 0; k < groups.size(); ++k) {
    const Json& g = groups[k];
    const Seen& s = run.train[k];
    EXPECT_EQ(static_cast<int>(g.find("epoch")->as_number()), s.epoch);
    EXPECT_EQ(static_cast<int>(g.find("batch")->as_number()), s.batch);
    ASSERT_EQ(static_cast<int>(g.find("frames")->as_number()), s.data.frames) << "batch " << k;
    lengths.insert(s.data.frames);
    for (int b = 0; b < s.data.batch; ++b) {
      EXPECT_TRUE(same_sequence(e.tensor(g, ".truth"), b, s.data.truth, b, s.data.batch)) << "batch " << k;
      EXPECT_TRUE(same_sequence(e.tensor(g, ".base"), b, s.data.base, b, s.data.batch)) << "batch " << k;
      EXPECT_TRUE(same_target(e.tensor(g, ".target"), b, s.data.target, b)) << "batch " << k;
    }
    const Tensor& mask = e.tensor(g, ".teacher_mask");
    for (int b = 0; b < s.data.batch; ++b)
      for (int t = 0; t < s.data.frames; ++t)
        EXPECT_EQ(mask.bytes[static_cast<size_t>(b) * s.data.frames + t], s.data.teacher_mask(t, b)) << "batch " << k;
    const Tensor& tta = e.tensor(g, ".tta");
    ASSERT_EQ(tta.shape, (std::vector<std::int64_t>{s.data.frames - 1}));
    for (int t = 1; t < s.data.frames; ++t) {
      std::int32_t row = 0;
      std::memcpy(&row, tta.bytes.data() + (t - 1) * 4, 4);
      EXPECT_EQ(row, nn::tta_column(s.data.frames, t, 13));
    }
  }
  EXPECT_GT(lengths.size(), 2u);  // the cuts vary in length
  expect_validation_matches(e, run);
  expect_normalization_matches(eo.dir, fx.options.out);
}

TEST(TrainExport, BadOptionsAreNamed) {
  Fixture fx = make_fixture("train-export-bad", 0);
  ExportOptions eo;
  eo.dir = fx.dir / "export";
  eo.shard_bytes = 100;
  auto r = export_training_data(fx.data, fx.profile, fx.options, eo);
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("--shard-mb"), std::string::npos) << r.message();
  eo.shard_bytes = 2048;  // one sequence of 14 frames (with INTER's frames) needs 7,656 bytes
  r = export_training_data(fx.data, fx.profile, fx.options, eo);
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("more than the shard limit of 2048 (raise --shard-mb)"), std::string::npos) << r.message();
}

}  // namespace
}  // namespace inbetween
