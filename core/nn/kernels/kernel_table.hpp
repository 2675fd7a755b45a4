// Library-internal: the float product kernels of core/nn as one table of functions per
// instruction set (portable C++, AVX2 + FMA, AVX-512), chosen at run time from cpuid
// (packed_gemm.cpp). Each table is compiled in its own translation unit with its own ISA flags
// (core/CMakeLists.txt), so the rest of the library is built for the x86-64 baseline and runs on
// any CPU. Those units include only this header, the compiler's intrinsics and vector_common.inl
// (the blocks common to every vector width, included into each unit's anonymous namespace over
// its own register type): no inline function of the standard library or Eigen is compiled with
// wider instructions than the baseline (an ODR merge could otherwise run an AVX-512 copy on a
// CPU without it).
// Layouts (documented in packed_gemm.hpp): a panel is 32 rows × depth, element (r, k) at
// [k·32 + r]; a vector panel is 16 rows × depth, element (r, k) at [k·16 + r].
#pragma once

#include <cstddef>
#include <cstdint>

namespace inbetween::nn::packed::kernels {

using Index = std::ptrdiff_t;

// One row-major block of a weight matrix made of column blocks (see packed_gemm.hpp).
struct RowMajorBlock {
  const float* data = nullptr;
  Index cols = 0;
  Index ld = 0;
  Index x_row0 = 0;
};

// Matrix × few vectors on 16-row panels, as float (f32) or IEEE half (f16) storage.
struct VectorPanelsRef {
  const float* f32 = nullptr;
  const std::uint16_t* f16 = nullptr;  // used when half
  bool half = false;
  Index rows = 0;
  Index depth = 0;
};

struct KernelTable {
  const char* name;  // "portable", "avx2", "avx512"
  // C[0:m_valid, 0:n_valid] (+)= panel (32, depth) · X (depth, n_valid), n_valid ≤ 8, m_valid ≤ 32,
  // X(k, j) = x[j·x_col + k·x_k] (column-major X: x_col = ldx, x_k = 1; a tile: 1 and 8);
  // C(r, j) = c[j·ldc + r].
  void (*panel_tile)(const float* panel, Index depth, const float* x, Index x_col, Index x_k,
                     float* c, Index ldc, Index m_valid, Index n_valid, bool accumulate);
  // d[k·32 + i] = s[i·row_stride + k] for i < 16, k < n_depth (row-major rows into a panel's
  // half); nullptr: packing uses plain loops.
  void (*pack_16_rows)(float* d, const float* s, Index row_stride, Index n_depth);
  // C (rows, n) (+)= Σ_p W_p · X[x_row0_p : x_row0_p + cols_p, :], X(k, j) = x[j·ldx + k].
  void (*gemm_rowmajor)(const RowMajorBlock* parts, int n_parts, Index rows, const float* x,
                        Index ldx, Index n, float* c, Index ldc, bool accumulate);
  // Rows of panels [panel0, panel1) of C (a.rows, n) (+)= A · X; c points at row 0.
  void (*gemv_panels)(const VectorPanelsRef& a, Index panel0, Index panel1, const float* x,
                      Index ldx, Index n, float* c, Index ldc, bool accumulate);
};

const KernelTable& portable_table();
#if defined(INBETWEEN_X86_KERNELS)
const KernelTable& avx2_table();    // needs AVX2, FMA, F16C
const KernelTable& avx512_table();  // needs AVX-512 F, BW, DQ, VL (and F16C)
#endif

}  // namespace inbetween::nn::packed::kernels
