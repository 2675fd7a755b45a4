// Packed float products (see packed_gemm.hpp): the packing, the split of a product between the
// OpenMP threads, and the choice of kernel table (core/nn/kernels/) from cpuid at run time.
#include "core/nn/packed_gemm.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

#include "core/nn/cpu_features.hpp"

namespace inbetween::nn::packed {

namespace {

// Products with fewer multiply-adds stay on the calling thread (an OpenMP fork costs ~µs).
constexpr Index kParallelMacs = Index(1) << 20;
constexpr Index kParallelPack = Index(1) << 18;

bool run_parallel(Index work, Index threshold) {
  return work >= threshold && omp_get_max_threads() > 1 && !omp_in_parallel();
}

const kernels::KernelTable* table_for(Kernel k) {
  switch (k) {
#if defined(INBETWEEN_X86_KERNELS)
    case Kernel::kAvx512: return &kernels::avx512_table();
    case Kernel::kAvx2: return &kernels::avx2_table();
#endif
    case Kernel::kPortable: return &kernels::portable_table();
    default: return nullptr;
  }
}

Kernel widest_supported() {
  for (Kernel k : {Kernel::kAvx512, Kernel::kAvx2})
    if (kernel_supported(k)) return k;
  return Kernel::kPortable;
}

// INBETWEEN_KERNEL if it names a supported kernel, else the widest supported one.
Kernel initial_kernel() {
  const Kernel best = widest_supported();
  const char* wanted = std::getenv("INBETWEEN_KERNEL");
  if (wanted == nullptr || *wanted == '\0') return best;
  if (const std::optional<Kernel> k = kernel_named(wanted)) {
    if (kernel_supported(*k)) return *k;
    std::fprintf(stderr, "INBETWEEN_KERNEL=%s: this CPU or build cannot run it; using %s\n", wanted,
                 kernel_name(best));
    return best;
  }
  std::fprintf(stderr, "INBETWEEN_KERNEL=%s: unknown kernel (portable, avx2, avx512); using %s\n", wanted,
               kernel_name(best));
  return best;
}

std::atomic<Kernel>& active() {
  static std::atomic<Kernel> kernel{initial_kernel()};
  return kernel;
}

const kernels::KernelTable& table() { return *table_for(active().load(std::memory_order_relaxed)); }

}  // namespace

const char* kernel_name(Kernel k) noexcept {
  switch (k) {
    case Kernel::kAvx512: return "avx512";
    case Kernel::kAvx2: return "avx2";
    default: return "portable";
  }
}

std::optional<Kernel> kernel_named(std::string_view name) noexcept {
  for (Kernel k : kAllKernels)
    if (name == kernel_name(k)) return k;
  return std::nullopt;
}

bool kernel_supported(Kernel k) noexcept {
  if (table_for(k) == nullptr) return false;
  const CpuFeatures& f = cpu_features();
  switch (k) {
    case Kernel::kAvx512:
      return f.avx512f && f.avx512bw && f.avx512dq && f.avx512vl && f.fma && f.f16c && f.os_saves_avx512;
    case Kernel::kAvx2: return f.avx2 && f.fma && f.f16c && f.os_saves_avx;
    default: return true;
  }
}

Kernel active_kernel() noexcept { return active().load(std::memory_order_relaxed); }

bool use_kernel(Kernel k) noexcept {
  if (!kernel_supported(k)) return false;
  active().store(k, std::memory_order_relaxed);
  return true;
}

bool available() noexcept { return active_kernel() != Kernel::kPortable; }

AlignedFloats::AlignedFloats(const AlignedFloats& other) {
  resize(other.size_);
  if (size_ > 0) std::memcpy(data_, other.data_, static_cast<size_t>(size_) * sizeof(float));
}

AlignedFloats::AlignedFloats(AlignedFloats&& other) noexcept : data_(other.data_), size_(other.size_) {
  other.data_ = nullptr;
  other.size_ = 0;
}

AlignedFloats& AlignedFloats::operator=(const AlignedFloats& other) {
  if (this != &other) {
    resize(other.size_);
    if (size_ > 0) std::memcpy(data_, other.data_, static_cast<size_t>(size_) * sizeof(float));
  }
  return *this;
}

AlignedFloats& AlignedFloats::operator=(AlignedFloats&& other) noexcept {
  if (this != &other) {
    ::operator delete[](data_, std::align_val_t{kAlignBytes});
    data_ = other.data_;
    size_ = other.size_;
    other.data_ = nullptr;
    other.size_ = 0;
  }
  return *this;
}

AlignedFloats::~AlignedFloats() { ::operator delete[](data_, std::align_val_t{kAlignBytes}); }

void AlignedFloats::resize(Index n) {
  if (n == size_) return;
  ::operator delete[](data_, std::align_val_t{kAlignBytes});
  data_ = nullptr;
  size_ = 0;
  if (n <= 0) return;
  data_ = static_cast<float*>(::operator new[](static_cast<size_t>(n) * sizeof(float), std::align_val_t{kAlignBytes}));
  size_ = n;
}

void AlignedFloats::assign_zero(Index n) {
  resize(n);
  if (size_ > 0) std::memset(data_, 0, static_cast<size_t>(size_) * sizeof(float));
}

void PanelMatrix::resize(Index n_rows, Index n_depth) {
  rows = n_rows;
  depth = n_depth;
  const Index needed = panels() * kPanelRows * depth;
  if (data.size() < needed) data.resize(needed);
  const Index used = rows % kPanelRows;
  if (used == 0) return;
  float* last = data.data() + (panels() - 1) * depth * kPanelRows;
  for (Index k = 0; k < depth; ++k)
    for (Index r = used; r < kPanelRows; ++r) last[k * kPanelRows + r] = 0.0f;
}

void pack_panels(PanelMatrix& a, Index row0, Index k0, const float* src, Index n_rows,
                 Index n_depth, Index row_stride, Index depth_stride) {
  assert(row0 + n_rows <= a.rows && k0 + n_depth <= a.depth);
  if (n_rows <= 0 || n_depth <= 0) return;
  float* dst = a.data.data();
  const Index depth = a.depth;
  const Index p_first = row0 / kPanelRows, p_last = (row0 + n_rows - 1) / kPanelRows;
  // One destination panel at a time (its writes are sequential); inside, blocks of kBlock
  // depth values so both the 32 source rows and the destination block stay in L1.
  constexpr Index kBlock = 64;
#pragma omp parallel for schedule(static) if (run_parallel(n_rows * n_depth, kParallelPack))
  for (Index p = p_first; p <= p_last; ++p) {
    const Index m_begin = std::max(row0, p * kPanelRows);
    const Index m_end = std::min(row0 + n_rows, (p + 1) * kPanelRows);
    float* panel = dst + (p * depth + k0) * kPanelRows;
    for (Index kb = 0; kb < n_depth; kb += kBlock) {
      const Index k_end = std::min(n_depth, kb + kBlock);
      if (row_stride == 1) {
        // Source rows of the panel are contiguous for each k: copy runs of up to 32.
        for (Index k = kb; k < k_end; ++k) {
          const float* s = src + k * depth_stride + (m_begin - row0);
          float* d = panel + k * kPanelRows + (m_begin - p * kPanelRows);
          for (Index m = 0; m < m_end - m_begin; ++m) d[m] = s[m];
        }
      } else {
        if (const auto pack16 = table().pack_16_rows; pack16 != nullptr && depth_stride == 1) {
          // Row-major weights: 16×16 in-register transposes, whole 16-row halves only.
          Index m = m_begin;
          for (; (m - p * kPanelRows) % 16 == 0 && m + 16 <= m_end; m += 16)
            pack16(panel + (m - p * kPanelRows) + kb * kPanelRows,
                         src + (m - row0) * row_stride + kb, row_stride, k_end - kb);
          for (; m < m_end; ++m) {
            const float* s = src + (m - row0) * row_stride;
            float* d = panel + (m - p * kPanelRows);
            for (Index k = kb; k < k_end; ++k) d[k * kPanelRows] = s[k];
          }
          continue;
        }
        for (Index m = m_begin; m < m_end; ++m) {
          const float* s = src + (m - row0) * row_stride;
          float* d = panel + (m - p * kPanelRows);
          for (Index k = kb; k < k_end; ++k) d[k * kPanelRows] = s[k * depth_stride];
        }
      }
    }
  }
}

void pack_tiles(TileMatrix& x, const float* src, Index depth, Index cols, Index depth_stride,
                Index col_stride) {
  x.depth = depth;
  x.cols = cols;
  const Index n_tiles = x.tiles();
  if (x.data.size() < n_tiles * kTileCols * depth) x.data.resize(n_tiles * kTileCols * depth);
  float* dst = x.data.data();
  if (const Index used = cols % kTileCols; used != 0) {
    float* last = dst + (n_tiles - 1) * depth * kTileCols;
    for (Index k = 0; k < depth; ++k)
      for (Index j = used; j < kTileCols; ++j) last[k * kTileCols + j] = 0.0f;
  }
#pragma omp parallel for schedule(static) if (run_parallel(depth * cols, kParallelPack))
  for (Index t = 0; t < n_tiles; ++t) {
    const Index j0 = t * kTileCols;
    const Index nj = std::min(kTileCols, cols - j0);
    float* d = dst + t * depth * kTileCols;
    for (Index k = 0; k < depth; ++k) {
      const float* s = src + k * depth_stride + j0 * col_stride;
      for (Index j = 0; j < nj; ++j) d[k * kTileCols + j] = s[j * col_stride];
    }
  }
}

void gemm(const PanelMatrix& a, const float* x, Index ldx, Index n, float* c, Index ldc,
          bool accumulate) {
  const Index n_panels = a.panels();
  const Index n_tiles = (n + kTileCols - 1) / kTileCols;
  const Index depth = a.depth;
  const float* ad = a.data.data();
  const auto tile = table().panel_tile;
#pragma omp parallel for schedule(static) if (run_parallel(a.rows * depth * n, kParallelMacs))
  for (Index item = 0; item < n_panels * n_tiles; ++item) {
    const Index p = item / n_tiles;
    const Index t = item % n_tiles;
    const Index m0 = p * kPanelRows, j0 = t * kTileCols;
    const Index m_valid = std::min(kPanelRows, a.rows - m0);
    const Index n_valid = std::min(kTileCols, n - j0);
    tile(ad + p * depth * kPanelRows, depth, x + j0 * ldx, ldx, 1, c + j0 * ldc + m0, ldc, m_valid,
         n_valid, accumulate);
  }
}

void gemm(const PanelMatrix& a, const TileMatrix& x, float* c, Index ldc, bool accumulate) {
  assert(a.depth == x.depth);
  const Index n_panels = a.panels();
  const Index n_tiles = x.tiles();
  const Index depth = a.depth;
  const float* ad = a.data.data();
  const float* xd = x.data.data();
  const auto tile = table().panel_tile;
#pragma omp parallel for schedule(static) if (run_parallel(a.rows * depth * x.cols, kParallelMacs))
  for (Index item = 0; item < n_panels * n_tiles; ++item) {
    const Index p = item / n_tiles;
    const Index t = item % n_tiles;
    const Index m0 = p * kPanelRows, j0 = t * kTileCols;
    const Index m_valid = std::min(kPanelRows, a.rows - m0);
    const Index n_valid = std::min(kTileCols, x.cols - j0);
    tile(ad + p * depth * kPanelRows, depth, xd + t * depth * kTileCols, 1, kTileCols, c + j0 * ldc + m0,
         ldc, m_valid, n_valid, accumulate);
  }
}

void gemm_rowmajor(const RowMajorPart* parts, int n_parts, Index rows, const float* x, Index ldx,
                   Index n, float* c, Index ldc, bool accumulate) {
  table().gemm_rowmajor(parts, n_parts, rows, x, ldx, n, c, ldc, accumulate);
}

void VectorPanels::resize(Index n_rows, Index n_depth, bool half_precision) {
  half = half_precision;
  rows = n_rows;
  depth = n_depth;
  const size_t n = static_cast<size_t>(panels() * kRows * depth);
  if (half) {
    f16.assign(n, 0);
    f32.resize(0);
  } else {
    f32.assign_zero(static_cast<Index>(n));
    f16.clear();
  }
}

void pack_vector_panels(VectorPanels& a, Index k0, const float* src, Index n_rows, Index n_depth,
                        Index row_stride, Index depth_stride) {
  assert(n_rows <= a.rows && k0 + n_depth <= a.depth);
  for (Index r = 0; r < n_rows; ++r)
    for (Index k = 0; k < n_depth; ++k) {
      const size_t at = static_cast<size_t>(((r / 16) * a.depth + k0 + k) * 16 + r % 16);
      const float v = src[r * row_stride + k * depth_stride];
      if (a.half)
        a.f16[at] = Eigen::numext::bit_cast<uint16_t>(Eigen::half(v));  // round to nearest even
      else
        a.f32[static_cast<Index>(at)] = v;
    }
}

void gemv(const VectorPanels& a, const float* x, Index ldx, Index n, float* c, Index ldc,
          bool accumulate) {
  gemv_panels(a, 0, a.panels(), x, ldx, n, c, ldc, accumulate);
}

void gemv_panels(const VectorPanels& a, Index panel0, Index panel1, const float* x, Index ldx, Index n,
                 float* c, Index ldc, bool accumulate) {
  assert(0 <= panel0 && panel0 <= panel1 && panel1 <= a.panels());
  const kernels::VectorPanelsRef ref{a.f32.data(), a.f16.data(), a.half, a.rows, a.depth};
  table().gemv_panels(ref, panel0, panel1, x, ldx, n, c, ldc, accumulate);
}

}  // namespace inbetween::nn::packed
