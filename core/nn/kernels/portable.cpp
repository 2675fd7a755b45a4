// The portable kernel table: plain loops, correct on every CPU and slow (callers prefer Eigen's
// products when this table is the active one; see packed::available()).
#include <cstring>

#include "core/nn/kernels/kernel_table.hpp"

namespace inbetween::nn::packed::kernels {

namespace {

Index min_index(Index a, Index b) { return a < b ? a : b; }

// IEEE binary16 → binary32, exact (every half is a float).
float half_to_float(std::uint16_t h) {
  const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16;
  const std::uint32_t exponent = (h >> 10) & 0x1Fu, mantissa = h & 0x3FFu;
  float magnitude;
  if (exponent == 0) {
    magnitude = static_cast<float>(mantissa) * 0x1p-24f;  // zero and subnormals
  } else {
    const std::uint32_t bits = exponent == 31 ? 0x7F800000u | (mantissa << 13)
                                              : ((exponent + 112u) << 23) | (mantissa << 13);
    std::memcpy(&magnitude, &bits, sizeof bits);
  }
  std::uint32_t out;
  std::memcpy(&out, &magnitude, sizeof out);
  out |= sign;
  float f;
  std::memcpy(&f, &out, sizeof out);
  return f;
}

void panel_tile(const float* a, Index depth, const float* x, Index x_col, Index x_k, float* c,
                Index ldc, Index m_valid, Index n_valid, bool accumulate) {
  for (Index j = 0; j < n_valid; ++j)
    for (Index r = 0; r < m_valid; ++r) {
      float s = 0.0f;
      for (Index k = 0; k < depth; ++k) s += a[k * 32 + r] * x[j * x_col + k * x_k];
      float& out = c[j * ldc + r];
      out = accumulate ? out + s : s;
    }
}

void gemm_rowmajor(const RowMajorBlock* parts, int n_parts, Index rows, const float* x, Index ldx,
                   Index n, float* c, Index ldc, bool accumulate) {
  for (Index j = 0; j < n; ++j)
    for (Index m = 0; m < rows; ++m) {
      float s = 0.0f;
      for (int p = 0; p < n_parts; ++p)
        for (Index k = 0; k < parts[p].cols; ++k)
          s += parts[p].data[m * parts[p].ld + k] * x[j * ldx + parts[p].x_row0 + k];
      float& out = c[j * ldc + m];
      out = accumulate ? out + s : s;
    }
}

void gemv_panels(const VectorPanelsRef& a, Index panel0, Index panel1, const float* x, Index ldx,
                 Index n, float* c, Index ldc, bool accumulate) {
  const Index row_end = min_index(a.rows, panel1 * 16);
  for (Index j = 0; j < n; ++j)
    for (Index m = panel0 * 16; m < row_end; ++m) {
      float s = 0.0f;
      for (Index k = 0; k < a.depth; ++k) {
        const Index at = ((m / 16) * a.depth + k) * 16 + m % 16;
        s += (a.half ? half_to_float(a.f16[at]) : a.f32[at]) * x[j * ldx + k];
      }
      float& out = c[j * ldc + m];
      out = accumulate ? out + s : s;
    }
}

constexpr KernelTable kTable{"portable", panel_tile, nullptr, gemm_rowmajor, gemv_panels};

}  // namespace

const KernelTable& portable_table() { return kTable; }

}  // namespace inbetween::nn::packed::kernels
