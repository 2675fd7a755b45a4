// Writes ARTN parity fixtures for tools/artn_torch.py: seeded weights, a random batch with a mixed
// teacher mask, and the C++ loss, inference output and every parameter gradient (file layout in
// the docstring of artn_torch.py). Not a test on its own: `artn_torch.py check` (ctest
// torch_parity) runs it and compares with PyTorch.
//
//   artn_parity_dump --out DIR [--shape small|paper] [--scalar double|float] [--seed N]
//                    [--frames F] [--batch B] [--config NAME] [--corrupt grad-sign|weight]
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "core/nn/artn.hpp"
#include "core/nn/batch.hpp"
#include "core/random.hpp"
#include "core/result.hpp"
#include "core/io/safetensors.hpp"

namespace inbetween {
namespace {

// P(m_t = 1) of the fixture mask: far from 0 and 1 so both branches of the feedback are covered
// (training uses nn::kTeacherForcingProbability = 0.2).
constexpr double kFixtureTeacherProbability = 0.5;
// Biases are initialised to 0; the fixture adds U(-kBiasNoise, kBiasNoise) so that a missing bias
// in either implementation changes the outputs.
constexpr double kBiasNoise = 0.1;
// Ground-truth frames and targets are N(0, kFeatureStddev²) in normalized feature units.
constexpr double kFeatureStddev = 0.5;
// --corrupt weight adds this to one weight of the written model (the C++ results stay).
constexpr double kWeightCorruption = 1e-2;

struct Options {
  std::filesystem::path out;
  std::string shape = "small";
  std::string scalar = "double";
  std::string config;
  std::string corrupt;  // "", "grad-sign" or "weight"
  uint64_t seed = 20240601;
  int frames = 0;  // 0: the shape's default
  int batch = 0;
};

constexpr const char* kUsage =
    "usage: artn_parity_dump --out DIR [--shape small|paper] [--scalar double|float] [--seed N]\n"
    "                        [--frames F] [--batch B] [--config NAME] [--corrupt grad-sign|weight]\n";

Result<Options> parse_args(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const std::string flag = argv[k];
    if (k + 1 >= argc) return Error{flag + ": missing value\n" + kUsage};
    const std::string value = argv[++k];
    try {
      if (flag == "--out") o.out = value;
      else if (flag == "--shape") o.shape = value;
      else if (flag == "--scalar") o.scalar = value;
      else if (flag == "--config") o.config = value;
      else if (flag == "--corrupt") o.corrupt = value;
      else if (flag == "--seed") o.seed = std::stoull(value);
      else if (flag == "--frames") o.frames = std::stoi(value);
      else if (flag == "--batch") o.batch = std::stoi(value);
      else return Error{"unknown flag " + flag + "\n" + kUsage};
    } catch (const std::exception&) {
      return Error{flag + ": not a number: " + value};
    }
  }
  if (o.out.empty()) return Error{std::string("--out is required\n") + kUsage};
  if (o.shape != "small" && o.shape != "paper") return Error{"--shape: expected small or paper"};
  if (o.scalar != "double" && o.scalar != "float") return Error{"--scalar: expected double or float"};
  if (!o.corrupt.empty() && o.corrupt != "grad-sign" && o.corrupt != "weight")
    return Error{"--corrupt: expected grad-sign or weight"};
  // Paper shape: B = 8 reaches the packed float kernels (ArtnWorkspace::kPackedMinBatch).
  if (o.frames == 0) o.frames = o.shape == "small" ? 7 : 10;
  if (o.batch == 0) o.batch = o.shape == "small" ? 3 : 8;
  if (o.frames < 3 || o.batch < 1) return Error{"need --frames >= 3 and --batch >= 1"};
  if (o.config.empty()) o.config = o.shape + "-" + o.scalar;
  return o;
}

nn::ArtnShape shape_for(const std::string& name) {
  if (name == "paper") return nn::ArtnShape{};  // D 66, H 512, E 512, 256, 128
  nn::ArtnShape s;
  s.feature_dim = 5;
  s.hidden = 7;
  s.encoder = 6;
  s.dec1 = 4;
  s.dec2 = 3;
  return s;
}

template <class Scalar>
Status put(TensorDict& dict, const std::string& name, std::vector<int64_t> shape, const Scalar* data,
           size_t count) {
  constexpr DType kStored = std::is_same_v<Scalar, double> ? DType::kF64 : DType::kF32;
  return put_float_tensor(dict, name, std::move(shape), std::span<const Scalar>(data, count), kStored);
}

// The first error of a list of statuses.
Status first_error(std::initializer_list<Status> statuses) {
  for (const Status& s : statuses)
    if (!s) return s;
  return Status::ok();
}

template <class Scalar>
Status run(const Options& o) {
  const nn::ArtnShape shape = shape_for(o.shape);
  const int D = shape.feature_dim, f = o.frames, B = o.batch;
  nn::Artn<Scalar> model(shape);
  model.init(o.seed);
  nn::ParamBuffer<Scalar>& params = model.params();
  Xoshiro256ss rng(o.seed ^ 0x5DEECE66Dull);
  for (const nn::TensorInfo& t : params.tensors()) {
    if (t.shape.size() != 1) continue;
    Scalar* bias = params.data() + t.offset;
    for (size_t k = 0; k < t.numel; ++k) bias[k] += static_cast<Scalar>(rng.uniform(-kBiasNoise, kBiasNoise));
  }

  nn::SequenceBatch<Scalar> batch;
  batch.resize(D, f, B);
  for (Eigen::Index k = 0; k < batch.truth.size(); ++k)
    batch.truth.data()[k] = static_cast<Scalar>(kFeatureStddev * rng.normal());
  for (Eigen::Index k = 0; k < batch.target.size(); ++k)
    batch.target.data()[k] = static_cast<Scalar>(kFeatureStddev * rng.normal());
  nn::draw_teacher_mask(o.seed + 1, kFixtureTeacherProbability, batch.teacher_mask);
  int forced = 0;
  for (int t = 1; t + 1 < f; ++t)
    for (int b = 0; b < B; ++b) forced += batch.teacher_mask(t, b);
  // Both kinds of step must occur; fix the draw deterministically if it is all one kind.
  if (forced == 0) {
    batch.teacher_mask(1, 0) = 1;
    forced = 1;
  } else if (forced == (f - 2) * B) {
    batch.teacher_mask(1, 0) = 0;
    --forced;
  }
  if (Status s = batch.validate(D); !s) return s;

  nn::ArtnWorkspace<Scalar> ws;
  model.zero_grad();
  const Scalar loss = model.forward_backward(batch, ws);
  const Scalar loss_free = model.loss_only(batch, nn::Feedback::kFreeRunning, ws);
  nn::Matrix<Scalar> generated(D, static_cast<Eigen::Index>(f) * B);  // block 0 = i_1
  model.generate(batch.truth.leftCols(B), batch.target, f, ws, generated);

  TensorDict weights, inputs, expect;
  const std::map<std::string, std::string> metadata = {
      {"config", o.config}, {"shape", o.shape}, {"scalar", o.scalar},
      {"seed", std::to_string(o.seed)}, {"format", "inbetween-artn-parity-1"}};
  weights.metadata = inputs.metadata = expect.metadata = metadata;
  for (const nn::TensorInfo& t : params.tensors()) {
    if (Status s = first_error({put(weights, t.name, t.shape, params.data() + t.offset, t.numel),
                                put(expect, "grad." + t.name, t.shape, params.grad_data() + t.offset,
                                    t.numel)});
        !s)
      return s;
  }
  // (D, f·B) column-major is (f, B, D) row-major; the mask is transposed to row-major (f, B).
  std::vector<uint8_t> mask_rows(static_cast<size_t>(f) * B);
  for (int t = 0; t < f; ++t)
    for (int b = 0; b < B; ++b) mask_rows[static_cast<size_t>(t) * B + b] = batch.teacher_mask(t, b);
  inputs.tensors["teacher_mask"] = Tensor{DType::kU8, {f, B}, mask_rows};
  const size_t frame_values = static_cast<size_t>(B) * D;
  if (Status s = first_error(
          {put(inputs, "truth", {f, B, D}, batch.truth.data(), frame_values * f),
           put(inputs, "target", {B, D}, batch.target.data(), frame_values),
           put(expect, "loss", {}, &loss, 1), put(expect, "loss_free", {}, &loss_free, 1),
           put(expect, "free_predictions", {f - 1, B, D}, generated.data() + frame_values,
               frame_values * (f - 1))});
      !s)
    return s;

  if (o.corrupt == "grad-sign") {  // the largest element of grad.lstm.weight_hh changes sign
    Tensor& g = expect.tensors.at("grad.lstm.weight_hh");
    auto* values = reinterpret_cast<Scalar*>(g.bytes.data());
    const size_t n = g.bytes.size() / sizeof(Scalar);
    size_t largest = 0;
    for (size_t k = 1; k < n; ++k)
      if (std::abs(values[k]) > std::abs(values[largest])) largest = k;
    values[largest] = -values[largest];
  } else if (o.corrupt == "weight") {  // one weight of e3.1 differs from the one used above
    Tensor& w = weights.tensors.at("e3.1.weight");
    reinterpret_cast<Scalar*>(w.bytes.data())[0] += static_cast<Scalar>(kWeightCorruption);
  }

  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) return Error{o.out.string() + ": cannot create folder: " + ec.message()};
  if (Status s = first_error({write_safetensors(o.out / "model.safetensors", weights),
                              write_safetensors(o.out / "batch.safetensors", inputs),
                              write_safetensors(o.out / "expect.safetensors", expect)});
      !s)
    return s;
  std::printf("artn_parity_dump %s: D=%d H=%d f=%d B=%d, %d/%d steps teacher-forced, loss %.9g%s -> %s\n",
              o.config.c_str(), D, shape.hidden, f, B, forced, (f - 2) * B, static_cast<double>(loss),
              o.corrupt.empty() ? "" : (" (corrupted: " + o.corrupt + ")").c_str(), o.out.c_str());
  return Status::ok();
}

}  // namespace
}  // namespace inbetween

int main(int argc, char** argv) {
  using namespace inbetween;
  Result<Options> options = parse_args(argc, argv);
  if (!options) {
    const std::string& message = options.message();
    std::cerr << "artn_parity_dump: " << message;
    if (message.empty() || message.back() != '\n') std::cerr << '\n';
    return 2;
  }
  const Status s = options->scalar == "double" ? run<double>(*options) : run<float>(*options);
  if (!s) {
    std::cerr << "artn_parity_dump: " << s.message() << '\n';
    return 1;
  }
  return 0;
}
