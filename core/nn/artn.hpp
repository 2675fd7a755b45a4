// ARTN, the adapted Recurrent Transition Network (Rocha, Freire, Delgado, Figure 1; the exact
// contract is docs/artn.md): the model with all parameters in one flat buffer, one training pass
// with full backpropagation through time (gradients flow through fed-back predictions), the
// validation loss, and inference. Not the trainer: data, epochs and checkpoints live elsewhere.
//
// Training step (optimizer.hpp, batch.hpp, threads.hpp):
//   set_threads(2);
//   Artn<float> model(ArtnShape{});  model.init(seed);
//   Optimizer<float> adam(OptimizerKind::kAdam, model.params().size(), 5e-4f);
//   ArtnWorkspace<float> ws;  SequenceBatch<float> batch;  batch.resize(66, 30, 32);
//   /* fill batch.truth (D, f·B) and batch.target (D, B) */
//   draw_teacher_mask(step_seed, kTeacherForcingProbability, batch.teacher_mask);
//   model.zero_grad();
//   const float loss = model.forward_backward(batch, ws);
//   clip_grad_norm(model.params(), 1.0f);  adam.step(model.params());
// Inference (const model, so a UI thread and a worker can share it; one workspace each):
//   Matrix<float> out(66, 30 * B);  model.generate(i1, c, 30, ws, out);
//
// Threads: with B ≥ 2·8 the sequences are split over the OpenMP threads for the whole step
// loop (no synchronisation per step); the weight gradients are then products split by rows.
// Smaller batches split each product's rows instead. Results do not depend on the split
// beyond summation order.
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI
#include <cstddef>
#include <cstdint>
#include <memory>

#include "core/nn/artn_params.hpp"
#include "core/nn/batch.hpp"
#include "core/nn/param_buffer.hpp"
#include "core/nn/weight_operator.hpp"

namespace inbetween::nn {

// Which frames the model is fed at steps 2 … f−1.
enum class Feedback {
  kTeacherMask,  // SequenceBatch::teacher_mask decides per step and sequence (training)
  kFreeRunning,  // always the model's own predictions, mask ignored (inference, validation)
};

template <class Scalar>
class Artn;

// Precision of an inference snapshot (ArtnWorkspace::snapshot_inference_weights).
enum class InferencePrecision {
  kFloat,  // the parameters' values
  kHalf,   // IEEE fp16 weights, float arithmetic
};

// Every buffer one pass of Artn needs, sized on first use for (shape, frames, B) and reused:
// after the first call with the same sizes, forward_backward, loss_only and generate allocate
// nothing (float with a vector kernel, AVX2 or AVX-512; on the Eigen fallback Eigen's products
// allocate their own blocking buffers). One workspace per thread; a workspace never touches the parameters.
template <class Scalar>
class ArtnWorkspace {
 public:
  ArtnWorkspace();
  ~ArtnWorkspace();
  ArtnWorkspace(ArtnWorkspace&&) noexcept;
  ArtnWorkspace& operator=(ArtnWorkspace&&) noexcept;
  ArtnWorkspace(const ArtnWorkspace&) = delete;
  ArtnWorkspace& operator=(const ArtnWorkspace&) = delete;

  // Forces one product backend (tests compare them). By default: float with a vector kernel uses
  // kPacked for B ≥ kPackedMinBatch (weights copied into panels once per call: ~2 ms at paper
  // size) and kRowMajor below (reads the parameters in place); everything else uses kEigen.
  void set_backend(MatmulBackend backend);
  void set_auto_backend();
  static constexpr int kPackedMinBatch = 8;

  // Bytes held by the workspace's buffers (sequence activations, gradients, packed weights).
  size_t allocated_bytes() const;

  // Inference snapshot. By default generate() at B < kPackedMinBatch reads the parameters in
  // place (exact float, always current). A snapshot copies model's per-step weights into panels
  // that stream in one pass per step: kFloat (same values), or kHalf (IEEE fp16 weights, float
  // arithmetic: half the bytes, ~1.7× faster at B = 1 here; outputs differ from float by a few
  // 1e-4 of their scale over 60 frames, see test_nn_layers). Later generate() calls with this workspace and B < kPackedMinBatch use
  // it until clear_inference_snapshot(); take a new snapshot whenever the weights change.
  // generate() asserts that it is called with the model the snapshot was taken from.
  // float with a vector kernel only (packed::available()): elsewhere this is a no-op.
  void snapshot_inference_weights(const Artn<Scalar>& model, InferencePrecision precision);
  void clear_inference_snapshot();

 private:
  friend class Artn<Scalar>;
  struct State;
  std::unique_ptr<State> state_;
};

template <class Scalar>
class Artn {
 public:
  using MatrixRef = Eigen::Ref<Matrix<Scalar>>;
  using ConstMatrixRef = Eigen::Ref<const Matrix<Scalar>>;

  // Declares the parameters (all zero until init or a load into params()).
  explicit Artn(const ArtnShape& shape = ArtnShape{});

  const ArtnShape& shape() const { return shape_; }
  const ArtnTensorIds& ids() const { return ids_; }
  // The flat parameters and gradients; tensors() names them as in docs/artn.md.
  ParamBuffer<Scalar>& params() { return params_; }
  const ParamBuffer<Scalar>& params() const { return params_; }

  // Seeded initialisation, see init.hpp.
  void init(uint64_t seed);
  // Zeroes every gradient (the only place they are zeroed).
  void zero_grad() { params_.zero_grad(); }

  // One training pass on `batch` (validated by assertion; see SequenceBatch::validate): forward
  // with Feedback::kTeacherMask, then backward through time. ADDS the gradient of the returned
  // loss to params().grads(). Loss as batch.loss says (LossKind; the paper's: mean over t = 2 … f,
  // the batch and D of (î_t − i_t)²).
  Scalar forward_backward(const SequenceBatch<Scalar>& batch, ArtnWorkspace<Scalar>& ws);

  // The same loss without gradients, feeding as `feedback` says.
  Scalar loss_only(const SequenceBatch<Scalar>& batch, Feedback feedback,
                   ArtnWorkspace<Scalar>& ws) const;

  // Inference (all m_t = 0) for B sequences: first (D, B) = i_1, target (D, B) = c;
  // out (D, frames·B), pre-sized, frame-major: block 0 = i_1, block t = î_{t+1}. frames ≥ 2.
  void generate(const ConstMatrixRef& first, const ConstMatrixRef& target, int frames,
                ArtnWorkspace<Scalar>& ws, MatrixRef out) const;
  // Residual mode (SequenceBatch::residual): base (D, frames·B), frame-major like out, holds
  // INTER's normalized frames; î_{t+1} = base_{t+1} + D1(h_t). An empty base = the paper's mode.
  void generate(const ConstMatrixRef& first, const ConstMatrixRef& target, const ConstMatrixRef& base,
                int frames, ArtnWorkspace<Scalar>& ws, MatrixRef out) const;

 private:
  ArtnShape shape_;
  ParamBuffer<Scalar> params_;
  ArtnTensorIds ids_;
};

extern template class ArtnWorkspace<float>;
extern template class ArtnWorkspace<double>;
extern template class Artn<float>;
extern template class Artn<double>;

}  // namespace inbetween::nn
