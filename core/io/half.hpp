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

}  // namespace inbetween
