// IEEE 754 binary16 ("half", safetensors F16) bits <-> float, through Eigen::half (already a
// dependency): float -> half rounds to nearest, ties to even; overflow gives ±inf; subnormals,
// signed zeros, infinities and NaNs (quiet, sign kept) are handled. tests/core/test_safetensors.cpp
// checks every one of the 65,536 half values both ways.
#pragma once

#include <cstdint>

#include "core/eigen.hpp"

namespace inbetween {

inline std::uint16_t float_to_half(float value) { return Eigen::numext::bit_cast<std::uint16_t>(Eigen::half(value)); }

inline float half_to_float(std::uint16_t bits) {
  return static_cast<float>(Eigen::numext::bit_cast<Eigen::half>(bits));
}

// float rounded to the nearest bfloat16 (the float's top 16 bits: 8 significant bits), ties to
// even, returned as a float; infinities and NaNs pass unchanged. For measuring what bf16 weights
// would do (core/data/half_precision.hpp); no file stores bf16.
inline float round_to_bf16(float value) {
  return static_cast<float>(Eigen::bfloat16(value));
}

}  // namespace inbetween
