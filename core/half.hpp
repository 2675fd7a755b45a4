// IEEE 754 binary16 ("half", safetensors F16) <-> float conversion, bit-exact and portable.
// float -> half rounds to nearest, ties to even; overflow gives ±inf; subnormals, signed zeros,
// infinities and NaNs (kept quiet, sign and top payload bits kept) are handled. Not a half type.
#pragma once

#include <bit>
#include <cstdint>

namespace inbetween {

inline std::uint16_t float_to_half(float value) {
  const std::uint32_t x = std::bit_cast<std::uint32_t>(value);
  const auto sign = static_cast<std::uint16_t>((x >> 16) & 0x8000u);
  const std::uint32_t magnitude = x & 0x7FFFFFFFu;
  if (magnitude >= 0x7F800000u) {  // inf or NaN
    if (magnitude == 0x7F800000u) return sign | 0x7C00u;
    return static_cast<std::uint16_t>(sign | 0x7E00u | ((magnitude >> 13) & 0x03FFu));
  }
  // 65520 = 0x477FF000 is halfway between the largest half (65504) and 2^16; the tie goes to the
  // even neighbour, which is 2^16, i.e. infinity.
  if (magnitude >= 0x477FF000u) return sign | 0x7C00u;
  const std::uint32_t biased_exponent = magnitude >> 23;  // float bias 127
  if (magnitude >= 0x38800000u) {                         // >= 2^-14: a normal half
    const std::uint32_t mantissa = magnitude & 0x007FFFFFu;
    std::uint32_t h = ((biased_exponent - 127 + 15) << 10) | (mantissa >> 13);
    const std::uint32_t rest = mantissa & 0x1FFFu;  // the 13 dropped bits
    if (rest > 0x1000u || (rest == 0x1000u && (h & 1u))) ++h;  // a carry may bump the exponent
    return static_cast<std::uint16_t>(sign | h);
  }
  // Subnormal half: value / 2^-24, rounded. value = m * 2^(E - 150) with the implicit bit in m,
  // so value / 2^-24 = m >> (126 - E). Below 2^-25 (shift > 24) everything rounds to zero.
  const std::uint32_t shift = 126 - biased_exponent;
  if (biased_exponent == 0 || shift > 24) return sign;
  const std::uint32_t m = (magnitude & 0x007FFFFFu) | 0x00800000u;
  std::uint32_t h = m >> shift;
  const std::uint32_t rest = m & ((1u << shift) - 1u);
  const std::uint32_t halfway = 1u << (shift - 1);
  if (rest > halfway || (rest == halfway && (h & 1u))) ++h;  // 0x3FF + 1 = the smallest normal
  return static_cast<std::uint16_t>(sign | h);
}

inline float half_to_float(std::uint16_t h) {
  const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16;
  const std::uint32_t exponent = (h >> 10) & 0x1Fu;
  const std::uint32_t mantissa = h & 0x03FFu;
  if (exponent == 0) {
    // Zero or subnormal: mantissa * 2^-24, exact in float.
    const float magnitude = static_cast<float>(mantissa) * 5.9604644775390625e-8f;
    return sign ? -magnitude : magnitude;
  }
  if (exponent == 31) return std::bit_cast<float>(sign | 0x7F800000u | (mantissa << 13));
  return std::bit_cast<float>(sign | ((exponent - 15 + 127) << 23) | (mantissa << 13));
}

}  // namespace inbetween
