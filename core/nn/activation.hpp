// Element-wise activations of ARTN (docs/artn.md): leaky ReLU (slope 0.01) after every encoder
// layer and d1.0/d1.1, sigmoid and tanh inside the LSTM cell and on init's h half.
// Each *_forward and *_backward pair shares argument order; backward uses the saved output.
#pragma once

#include "core/nn/views.hpp"

namespace inbetween::nn {

inline constexpr double kLeakySlope = 0.01;  // torch.nn.functional.leaky_relu default

// out (n, N) = leaky_relu(x); out may alias x.
template <class Scalar>
void leaky_relu_forward(MatView<Scalar> out, ConstMatView<Scalar> x) {
  out = x.cwiseMax(Scalar(kLeakySlope) * x);
}
// dx (n, N) = dout ⊙ leaky_relu'(·), read from the forward output out (n, N): the sign of out
// is the sign of the input, and at 0 the slope is 0.01 as in torch. dx may alias dout.
template <class Scalar>
void leaky_relu_backward(MatView<Scalar> dx, ConstMatView<Scalar> dout, ConstMatView<Scalar> out) {
  dx = (out.array() > Scalar(0)).select(dout.array(), Scalar(kLeakySlope) * dout.array());
}

// out (n, N) = leaky_relu(out + b): the bias and activation after a product y = W x.
template <class Scalar>
void bias_leaky_relu_forward(MatView<Scalar> out, ConstVecView<Scalar> b) {
  out.colwise() += b;
  out = out.cwiseMax(Scalar(kLeakySlope) * out);
}

// out (n, N) = 1 / (1 + exp(-x)); out may alias x.
template <class Scalar>
void sigmoid_forward(MatView<Scalar> out, ConstMatView<Scalar> x) {
  out = x.array().logistic();
}
// dx (n, N) = dout ⊙ out ⊙ (1 − out), from the forward output out. dx may alias dout.
template <class Scalar>
void sigmoid_backward(MatView<Scalar> dx, ConstMatView<Scalar> dout, ConstMatView<Scalar> out) {
  dx = dout.array() * out.array() * (Scalar(1) - out.array());
}

// out (n, N) = tanh(x); out may alias x.
template <class Scalar>
void tanh_forward(MatView<Scalar> out, ConstMatView<Scalar> x) {
  out = x.array().tanh();
}
// dx (n, N) = dout ⊙ (1 − out²), from the forward output out. dx may alias dout.
template <class Scalar>
void tanh_backward(MatView<Scalar> dx, ConstMatView<Scalar> dout, ConstMatView<Scalar> out) {
  dx = dout.array() * (Scalar(1) - out.array().square());
}

}  // namespace inbetween::nn
