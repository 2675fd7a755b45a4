// The trainer's sequences -> safetensors shards and a manifest (see export.hpp). Every sequence
// is produced by the trainer's own classes (SequenceSet, SampledSequences, draw_cuts,
// validation_cuts) and gathered into a SequenceBatch as a training step would be.
#include "core/train/export.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <tuple>
#include <numeric>
#include <optional>
#include <system_error>

#include "core/io/json.hpp"
#include "core/io/model_file.hpp"
#include "core/io/safetensors.hpp"
#include "core/io/text_file.hpp"
#include "core/nn/artn_params.hpp"
#include "core/nn/optimizer.hpp"
#include "core/train/sampled_sequences.hpp"
#include "core/train/sequence_set.hpp"

namespace inbetween {

namespace {

const char* loss_kind_name(nn::LossKind k) { return k == nn::LossKind::kSquared ? "squared" : "frame_norm"; }

// Collects groups into shards of at most `limit` tensor bytes and writes each when full.
class ShardWriter {
 public:
  ShardWriter(std::filesystem::path dir, std::int64_t limit) : dir_(std::move(dir)), limit_(limit) {}

  // Adds the B sequences of `batch` as group `name` (tensors as in export.hpp); `fields` gets
  // the group's manifest entry (name, shard, frames, count) added.
  // With `with_mask`, also the batch's teacher mask as <name>.teacher_mask U8 (B, L).
  Status add(const std::string& name, const nn::SequenceBatch<float>& batch, int tta_rows, Json fields, Json& groups,
             bool with_mask = false) {
    const int D = static_cast<int>(batch.truth.rows()), L = batch.frames, B = batch.batch;
    const std::int64_t seq_bytes = static_cast<std::int64_t>(L) * D * 4;
    const std::int64_t bytes = static_cast<std::int64_t>(B) * (seq_bytes * (batch.residual ? 2 : 1) + D * 4) +
                               (tta_rows > 0 ? (L - 1) * 4 : 0) + (with_mask ? static_cast<std::int64_t>(B) * L : 0);
    if (bytes > limit_)
      return Error{"group " + name + " needs " + std::to_string(bytes) + " bytes, more than the shard limit of " +
                   std::to_string(limit_) + " (raise --shard-mb)"};
    if (pending_bytes_ + bytes > limit_)
      if (auto s = flush(); !s) return s;
    std::vector<float> rows(static_cast<size_t>(B) * L * D);
    auto frame_major_to_rows = [&](const nn::Matrix<float>& m) {
      // m (D, L·B), column t·B + b -> rows[(b·L + t)·D + d]
      for (int b = 0; b < B; ++b)
        for (int t = 0; t < L; ++t)
          std::memcpy(rows.data() + (static_cast<size_t>(b) * L + t) * D, m.col(static_cast<Eigen::Index>(t) * B + b).data(),
                      sizeof(float) * D);
    };
    frame_major_to_rows(batch.truth);
    Status s = put_float_tensor(pending_, name + ".truth", {B, L, D}, rows);
    if (s && batch.residual) {
      frame_major_to_rows(batch.base);
      s = put_float_tensor(pending_, name + ".base", {B, L, D}, rows);
    }
    if (s) {
      std::vector<float> target(static_cast<size_t>(B) * D);
      for (int b = 0; b < B; ++b) std::memcpy(target.data() + static_cast<size_t>(b) * D, batch.target.col(b).data(), sizeof(float) * D);
      s = put_float_tensor(pending_, name + ".target", {B, D}, target);
    }
    if (!s) return s;
    if (tta_rows > 0) {
      Tensor t;
      t.dtype = DType::kI32;
      t.shape = {L - 1};
      t.bytes.resize(static_cast<size_t>(L - 1) * 4);
      for (int step = 1; step < L; ++step) {
        const std::int32_t row = nn::tta_column(L, step, tta_rows);
        std::memcpy(t.bytes.data() + static_cast<size_t>(step - 1) * 4, &row, 4);  // little-endian x86-64
      }
      pending_.tensors[name + ".tta"] = std::move(t);
    }
    if (with_mask) pending_.tensors[name + ".teacher_mask"] = mask_tensor(batch.teacher_mask);
    pending_bytes_ += bytes;
    fields.set("name", name);
    fields.set("shard", shard_name(static_cast<int>(written_.size())));
    fields.set("frames", L);
    fields.set("count", B);
    groups.push_back(std::move(fields));
    return Status::ok();
  }

  // Adds one tensor of its own (the fixed-length schedule); `fields` gets name and shard.
  Status add_tensor(const std::string& name, Tensor t, Json fields, Json& list) {
    const auto bytes = static_cast<std::int64_t>(t.bytes.size());
    if (bytes > limit_)
      return Error{"tensor " + name + " needs " + std::to_string(bytes) + " bytes, more than the shard limit of " +
                   std::to_string(limit_) + " (raise --shard-mb)"};
    if (pending_bytes_ + bytes > limit_)
      if (auto s = flush(); !s) return s;
    pending_.tensors[name] = std::move(t);
    pending_bytes_ += bytes;
    fields.set("name", name);
    fields.set("shard", shard_name(static_cast<int>(written_.size())));
    list.push_back(std::move(fields));
    return Status::ok();
  }

  // mask (L, B) -> U8 (B, L): row b is sequence b's mask over its frames.
  static Tensor mask_tensor(const nn::MaskMatrix& mask) {
    Tensor t;
    t.dtype = DType::kU8;
    t.shape = {mask.cols(), mask.rows()};
    t.bytes.resize(static_cast<size_t>(mask.size()));
    for (Eigen::Index b = 0; b < mask.cols(); ++b)
      for (Eigen::Index k = 0; k < mask.rows(); ++k) t.bytes[static_cast<size_t>(b * mask.rows() + k)] = mask(k, b);
    return t;
  }

  Status flush() {
    if (pending_.tensors.empty()) return Status::ok();
    const std::string file = shard_name(static_cast<int>(written_.size()));
    pending_.metadata["format"] = kExportFormat;
    if (auto s = write_safetensors(dir_ / file, pending_); !s) return s;
    Json entry = Json::object();
    entry.set("file", file);
    entry.set("bytes", static_cast<double>(pending_bytes_));
    written_.push_back(std::move(entry));
    total_bytes_ += pending_bytes_;
    pending_ = TensorDict{};
    pending_bytes_ = 0;
    return Status::ok();
  }

  const std::vector<Json>& written() const { return written_; }
  std::int64_t total_bytes() const { return total_bytes_; }

 private:
  static std::string shard_name(int k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "shard-%05d.safetensors", k);
    return buf;
  }
  std::filesystem::path dir_;
  std::int64_t limit_;
  TensorDict pending_;
  std::int64_t pending_bytes_ = 0, total_bytes_ = 0;
  std::vector<Json> written_;
};

}  // namespace

Result<ExportSummary> export_training_data(const Dataset& d, const JointProfile& profile, const TrainOptions& o,
                                           const ExportOptions& e, const std::function<void(const std::string&)>& say) {
  if (auto s = validate(o); !s) return Error{s.message()};
  if (e.shard_bytes < 1024) return Error{"--shard-mb: a shard must hold at least 1 KiB"};
  if (e.epochs < 1) return Error{"--export-epochs must be at least 1"};
  if (d.augmented.size() < static_cast<size_t>(o.batch))
    return Error{"only " + std::to_string(d.augmented.size()) + " training windows: fewer than one minibatch of " +
                 std::to_string(o.batch)};
  auto planned = plan_training(d, profile, o);
  if (!planned) return Error{planned.message()};
  const TrainingPlan& plan = *planned;
  const Normalizer& z = plan.info.normalizer;
  const int f = d.options.frames, B = o.batch, D = plan.shape.feature_dim, T = plan.shape.tta;
  std::error_code ec;
  std::filesystem::create_directories(e.dir, ec);
  if (ec) return Error{e.dir.string() + ": cannot create the export folder: " + ec.message()};

  // The untrained model: the other trainer's start and the metadata of the file it writes.
  const Model init = initial_model(plan, o);
  if (auto s = save_model(e.dir / "init.safetensors", init); !s) return Error{s.message()};

  nn::SequenceBatch<float> batch;
  set_loss(o.recipe, z, batch);
  {
    TensorDict common;
    common.metadata["format"] = kExportFormat;
    const Eigen::VectorXf w = batch.loss_weight.size() ? Eigen::VectorXf(batch.loss_weight) : Eigen::VectorXf::Ones(D);
    Status s = put_float_tensor(common, "norm.mean", {D}, std::span<const float>(z.mean.data(), D));
    if (s) s = put_float_tensor(common, "norm.std", {D}, std::span<const float>(z.std.data(), D));
    if (s) s = put_float_tensor(common, "loss.weight", {D}, std::span<const float>(w.data(), D));
    if (s) s = write_safetensors(e.dir / "common.safetensors", common);
    if (!s) return Error{s.message()};
  }

  ShardWriter shards(e.dir, e.shard_bytes);
  Json train_groups = Json::array(), val_groups = Json::array(), schedule = Json::array();
  ExportSummary summary;
  const int n_train_windows = static_cast<int>(d.augmented.size());
  const int batches = n_train_windows / B;  // train() drops the remainder
  auto group_name = [](const char* part, int k) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%s.%06d", part, k);
    return std::string(buf);
  };
  if (plan.variable) {
    const SampledSequences train_cuts(d, d.augmented, z, plan.prep);
    const SampledSequences val_cuts(d, d.validation_or_test(), z, plan.prep);
    int k = 0;
    for (int epoch = 0; epoch < e.epochs; ++epoch) {
      const std::vector<int> order = epoch_order(n_train_windows, o.seed, epoch);
      for (int b = 0; b < batches; ++b) {
        const int* ids = order.data() + static_cast<size_t>(b) * B;
        const std::vector<Cut> cuts = draw_cuts(cut_seed(o.seed, epoch, b), ids, B, d.options.min_frames, f, f);
        train_cuts.gather(cuts.data(), B, batch);
        nn::draw_teacher_mask(teacher_mask_seed(o.seed, epoch, b), o.teacher_probability, batch.teacher_mask);
        Json fields = Json::object();
        fields.set("epoch", epoch);
        fields.set("batch", b);
        if (auto s = shards.add(group_name("train", k++), batch, T, std::move(fields), train_groups, true); !s)
          return Error{s.message()};
        summary.train_sequences += B;
      }
      if (say) say("exported epoch " + std::to_string(epoch + 1) + "/" + std::to_string(e.epochs) + " of cuts");
    }
    const std::vector<Cut> val_list = validation_cuts(val_cuts.size(), d.options.min_frames, f);
    k = 0;
    for (size_t start = 0; start < val_list.size();) {  // the minibatches of train()'s validation loss
      size_t n = 1;
      while (start + n < val_list.size() && n < static_cast<size_t>(B) && val_list[start + n].frames == val_list[start].frames) ++n;
      val_cuts.gather(val_list.data() + start, static_cast<int>(n), batch);
      if (auto s = shards.add(group_name("validation", k++), batch, T, Json::object(), val_groups); !s)
        return Error{s.message()};
      summary.validation_sequences += static_cast<std::int64_t>(n);
      start += n;
    }
  } else {
    const SequenceSet train_set(d, d.augmented, z, plan.prep);
    const SequenceSet val_set(d, d.validation_or_test(), z, plan.prep);
    // Rows per group: as many whole sequences as a shard holds, at most 4096.
    const std::int64_t seq_bytes = static_cast<std::int64_t>(f) * D * 4 * (plan.prep.residual ? 2 : 1) + D * 4;
    const int rows = static_cast<int>(std::max<std::int64_t>(1, std::min<std::int64_t>(4096, e.shard_bytes / seq_bytes)));
    for (const auto& [set, part, groups] :
         {std::tuple{&train_set, "train", &train_groups}, std::tuple{&val_set, "validation", &val_groups}}) {
      std::vector<int> ids(static_cast<size_t>(set->size()));
      std::iota(ids.begin(), ids.end(), 0);
      int k = 0;
      for (int start = 0; start < set->size(); start += rows) {
        const int n = std::min(rows, set->size() - start);
        set->gather(ids.data() + start, n, batch);
        Json fields = Json::object();
        fields.set("first", start);
        if (auto s = shards.add(group_name(part, k++), batch, 0, std::move(fields), *groups); !s) return Error{s.message()};
      }
      (std::string(part) == "train" ? summary.train_sequences : summary.validation_sequences) = set->size();
    }
    // The trainer's schedule of the first epochs: its order of the set and each batch's mask.
    for (int epoch = 0; epoch < e.epochs; ++epoch) {
      const std::vector<int> order = epoch_order(n_train_windows, o.seed, epoch);
      Tensor ot;
      ot.dtype = DType::kI32;
      ot.shape = {n_train_windows};
      ot.bytes.resize(order.size() * 4);
      std::memcpy(ot.bytes.data(), order.data(), order.size() * 4);  // int32 little-endian on x86-64
      Tensor mt;
      mt.dtype = DType::kU8;
      mt.shape = {batches, B, f};
      mt.bytes.reserve(static_cast<size_t>(batches) * B * f);
      nn::MaskMatrix mask(f, B);
      for (int b = 0; b < batches; ++b) {
        nn::draw_teacher_mask(teacher_mask_seed(o.seed, epoch, b), o.teacher_probability, mask);
        const Tensor one = ShardWriter::mask_tensor(mask);
        mt.bytes.insert(mt.bytes.end(), one.bytes.begin(), one.bytes.end());
      }
      const std::string name = group_name("schedule", epoch);
      Json fields = Json::object();
      fields.set("epoch", epoch);
      if (auto s = shards.add_tensor(name + ".order", std::move(ot), fields, schedule); !s) return Error{s.message()};
      if (auto s = shards.add_tensor(name + ".teacher_mask", std::move(mt), fields, schedule); !s) return Error{s.message()};
    }
  }
  if (auto s = shards.flush(); !s) return Error{s.message()};

  Json shard_list = Json::array();
  for (const Json& j : shards.written()) shard_list.push_back(j);
  Json m = Json::object();
  m.set("format", kExportFormat);
  m.set("command", e.command);
  m.set("code_version", library_version());
  m.set("init_model", "init.safetensors");
  m.set("common", "common.safetensors");
  m.set("feature_dim", D);
  m.set("frames", f);
  m.set("min_frames", d.options.min_frames);
  m.set("variable", plan.variable);
  m.set("tta_rows", T);
  m.set("residual", plan.prep.residual);
  m.set("loss", loss_kind_name(batch.loss));
  m.set("loss_epsilon", nn::kFrameNormEpsilon);
  m.set("fps", plan.info.fps);
  m.set("profile", profile_json(profile));  // rest offsets: init.safetensors, profile.rest_offsets_cm
  m.set("recipe", recipe_json(o.recipe));
  auto config = parse_json(plan.info.training_config);
  m.set("training_config", config ? *config : Json::object());
  // The optimizer and loop of train() (TrainOptions; trainer.hpp).
  Json t = Json::object();
  t.set("batch", B);
  t.set("epochs", o.epochs);
  t.set("learning_rate", o.learning_rate);
  t.set("optimizer", o.optimizer);
  t.set("momentum", o.momentum);
  t.set("adam_beta1", nn::Optimizer<float>::kAdamBeta1);
  t.set("adam_beta2", nn::Optimizer<float>::kAdamBeta2);
  t.set("adam_epsilon", nn::Optimizer<float>::kAdamEpsilon);
  t.set("weight_decay", o.recipe.weight_decay);
  t.set("clip_norm", o.clip_norm);
  t.set("teacher_probability", o.teacher_probability);
  t.set("seed", static_cast<double>(o.seed));
  t.set("patience", o.patience);
  t.set("average_decay", o.average_decay);
  t.set("batches_per_epoch", batches);
  t.set("epoch_zero", o.recipe.residual || plan.start.has_value());  // the untrained network is validated first
  m.set("train", t);
  m.set("shards", shard_list);
  m.set("shard_bytes_limit", static_cast<double>(e.shard_bytes));
  Json parts = Json::object();
  Json tr = Json::object();
  tr.set("sequences", static_cast<double>(summary.train_sequences));
  tr.set("windows", n_train_windows);
  tr.set("epochs", e.epochs);
  tr.set("groups", train_groups);
  if (!plan.variable) tr.set("schedule", schedule);
  Json va = Json::object();
  va.set("sequences", static_cast<double>(summary.validation_sequences));
  va.set("groups", val_groups);
  parts.set("train", tr);
  parts.set("validation", va);
  m.set("parts", parts);
  if (auto s = write_file_atomic(e.dir / "manifest.json", write_json_pretty(m) + "\n"); !s) return Error{s.message()};
  summary.shards = static_cast<int>(shards.written().size());
  summary.bytes = shards.total_bytes();
  return summary;
}

}  // namespace inbetween
