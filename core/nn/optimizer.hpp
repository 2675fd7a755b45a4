// Optimizers over the flat ParamBuffer (one loop over all parameters): SGD with optional
// momentum and Adam, both as in PyTorch, with their whole state exposed (moment vectors in the
// parameter layout + step count) so a checkpoint resumes exactly. Plus gradient-norm clipping.
// Not a scheduler: the caller changes the learning rate if it wants to.
#pragma once

#include <cstdint>

#include "core/nn/param_buffer.hpp"

namespace inbetween::nn {

enum class OptimizerKind { kSgd, kAdam };

template <class Scalar>
class Optimizer {
 public:
  static constexpr double kAdamBeta1 = 0.9;
  static constexpr double kAdamBeta2 = 0.999;
  static constexpr double kAdamEpsilon = 1e-8;

  // size = ParamBuffer::size(). momentum is used by kSgd only (0 = plain SGD).
  Optimizer(OptimizerKind kind, size_t size, Scalar learning_rate, Scalar momentum = Scalar(0));

  // One update from params.grads() (the paper: lr 0.0005, minibatches of 32).
  //  SGD:  buf = momentum·buf + g;  p −= lr·buf   (buf unused when momentum = 0)
  //  Adam: m = β1 m + (1−β1) g;  v = β2 v + (1−β2) g²;
  //        p −= lr/(1−β1^t) · m / (sqrt(v)/sqrt(1−β2^t) + ε)   (torch.optim.Adam, t = step count)
  void step(ParamBuffer<Scalar>& params);

  OptimizerKind kind() const { return kind_; }
  Scalar learning_rate() const { return learning_rate_; }
  void set_learning_rate(Scalar lr) { learning_rate_ = lr; }
  Scalar momentum() const { return momentum_; }
  // Decoupled weight decay λ (AdamW, Loshchilov & Hutter): Adam first scales every parameter by
  // (1 − lr·λ), then takes its step. 0 (the default) = plain Adam. Adam only.
  Scalar weight_decay() const { return weight_decay_; }
  void set_weight_decay(Scalar lambda) { weight_decay_ = lambda; }

  // The state, element i belonging to parameter element i (same offsets as ParamBuffer::tensors(),
  // so it can be saved by tensor name). Restore = write these back and set_step_count().
  int64_t step_count() const { return step_count_; }
  void set_step_count(int64_t n) { step_count_ = n; }
  // Adam's m, or SGD's momentum buffer (size() elements; zero-length for plain SGD).
  Vector<Scalar>& first_moment() { return first_; }
  const Vector<Scalar>& first_moment() const { return first_; }
  // Adam's v (zero-length for SGD).
  Vector<Scalar>& second_moment() { return second_; }
  const Vector<Scalar>& second_moment() const { return second_; }

 private:
  OptimizerKind kind_;
  Scalar learning_rate_;
  Scalar momentum_;
  Scalar weight_decay_ = Scalar(0);
  int64_t step_count_ = 0;
  Vector<Scalar> first_;
  Vector<Scalar> second_;
};

// The L2 norm of all gradients (accumulated in double).
template <class Scalar>
double grad_norm(const ParamBuffer<Scalar>& params);

// Scales the gradients so their L2 norm is at most max_norm (like torch.nn.utils.clip_grad_norm_,
// without its 1e-6 in the denominator); returns the norm before clipping.
template <class Scalar>
double clip_grad_norm(ParamBuffer<Scalar>& params, Scalar max_norm);

extern template class Optimizer<float>;
extern template class Optimizer<double>;

}  // namespace inbetween::nn
