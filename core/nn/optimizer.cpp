// SGD, Adam and gradient clipping over the flat parameter buffer: single loops over all
// elements, split over the OpenMP threads when large (see optimizer.hpp).
#include "core/nn/optimizer.hpp"

#include <cassert>
#include <cmath>

namespace inbetween::nn {

namespace {
constexpr Index kParallelElements = Index(1) << 16;  // smaller updates stay on the calling thread
}  // namespace

template <class Scalar>
Optimizer<Scalar>::Optimizer(OptimizerKind kind, size_t size, Scalar learning_rate,
                             Scalar momentum)
    : kind_(kind), learning_rate_(learning_rate), momentum_(momentum) {
  const Index n = static_cast<Index>(size);
  if (kind == OptimizerKind::kAdam) {
    first_ = Vector<Scalar>::Zero(n);
    second_ = Vector<Scalar>::Zero(n);
  } else if (momentum != Scalar(0)) {
    first_ = Vector<Scalar>::Zero(n);
  }
}

template <class Scalar>
void Optimizer<Scalar>::step(ParamBuffer<Scalar>& params) {
  Scalar* p = params.data();
  const Scalar* g = params.grad_data();
  const Index n = static_cast<Index>(params.size());
  ++step_count_;
  const Scalar lr = learning_rate_;
  if (kind_ == OptimizerKind::kSgd) {
    if (first_.size() == 0) {
#pragma omp parallel for simd schedule(static) if (n >= kParallelElements)
      for (Index i = 0; i < n; ++i) p[i] -= lr * g[i];
      return;
    }
    assert(first_.size() == n);
    Scalar* buf = first_.data();
    const Scalar mu = momentum_;
#pragma omp parallel for simd schedule(static) if (n >= kParallelElements)
    for (Index i = 0; i < n; ++i) {
      buf[i] = mu * buf[i] + g[i];
      p[i] -= lr * buf[i];
    }
    return;
  }
  assert(first_.size() == n && second_.size() == n);
  const double t = static_cast<double>(step_count_);
  const Scalar b1 = Scalar(kAdamBeta1), b2 = Scalar(kAdamBeta2), eps = Scalar(kAdamEpsilon);
  const Scalar step_size = Scalar(learning_rate_ / (1.0 - std::pow(kAdamBeta1, t)));
  const Scalar inv_sqrt_bc2 = Scalar(1.0 / std::sqrt(1.0 - std::pow(kAdamBeta2, t)));
  Scalar* m = first_.data();
  Scalar* v = second_.data();
  const Scalar keep = Scalar(1) - lr * weight_decay_;  // AdamW's decoupled decay (1 when λ = 0)
#pragma omp parallel for simd schedule(static) if (n >= kParallelElements)
  for (Index i = 0; i < n; ++i) {
    p[i] *= keep;
    m[i] = b1 * m[i] + (Scalar(1) - b1) * g[i];
    v[i] = b2 * v[i] + (Scalar(1) - b2) * g[i] * g[i];
    p[i] -= step_size * m[i] / (std::sqrt(v[i]) * inv_sqrt_bc2 + eps);
  }
}

template <class Scalar>
double grad_norm(const ParamBuffer<Scalar>& params) {
  return std::sqrt(params.grads().template cast<double>().squaredNorm());
}

template <class Scalar>
double clip_grad_norm(ParamBuffer<Scalar>& params, Scalar max_norm) {
  const double norm = grad_norm(params);
  if (norm > static_cast<double>(max_norm) && norm > 0.0)
    params.grads() *= static_cast<Scalar>(static_cast<double>(max_norm) / norm);
  return norm;
}

template class Optimizer<float>;
template class Optimizer<double>;
template double grad_norm<float>(const ParamBuffer<float>&);
template double grad_norm<double>(const ParamBuffer<double>&);
template double clip_grad_norm<float>(ParamBuffer<float>&, float);
template double clip_grad_norm<double>(ParamBuffer<double>&, double);

}  // namespace inbetween::nn
