// A fully connected layer y = W x + b in plain Eigen (any Scalar), W (out, in) row-major as in
// torch.nn.Linear: the reference layer that the gradient checks verify. The network itself runs
// its products through weight_operator.hpp (packed float kernels, or Eigen for double).
#pragma once

#include "core/nn/views.hpp"

namespace inbetween::nn {

// out (out, N) = W (out, in) · x (in, N) + b (out).
template <class Scalar>
void linear_forward(MatView<Scalar> out, ConstMatView<Scalar> x, ConstRowMajorView<Scalar> W,
                    ConstVecView<Scalar> b) {
  out.noalias() = W * x;
  out.colwise() += b;
}

// dx (in, N) += Wᵀ dout unless dx has no data (x is data, not a parameter's output);
// dW (out, in) += dout xᵀ; db (out) += row sums of dout (out, N).
template <class Scalar>
void linear_backward(MatView<Scalar> dx, RowMajorView<Scalar> dW, VecView<Scalar> db,
                     ConstMatView<Scalar> dout, ConstMatView<Scalar> x,
                     ConstRowMajorView<Scalar> W) {
  if (dx.data() != nullptr) dx.noalias() += W.transpose() * dout;
  dW.noalias() += dout * x.transpose();
  db += dout.rowwise().sum();
}

}  // namespace inbetween::nn
