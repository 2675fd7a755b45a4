// Seeded initialisation of the ARTN parameters (docs/artn.md "Initialisation"), bit-identical on
// every platform (core/random.hpp). Not the PyTorch reference's init: parity tests copy
// weights by name instead.
#pragma once

#include <cstdint>

#include "core/nn/artn_params.hpp"

namespace inbetween::nn {

// Fills every tensor of `params` (declared by declare_artn_parameters) from one xoshiro256**
// stream seeded with `seed`, tensors in table order, elements in row-major order:
//  - e1.*, e2.*, e3.* and d1.0, d1.1 weights (followed by leaky ReLU): Kaiming uniform,
//    U(−b, b) with b = sqrt(6 / fan_in);
//  - d1.2 and init weights (linear outputs): Xavier uniform, b = sqrt(6 / (fan_in + fan_out));
//  - lstm.weight_ih, lstm.weight_hh, lstm.bias: U(−1/sqrt(H), 1/sqrt(H)) like PyTorch, then the
//    forget-gate rows [H, 2H) of lstm.bias set to 1;
//  - every other bias 0. Draws are made for every element (biases included) so that changing one
//    rule does not shift the stream for the tensors after it.
template <class Scalar>
void init_artn_parameters(const ArtnShape& shape, const ArtnTensorIds& ids,
                          ParamBuffer<Scalar>& params, uint64_t seed);

}  // namespace inbetween::nn
