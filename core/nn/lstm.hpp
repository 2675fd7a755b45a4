// The element-wise part of one LSTM step (docs/artn.md "Forward"), gate rows [i f g o] as in
// PyTorch: the gate pre-activations come from one product W_ih [e1; e2; e3] + W_hh h + b done by
// the caller. Forward overwrites the pre-activations with the gate values that backward needs.
#pragma once

#include "core/nn/views.hpp"

namespace inbetween::nn {

// gates (4H, B): in = pre-activations g, out = [σ(g_i); σ(g_f); tanh(g_g); σ(g_o)].
// cell_prev (H, B) → cell (H, B) = f ⊙ cell_prev + i ⊙ gg; tanh_cell (H, B) = tanh(cell);
// h (H, B) = o ⊙ tanh_cell.
template <class Scalar>
void lstm_cell_forward(MatView<Scalar> gates, ConstMatView<Scalar> cell_prev, MatView<Scalar> cell,
                       MatView<Scalar> tanh_cell, MatView<Scalar> h) {
  const Index H = cell.rows();
  auto i = gates.middleRows(0, H).array();
  auto f = gates.middleRows(H, H).array();
  auto gg = gates.middleRows(2 * H, H).array();
  auto o = gates.middleRows(3 * H, H).array();
  i = i.logistic();
  f = f.logistic();
  gg = gg.tanh();
  o = o.logistic();
  cell.array() = f * cell_prev.array() + i * gg;
  tanh_cell.array() = cell.array().tanh();
  h.array() = o * tanh_cell.array();
}

// Backward of lstm_cell_forward. Inputs: dh (H, B) = ∂L/∂h; dcell (H, B): in = ∂L/∂cell from
// later steps, out = the total ∂L/∂cell of this step (scratch for the caller); the saved gates
// (4H, B, post-activation), cell_prev and tanh_cell. Outputs: dgates (4H, B) = ∂L/∂(gate
// pre-activations) (overwritten), dcell_prev (H, B) = ∂L/∂cell_prev (overwritten, written last
// element by element, so it may alias dcell: one buffer then carries ∂L/∂cell back in time).
template <class Scalar>
void lstm_cell_backward(MatView<Scalar> dgates, MatView<Scalar> dcell_prev, MatView<Scalar> dcell,
                        ConstMatView<Scalar> dh, ConstMatView<Scalar> gates,
                        ConstMatView<Scalar> cell_prev, ConstMatView<Scalar> tanh_cell) {
  const Index H = dh.rows();
  const auto i = gates.middleRows(0, H).array();
  const auto f = gates.middleRows(H, H).array();
  const auto gg = gates.middleRows(2 * H, H).array();
  const auto o = gates.middleRows(3 * H, H).array();
  const auto tc = tanh_cell.array();
  dcell.array() += dh.array() * o * (Scalar(1) - tc.square());
  const auto dc = dcell.array();
  dgates.middleRows(0, H).array() = dc * gg * i * (Scalar(1) - i);
  dgates.middleRows(H, H).array() = dc * cell_prev.array() * f * (Scalar(1) - f);
  dgates.middleRows(2 * H, H).array() = dc * i * (Scalar(1) - gg.square());
  dgates.middleRows(3 * H, H).array() = dh.array() * tc * o * (Scalar(1) - o);
  dcell_prev.array() = dc * f;
}

}  // namespace inbetween::nn
