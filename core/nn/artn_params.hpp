// The ARTN parameter table (docs/artn.md "Parameters"): sizes, safetensors names, shapes and
// their order in the flat ParamBuffer. Not the computation: see artn.hpp.
#pragma once

#include <cstddef>

#include "core/nn/param_buffer.hpp"

namespace inbetween::nn {

// Layer widths. The paper (§3.2): D = 66 features (22 joints × 3), an LSTM of 512 units,
// encoders of 512, decoder D1 of 256 and 128.
struct ArtnShape {
  int feature_dim = 66;  // D
  int hidden = 512;      // H, LSTM units
  int encoder = 512;     // E, width of both layers of E1, E2, E3
  int dec1 = 256;        // d1.0 outputs
  int dec2 = 128;        // d1.1 outputs
  // Time-to-arrival (README "The general model"): 0 = none (the paper's network). T > 0 adds a
  // learned table lstm.tta to the LSTM: the step that predicts frame t+1 of f adds row
  // k = min(f − t − 1, T − 1) (the frames still to come after it) to its gate pre-activations, so
  // one network serves every length up to T + 1 frames. A zero table is the fixed-length network.
  // Stored (T, 4H) row-major, so the row of one step is contiguous.
  int tta = 0;
};

// Index of every tensor in ParamBuffer::tensors(), in table order.
struct ArtnTensorIds {
  size_t init_w, init_b;          // (2H, D), (2H)
  size_t e1_0_w, e1_0_b;          // (E, D), (E)
  size_t e1_1_w, e1_1_b;          // (E, E), (E)
  size_t e2_0_w, e2_0_b;          // (E, D), (E)
  size_t e2_1_w, e2_1_b;          // (E, E), (E)
  size_t e3_0_w, e3_0_b;          // (E, D), (E)
  size_t e3_1_w, e3_1_b;          // (E, E), (E)
  size_t lstm_w_ih, lstm_w_hh;    // (4H, 3E) columns [e1 | e2 | e3], (4H, H); rows [i f g o]
  size_t lstm_b;                  // (4H)
  size_t d1_0_w, d1_0_b;          // (dec1, H), (dec1)
  size_t d1_1_w, d1_1_b;          // (dec2, dec1), (dec2)
  size_t d1_2_w, d1_2_b;          // (D, dec2), (D)
  size_t lstm_tta = 0;            // (T, 4H), only when ArtnShape::tta > 0 (last in the table)
};

// Row of lstm.tta for the step that predicts frame t+1 (t = 1 … f−1) of an f-frame
// transition: the frames still to come after it, clamped to the table.
inline int tta_column(int frames, int t, int columns) {
  const int k = frames - t - 1;
  return k < columns ? k : columns - 1;
}

// Declares every ARTN tensor in `params` (which must be empty) and finalizes it.
template <class Scalar>
ArtnTensorIds declare_artn_parameters(const ArtnShape& shape, ParamBuffer<Scalar>& params);

// Multiply-adds of one forward pass of one sequence of `frames` frames: init and E2 once,
// then (frames − 1) steps of E1, E3, the LSTM products and D1. Element-wise work not counted.
double artn_forward_macs(const ArtnShape& shape, int frames);

}  // namespace inbetween::nn
