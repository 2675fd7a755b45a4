// Float matrix products for the ARTN step loop. Weights are packed ONCE per batch into panels;
// each step then multiplies them by the step's column block in place. Not a general BLAS: float
// only, C = A·X or C += A·X, nothing else. The kernels are chosen at run time from cpuid
// (active_kernel(): AVX-512, else AVX2 + FMA, else portable loops), so one build runs on every
// x86-64 CPU and uses the widest registers it has; tests and benches can force each one.
// Nothing in this header depends on the compiler's ISA flags.
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI
#include "core/nn/kernels/kernel_table.hpp"
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>
#include <type_traits>

namespace inbetween::nn::packed {

using Index = Eigen::Index;

static_assert(std::is_same_v<Index, kernels::Index>, "Eigen::Index must be std::ptrdiff_t");

// The instruction sets the kernels exist for, narrowest first.
enum class Kernel { kPortable, kAvx2, kAvx512 };
inline constexpr Kernel kAllKernels[] = {Kernel::kPortable, Kernel::kAvx2, Kernel::kAvx512};

// "portable", "avx2", "avx512".
const char* kernel_name(Kernel k) noexcept;
// The kernel of that name, or nullopt.
std::optional<Kernel> kernel_named(std::string_view name) noexcept;
// Whether this build has kernel k and this CPU (and its OS) can run it.
bool kernel_supported(Kernel k) noexcept;
// The kernel every product below runs: the widest supported one, or the one the environment
// variable INBETWEEN_KERNEL names (portable, avx2, avx512; an unknown or unsupported name is
// reported once on stderr and ignored), or the last use_kernel().
Kernel active_kernel() noexcept;
// Makes k the active kernel if it is supported (tests, benches); returns whether it did. Call it
// between products, not during one (not synchronized with running products).
bool use_kernel(Kernel k) noexcept;

// Whether the active kernel is a vectorized one (not the portable loops): callers use Eigen's own
// products otherwise, which beat plain loops.
bool available() noexcept;

// Floats in one block aligned to kAlignBytes (a cache line, one AVX-512 register), whatever
// EIGEN_MAX_ALIGN_BYTES is: the panel kernels use aligned loads. resize() keeps no values.
class AlignedFloats {
 public:
  static constexpr std::size_t kAlignBytes = 64;
  AlignedFloats() = default;
  AlignedFloats(const AlignedFloats& other);
  AlignedFloats(AlignedFloats&& other) noexcept;
  AlignedFloats& operator=(const AlignedFloats& other);
  AlignedFloats& operator=(AlignedFloats&& other) noexcept;
  ~AlignedFloats();
  Index size() const { return size_; }
  float* data() { return data_; }
  const float* data() const { return data_; }
  float& operator[](Index i) { return data_[i]; }
  float operator[](Index i) const { return data_[i]; }
  void resize(Index n);            // contents unspecified afterwards
  void assign_zero(Index n);       // resize(n), then every value 0

 private:
  float* data_ = nullptr;
  Index size_ = 0;
};

inline constexpr Index kPanelRows = 32;  // rows per panel: two 16-float (or four 8-float) registers
inline constexpr Index kTileCols = 8;    // columns per register tile

// A (rows, depth) in panels of kPanelRows rows, element (m, k) at
// data[((m / 32) · depth + k) · 32 + m % 32]; the padding rows of the last panel are zero.
struct PanelMatrix {
  AlignedFloats data;
  Index rows = 0;
  Index depth = 0;
  Index panels() const { return (rows + kPanelRows - 1) / kPanelRows; }
  // Sets the size and zeroes the padding rows; allocates only when the storage must grow.
  void resize(Index n_rows, Index n_depth);
};

// Writes the (n_rows, n_depth) block src into A at (row0, k0):
// A(row0 + r, k0 + k) = src[r · row_stride + k · depth_stride].
void pack_panels(PanelMatrix& a, Index row0, Index k0, const float* src, Index n_rows,
                 Index n_depth, Index row_stride, Index depth_stride);

// X (depth, cols) in tiles of kTileCols columns, element (k, j) at
// data[((j / 8) · depth + k) · 8 + j % 8]; the padding columns of the last tile are zero.
struct TileMatrix {
  AlignedFloats data;
  Index depth = 0;
  Index cols = 0;
  Index tiles() const { return (cols + kTileCols - 1) / kTileCols; }
};

// X(k, j) = src[k · depth_stride + j · col_stride] for k < depth, j < cols. Sizes x (allocating
// only when its storage must grow) and zeroes the padding columns.
void pack_tiles(TileMatrix& x, const float* src, Index depth, Index cols, Index depth_stride,
                Index col_stride);

// C (a.rows, n) (+)= A (a.rows, a.depth) · X (a.depth, n), X column-major: X(k, j) = x[j·ldx + k];
// C(m, j) = c[j·ldc + m]. Splits panels over the OpenMP threads when the product is large.
void gemm(const PanelMatrix& a, const float* x, Index ldx, Index n, float* c, Index ldc,
          bool accumulate);

// C (a.rows, x.cols) (+)= A · X with X packed in tiles (a.depth == x.depth).
void gemm(const PanelMatrix& a, const TileMatrix& x, float* c, Index ldc, bool accumulate);

// One row-major block of a weight matrix made of column blocks: W_p(r, k) = data[r·ld + k]
// multiplies rows [x_row0, x_row0 + cols) of X.
using RowMajorPart = kernels::RowMajorBlock;

// C (rows, n) (+)= Σ_p W_p · X[x_row0_p : x_row0_p + cols_p, :] reading the weights in place,
// row by row (streams them once per 4 columns of X): the matrix-vector path for inference at
// small B. X(k, j) = x[j·ldx + k]; C(m, j) = c[j·ldc + m]. Single-threaded.
void gemm_rowmajor(const RowMajorPart* parts, int n_parts, Index rows, const float* x, Index ldx,
                   Index n, float* c, Index ldc, bool accumulate);

// A (rows, depth) in panels of 16 rows for matrix × few vectors (inference at B = 1): element
// (m, k) at [((m / 16) · depth + k) · 16 + m % 16], as float or IEEE half (fp16), so each panel
// is one contiguous stream. Padding rows are zero. Every kernel reads both storages.
struct VectorPanels {
  static constexpr Index kRows = 16;
  bool half = false;
  Index rows = 0;
  Index depth = 0;
  AlignedFloats f32;            // when !half
  std::vector<uint16_t> f16;    // when half
  Index panels() const { return (rows + kRows - 1) / kRows; }
  void resize(Index n_rows, Index n_depth, bool half_precision);
  size_t bytes() const { return f32.size() * sizeof(float) + f16.size() * sizeof(uint16_t); }
};

// Writes the (n_rows, n_depth) block src into A at (0, k0): A(r, k0 + k) = src[r·row_stride + k·depth_stride].
void pack_vector_panels(VectorPanels& a, Index k0, const float* src, Index n_rows, Index n_depth,
                        Index row_stride, Index depth_stride);

// C (a.rows, n) (+)= A · X, X column-major (ldx), C column-major (ldc); streams A once per 4
// columns of X. Single-threaded.
void gemv(const VectorPanels& a, const float* x, Index ldx, Index n, float* c, Index ldc,
          bool accumulate);
// The same for the rows of panels [panel0, panel1) only (rows 16·panel0 … 16·panel1 − 1 of C;
// c still points at row 0), so threads can each stream their own share of A.
void gemv_panels(const VectorPanels& a, Index panel0, Index panel1, const float* x, Index ldx,
                 Index n, float* c, Index ldc, bool accumulate);

}  // namespace inbetween::nn::packed
