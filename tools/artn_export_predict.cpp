// The C++ runtime on an export's validation sequences: loads a model file (core/io/model_file,
// as eval and the studio do), runs free-running inference (nn::Artn::generate) on every
// validation group of an `inbetween dataset --export` folder and writes the predictions, plus the
// validation loss train() would compute for the model. Not a test on its own: `torch_train.py
// selftest parity` (ctest torch_train.parity) compares it with PyTorch.
//
//   artn_export_predict --model M.safetensors --export DIR --out P.safetensors
// Writes <group>.predictions (n, L − 1, D): î_2 … î_L in normalized units; prints one JSON line
// {"val_loss", "groups", "sequences"}.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>

#include "core/io/json.hpp"
#include "core/io/model_file.hpp"
#include "core/io/safetensors.hpp"
#include "core/io/text_file.hpp"
#include "core/nn/artn.hpp"
#include "core/train/trainer.hpp"

namespace inbetween {
namespace {

constexpr const char* kUsage = "usage: artn_export_predict --model M.safetensors --export DIR --out P.safetensors\n";

Status run(const std::filesystem::path& model_path, const std::filesystem::path& dir, const std::filesystem::path& out) {
  auto model = load_model(model_path);
  if (!model) return Error{model.message()};
  const std::filesystem::path manifest_path = dir / "manifest.json";
  auto text = read_text_file(manifest_path);
  if (!text) return Error{text.message()};
  auto manifest = parse_json(*text);
  if (!manifest) return Error{manifest_path.string() + ": " + manifest.message()};
  const Json* parts = manifest->find("parts");
  const Json* val = parts ? parts->find("validation") : nullptr;
  const Json* groups = val ? val->find("groups") : nullptr;
  if (!groups || !groups->is_array()) return Error{manifest_path.string() + ": parts.validation.groups is missing"};
  const int D = model->net.shape().feature_dim;
  nn::SequenceBatch<float> batch;
  set_loss(model->info.recipe, model->info.normalizer, batch);
  nn::ArtnWorkspace<float> ws;
  TensorDict result;
  std::map<std::string, TensorDict> shards;
  double loss_sum = 0;
  long sequences = 0;
  for (const Json& g : groups->as_array()) {
    const Json* name = g.find("name");
    const Json* shard = g.find("shard");
    const Json* frames = g.find("frames");
    const Json* count = g.find("count");
    if (!name || !name->is_string() || !shard || !shard->is_string() || !frames || !frames->is_number() || !count ||
        !count->is_number())
      return Error{manifest_path.string() + ": a validation group needs name, shard, frames and count"};
    const std::string& n = name->as_string();
    if (!shards.count(shard->as_string())) {
      auto d = read_safetensors(dir / shard->as_string());
      if (!d) return Error{d.message()};
      shards[shard->as_string()] = std::move(*d);
    }
    const TensorDict& s = shards[shard->as_string()];
    const int L = static_cast<int>(frames->as_number()), B = static_cast<int>(count->as_number());
    auto truth = get_float_tensor(s, n + ".truth", {B, L, D});
    auto target = get_float_tensor(s, n + ".target", {B, D});
    if (!truth || !target) return Error{(dir / shard->as_string()).string() + ": " + (!truth ? truth.message() : target.message())};
    const bool residual = model->info.recipe.residual;
    batch.residual = residual;
    batch.resize(D, L, B);
    std::vector<float> base_rows;
    if (residual) {
      auto base = get_float_tensor(s, n + ".base", {B, L, D});
      if (!base) return Error{(dir / shard->as_string()).string() + ": " + base.message()};
      base_rows = std::move(*base);
    }
    // (B, L, D) rows -> frame-major (D, L·B) columns t·B + b.
    for (int b = 0; b < B; ++b) {
      for (int t = 0; t < L; ++t) {
        const size_t row = (static_cast<size_t>(b) * L + t) * D;
        std::memcpy(batch.truth.col(static_cast<Eigen::Index>(t) * B + b).data(), truth->data() + row, sizeof(float) * D);
        if (residual)
          std::memcpy(batch.base.col(static_cast<Eigen::Index>(t) * B + b).data(), base_rows.data() + row, sizeof(float) * D);
      }
      std::memcpy(batch.target.col(b).data(), target->data() + static_cast<size_t>(b) * D, sizeof(float) * D);
    }
    nn::Matrix<float> first = batch.truth.leftCols(B);
    nn::Matrix<float> predicted(D, static_cast<Eigen::Index>(L) * B);
    model->net.generate(first, batch.target, residual ? nn::Matrix<float>(batch.base) : nn::Matrix<float>(), L, ws, predicted);
    std::vector<float> rows(static_cast<size_t>(B) * (L - 1) * D);
    for (int b = 0; b < B; ++b)
      for (int t = 1; t < L; ++t)
        std::memcpy(rows.data() + (static_cast<size_t>(b) * (L - 1) + (t - 1)) * D,
                    predicted.col(static_cast<Eigen::Index>(t) * B + b).data(), sizeof(float) * D);
    if (auto st = put_float_tensor(result, n + ".predictions", {B, L - 1, D}, rows); !st) return st;
    loss_sum += static_cast<double>(model->net.loss_only(batch, nn::Feedback::kFreeRunning, ws)) * B;
    sequences += B;
  }
  if (sequences == 0) return Error{manifest_path.string() + ": no validation sequences"};
  char loss[64];
  std::snprintf(loss, sizeof loss, "%.17g", loss_sum / static_cast<double>(sequences));
  result.metadata["val_loss"] = loss;
  if (auto st = write_safetensors(out, result); !st) return st;
  std::printf("{\"val_loss\": %s, \"groups\": %zu, \"sequences\": %ld}\n", loss, groups->as_array().size(), sequences);
  return Status::ok();
}

}  // namespace
}  // namespace inbetween

int main(int argc, char** argv) {
  std::string model, dir, out;
  for (int k = 1; k < argc; k += 2) {
    const std::string flag = argv[k];
    if (k + 1 >= argc) {
      std::fprintf(stderr, "%s: missing value\n%s", flag.c_str(), inbetween::kUsage);
      return 2;
    }
    if (flag == "--model") model = argv[k + 1];
    else if (flag == "--export") dir = argv[k + 1];
    else if (flag == "--out") out = argv[k + 1];
    else {
      std::fprintf(stderr, "unknown flag %s\n%s", flag.c_str(), inbetween::kUsage);
      return 2;
    }
  }
  if (model.empty() || dir.empty() || out.empty()) {
    std::fprintf(stderr, "%s", inbetween::kUsage);
    return 2;
  }
  auto s = inbetween::run(model, dir, out);
  if (!s) {
    std::fprintf(stderr, "artn_export_predict: %s\n", s.message().c_str());
    return 1;
  }
  return 0;
}
