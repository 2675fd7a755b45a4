// Checkpoint = model tensors (fp32) + optimizer moments + loop position (see checkpoint.hpp).
#include "core/train/checkpoint.hpp"

#include <cmath>

#include "core/io/json.hpp"

namespace inbetween {

namespace {

Result<double> meta_number(const TensorDict& d, const std::string& key, const std::string& source) {
  auto it = d.metadata.find(key);
  if (it == d.metadata.end()) return Error{source + ": checkpoint field \"" + key + "\" is missing"};
  auto j = parse_json(it->second);
  if (!j || !j->is_number()) return Error{source + ": checkpoint field \"" + key + "\" is not a number"};
  return j->as_number();
}

}  // namespace

Status save_checkpoint(const std::filesystem::path& path, const Model& m, const nn::Optimizer<float>& opt,
                       const CheckpointState& s) {
  auto d = model_to_tensors(m, DType::kF32);
  if (!d) return Error{path.string() + ": " + d.message()};
  const auto n = static_cast<std::int64_t>(m.net.params().size());
  for (auto [name, moment] : {std::pair{"optim.first_moment", &opt.first_moment()}, {"optim.second_moment", &opt.second_moment()}})
    if (moment->size() > 0)
      if (auto st = put_float_tensor(*d, name, {n}, std::span<const float>(moment->data(), moment->size())); !st)
        return st;
  if (s.weight_average.size() > 0) {
    if (s.weight_average.size() != n) return Error{path.string() + ": weight average has the wrong size"};
    if (auto st = put_float_tensor(*d, "train.weight_average", {n},
                                   std::span<const float>(s.weight_average.data(), s.weight_average.size()));
        !st)
      return st;
  }
  auto& md = d->metadata;
  md["ckpt.epochs_done"] = std::to_string(s.epochs_done);
  md["ckpt.next_batch"] = std::to_string(s.next_batch);
  md["ckpt.loss_sum"] = write_json(Json(s.loss_sum));
  md["ckpt.best_val_loss"] = std::isfinite(s.best_val_loss) ? write_json(Json(s.best_val_loss)) : "1e308";
  md["ckpt.best_epoch"] = std::to_string(s.best_epoch);
  md["ckpt.epochs_since_best"] = std::to_string(s.epochs_since_best);
  md["ckpt.step_count"] = std::to_string(opt.step_count());
  md["ckpt.optimizer"] = opt.kind() == nn::OptimizerKind::kAdam ? "adam" : "sgd";
  md["ckpt.options"] = m.info.training_config;
  return write_safetensors(path, *d);
}

Status load_checkpoint(const std::filesystem::path& path, Model& m, nn::Optimizer<float>& opt, CheckpointState& s) {
  const std::string src = path.string();
  auto d = read_safetensors(path);
  if (!d) return Error{d.message()};
  auto loaded = model_from_tensors(*d, src);
  if (!loaded) return Error{loaded.message()};
  const auto& a = loaded->net.shape();
  const auto& b = m.net.shape();
  if (a.feature_dim != b.feature_dim || a.hidden != b.hidden || a.encoder != b.encoder || a.dec1 != b.dec1 ||
      a.dec2 != b.dec2)
    return Error{src + ": checkpoint network shape differs from the one requested"};
  auto kind = d->metadata.find("ckpt.optimizer");
  const std::string want = opt.kind() == nn::OptimizerKind::kAdam ? "adam" : "sgd";
  if (kind == d->metadata.end() || kind->second != want)
    return Error{src + ": checkpoint optimizer is not " + want};
  const auto n = static_cast<std::int64_t>(m.net.params().size());
  for (auto [name, moment] : {std::pair{"optim.first_moment", &opt.first_moment()}, {"optim.second_moment", &opt.second_moment()}}) {
    if (moment->size() == 0) continue;
    auto v = get_float_tensor(*d, name, {n});
    if (!v) return Error{src + ": " + v.message()};
    *moment = Eigen::Map<const nn::Vector<float>>(v->data(), n);
  }
  s.weight_average.resize(0);
  if (d->tensors.count("train.weight_average")) {
    auto v = get_float_tensor(*d, "train.weight_average", {n});
    if (!v) return Error{src + ": " + v.message()};
    s.weight_average = Eigen::Map<const nn::Vector<float>>(v->data(), n);
  }
  double fields[7];
  const char* keys[7] = {"ckpt.epochs_done", "ckpt.next_batch", "ckpt.loss_sum", "ckpt.best_val_loss",
                         "ckpt.best_epoch", "ckpt.epochs_since_best", "ckpt.step_count"};
  for (int k = 0; k < 7; ++k) {
    auto v = meta_number(*d, keys[k], src);
    if (!v) return Error{v.message()};
    fields[k] = *v;
  }
  s.epochs_done = static_cast<int>(fields[0]);
  s.next_batch = static_cast<int>(fields[1]);
  s.loss_sum = fields[2];
  s.best_val_loss = fields[3];
  s.best_epoch = static_cast<int>(fields[4]);
  s.epochs_since_best = static_cast<int>(fields[5]);
  opt.set_step_count(static_cast<std::int64_t>(fields[6]));
  auto options = d->metadata.find("ckpt.options");
  s.options_json = options == d->metadata.end() ? "{}" : options->second;
  const std::uint64_t fingerprint = loaded->info.data_fingerprint;
  m.net.params().values() = loaded->net.params().values();
  m.info = loaded->info;
  m.info.data_fingerprint = fingerprint;
  return Status::ok();
}

}  // namespace inbetween
