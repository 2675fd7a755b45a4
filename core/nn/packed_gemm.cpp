// Packed float kernels (see packed_gemm.hpp): a 32×8 AVX-512 register tile over panels of A,
// in-register 16×16 transposes for packing, and two matrix × few-vectors kernels (row-major
// dot products on the parameters, 16-row float/fp16 panels for snapshots). Plain loops otherwise.
#include "core/nn/packed_gemm.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <new>
#include <omp.h>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace inbetween::nn::packed {

namespace {

// Products with fewer multiply-adds stay on the calling thread (an OpenMP fork costs ~µs).
constexpr Index kParallelMacs = Index(1) << 20;
constexpr Index kParallelPack = Index(1) << 18;

bool run_parallel(Index work, Index threshold) {
  return work >= threshold && omp_get_max_threads() > 1 && !omp_in_parallel();
}

#if defined(__AVX512F__)

__mmask16 lane_mask(Index valid) {
  if (valid >= 16) return 0xFFFF;
  if (valid <= 0) return 0;
  return static_cast<__mmask16>((1u << valid) - 1u);
}

// Sum of the 16 lanes. The masked forms with an explicit source avoid GCC 12's false
// "-Wuninitialized" inside the unmasked intrinsics (and _mm512_reduce_add_ps).
inline float horizontal_sum(__m512 v) {
  constexpr __mmask16 kAll = 0xFFFF;
  __m512 t = _mm512_add_ps(v, _mm512_mask_shuffle_f32x4(v, kAll, v, v, 0x4E));  // 256-bit halves
  t = _mm512_add_ps(t, _mm512_mask_shuffle_f32x4(t, kAll, t, t, 0xB1));        // 128-bit quarters
  t = _mm512_add_ps(t, _mm512_mask_permute_ps(t, kAll, t, 0x4E));               // 64-bit pairs
  t = _mm512_add_ps(t, _mm512_mask_permute_ps(t, kAll, t, 0xB1));               // neighbours
  return _mm512_cvtss_f32(t);
}

// In-register transpose of a 16×16 block: in r[i] = row i, out r[j] = column j
// (unpack pairs of rows, then 64-bit pairs, then 128-bit lanes; masked forms as above).
inline void transpose16(__m512 r[16]) {
  constexpr __mmask16 kAll = 0xFFFF;
  constexpr __mmask8 kAll8 = 0xFF;
  __m512 t[16], u[16];
  for (int i = 0; i < 8; ++i) {
    t[2 * i] = _mm512_mask_unpacklo_ps(r[2 * i], kAll, r[2 * i], r[2 * i + 1]);
    t[2 * i + 1] = _mm512_mask_unpackhi_ps(r[2 * i], kAll, r[2 * i], r[2 * i + 1]);
  }
  // u[4b + q], 128-bit lane L: column 4L + q of rows 4b … 4b+3.
  for (int b = 0; b < 4; ++b) {
    const __m512d lo0 = _mm512_castps_pd(t[4 * b]), lo1 = _mm512_castps_pd(t[4 * b + 2]);
    const __m512d hi0 = _mm512_castps_pd(t[4 * b + 1]), hi1 = _mm512_castps_pd(t[4 * b + 3]);
    u[4 * b + 0] = _mm512_castpd_ps(_mm512_mask_unpacklo_pd(lo0, kAll8, lo0, lo1));
    u[4 * b + 1] = _mm512_castpd_ps(_mm512_mask_unpackhi_pd(lo0, kAll8, lo0, lo1));
    u[4 * b + 2] = _mm512_castpd_ps(_mm512_mask_unpacklo_pd(hi0, kAll8, hi0, hi1));
    u[4 * b + 3] = _mm512_castpd_ps(_mm512_mask_unpackhi_pd(hi0, kAll8, hi0, hi1));
  }
  // Gather lane L of u[q], u[4+q], u[8+q], u[12+q] into column 4L + q.
  for (int q = 0; q < 4; ++q) {
    const __m512 x0 = u[q], x1 = u[4 + q], x2 = u[8 + q], x3 = u[12 + q];
    const __m512 s0 = _mm512_mask_shuffle_f32x4(x0, kAll, x0, x1, 0x88);  // lanes 0,2 | 0,2
    const __m512 s1 = _mm512_mask_shuffle_f32x4(x0, kAll, x0, x1, 0xDD);  // lanes 1,3 | 1,3
    const __m512 s2 = _mm512_mask_shuffle_f32x4(x2, kAll, x2, x3, 0x88);
    const __m512 s3 = _mm512_mask_shuffle_f32x4(x2, kAll, x2, x3, 0xDD);
    r[q] = _mm512_mask_shuffle_f32x4(s0, kAll, s0, s2, 0x88);
    r[8 + q] = _mm512_mask_shuffle_f32x4(s0, kAll, s0, s2, 0xDD);
    r[4 + q] = _mm512_mask_shuffle_f32x4(s1, kAll, s1, s3, 0x88);
    r[12 + q] = _mm512_mask_shuffle_f32x4(s1, kAll, s1, s3, 0xDD);
  }
}

// Packs 16 consecutive source rows (row-major, contiguous along k) into lanes
// [lane0, lane0 + 16) of a panel: d[k·32 + lane0 + i] = s[i·row_stride + k], k < n_depth.
void pack_16_rows(float* d, const float* s, Index row_stride, Index n_depth) {
  __m512 r[16];
  for (Index k = 0; k < n_depth; k += 16) {
    const Index nk = std::min<Index>(16, n_depth - k);
    const __mmask16 m = lane_mask(nk);
    for (int i = 0; i < 16; ++i) r[i] = _mm512_maskz_loadu_ps(m, s + i * row_stride + k);
    transpose16(r);
    for (Index j = 0; j < nk; ++j) _mm512_storeu_ps(d + (k + j) * kPanelRows, r[j]);
  }
}

// Stores the two-register column j of a 32-row tile into C, masked to the valid rows.
inline void store_column(float* c, __m512 lo, __m512 hi, __mmask16 m_lo, __mmask16 m_hi,
                         bool accumulate) {
  if (accumulate) {
    lo = _mm512_add_ps(lo, _mm512_maskz_loadu_ps(m_lo, c));
    if (m_hi) hi = _mm512_add_ps(hi, _mm512_maskz_loadu_ps(m_hi, c + 16));
  }
  _mm512_mask_storeu_ps(c, m_lo, lo);
  if (m_hi) _mm512_mask_storeu_ps(c + 16, m_hi, hi);
}

// C[0:m_valid, 0:NR] (+)= panel (32, depth) · X (depth, NR), X column-major (ldx).
template <int NR>
void tile_direct(const float* a, Index depth, const float* x, Index ldx, float* c, Index ldc,
                 Index m_valid, bool accumulate) {
  __m512 lo[NR], hi[NR];
  const float* xj[NR];
  for (int j = 0; j < NR; ++j) {
    lo[j] = _mm512_setzero_ps();
    hi[j] = _mm512_setzero_ps();
    xj[j] = x + j * ldx;
  }
  for (Index k = 0; k < depth; ++k) {
    const __m512 a_lo = _mm512_load_ps(a + k * kPanelRows);
    const __m512 a_hi = _mm512_load_ps(a + k * kPanelRows + 16);
    for (int j = 0; j < NR; ++j) {
      const __m512 b = _mm512_set1_ps(xj[j][k]);
      lo[j] = _mm512_fmadd_ps(a_lo, b, lo[j]);
      hi[j] = _mm512_fmadd_ps(a_hi, b, hi[j]);
    }
  }
  const __mmask16 m_lo = lane_mask(m_valid), m_hi = lane_mask(m_valid - 16);
  for (int j = 0; j < NR; ++j) store_column(c + j * ldc, lo[j], hi[j], m_lo, m_hi, accumulate);
}

// C[0:m_valid, 0:n_valid] (+)= panel (32, depth) · tile (depth, 8), n_valid ≤ 8.
void tile_packed(const float* a, Index depth, const float* x, float* c, Index ldc, Index m_valid,
                 Index n_valid, bool accumulate) {
  constexpr int NR = static_cast<int>(kTileCols);
  __m512 lo[NR], hi[NR];
  for (int j = 0; j < NR; ++j) {
    lo[j] = _mm512_setzero_ps();
    hi[j] = _mm512_setzero_ps();
  }
  for (Index k = 0; k < depth; ++k) {
    const __m512 a_lo = _mm512_load_ps(a + k * kPanelRows);
    const __m512 a_hi = _mm512_load_ps(a + k * kPanelRows + 16);
    const float* xk = x + k * NR;
    for (int j = 0; j < NR; ++j) {
      const __m512 b = _mm512_set1_ps(xk[j]);
      lo[j] = _mm512_fmadd_ps(a_lo, b, lo[j]);
      hi[j] = _mm512_fmadd_ps(a_hi, b, hi[j]);
    }
  }
  const __mmask16 m_lo = lane_mask(m_valid), m_hi = lane_mask(m_valid - 16);
  for (int j = 0; j < n_valid; ++j)
    store_column(c + j * ldc, lo[j], hi[j], m_lo, m_hi, accumulate);
}

void tile_direct_any(Index n_cols, const float* a, Index depth, const float* x, Index ldx,
                     float* c, Index ldc, Index m_valid, bool accumulate) {
  switch (n_cols) {
    case 1: tile_direct<1>(a, depth, x, ldx, c, ldc, m_valid, accumulate); break;
    case 2: tile_direct<2>(a, depth, x, ldx, c, ldc, m_valid, accumulate); break;
    case 3: tile_direct<3>(a, depth, x, ldx, c, ldc, m_valid, accumulate); break;
    case 4: tile_direct<4>(a, depth, x, ldx, c, ldc, m_valid, accumulate); break;
    case 5: tile_direct<5>(a, depth, x, ldx, c, ldc, m_valid, accumulate); break;
    case 6: tile_direct<6>(a, depth, x, ldx, c, ldc, m_valid, accumulate); break;
    case 7: tile_direct<7>(a, depth, x, ldx, c, ldc, m_valid, accumulate); break;
    default: tile_direct<8>(a, depth, x, ldx, c, ldc, m_valid, accumulate); break;
  }
}

// R rows × NC columns of C from row-major weight parts: R·NC running dot products.
template <int R, int NC>
void rowmajor_block(const RowMajorPart* parts, int n_parts, Index m0, const float* x, Index ldx,
                    float* c, Index ldc, bool accumulate) {
  __m512 s[R][NC];
  for (int r = 0; r < R; ++r)
    for (int n = 0; n < NC; ++n) s[r][n] = _mm512_setzero_ps();
  for (int p = 0; p < n_parts; ++p) {
    const RowMajorPart& part = parts[p];
    const float* w = part.data + m0 * part.ld;
    const float* xp = x + part.x_row0;
    Index k = 0;
    for (; k + 16 <= part.cols; k += 16) {
      __m512 xv[NC];
      for (int n = 0; n < NC; ++n) xv[n] = _mm512_loadu_ps(xp + n * ldx + k);
      for (int r = 0; r < R; ++r) {
        const __m512 wv = _mm512_loadu_ps(w + r * part.ld + k);
        for (int n = 0; n < NC; ++n) s[r][n] = _mm512_fmadd_ps(wv, xv[n], s[r][n]);
      }
    }
    if (k < part.cols) {
      const __mmask16 m = lane_mask(part.cols - k);
      __m512 xv[NC];
      for (int n = 0; n < NC; ++n) xv[n] = _mm512_maskz_loadu_ps(m, xp + n * ldx + k);
      for (int r = 0; r < R; ++r) {
        const __m512 wv = _mm512_maskz_loadu_ps(m, w + r * part.ld + k);
        for (int n = 0; n < NC; ++n) s[r][n] = _mm512_fmadd_ps(wv, xv[n], s[r][n]);
      }
    }
  }
  for (int n = 0; n < NC; ++n)
    for (int r = 0; r < R; ++r) {
      const float v = horizontal_sum(s[r][n]);
      float& out = c[n * ldc + m0 + r];
      out = accumulate ? out + v : v;
    }
}

template <int NC>
void rowmajor_columns(const RowMajorPart* parts, int n_parts, Index rows, const float* x,
                      Index ldx, float* c, Index ldc, bool accumulate) {
  constexpr int R = 4;
  Index m = 0;
  for (; m + R <= rows; m += R) rowmajor_block<R, NC>(parts, n_parts, m, x, ldx, c, ldc, accumulate);
  for (; m < rows; ++m) rowmajor_block<1, NC>(parts, n_parts, m, x, ldx, c, ldc, accumulate);
}

// One 16-row panel times NC columns: C[0:m_valid, 0:NC] (+)= panel (16, depth) · X.
// Half panels are widened with vcvtph2ps; both read the panel as one stream.
template <bool kHalf, int NC>
void vector_panel(const void* panel, Index depth, const float* x, Index ldx, float* c, Index ldc,
                  Index m_valid, bool accumulate) {
  constexpr int kChains = 4;  // independent accumulators per column (FMA latency × throughput)
  __m512 s[NC][kChains];
  for (int n = 0; n < NC; ++n)
    for (int u = 0; u < kChains; ++u) s[n][u] = _mm512_setzero_ps();
  auto load = [&](Index k) {
    if constexpr (kHalf)
      return _mm512_cvtph_ps(_mm256_loadu_si256(static_cast<const __m256i*>(panel) + k));
    else
      return _mm512_loadu_ps(static_cast<const float*>(panel) + k * 16);
  };
  Index k = 0;
  for (; k + kChains <= depth; k += kChains) {
    __m512 a[kChains];
    for (int u = 0; u < kChains; ++u) a[u] = load(k + u);
    for (int n = 0; n < NC; ++n)
      for (int u = 0; u < kChains; ++u)
        s[n][u] = _mm512_fmadd_ps(a[u], _mm512_set1_ps(x[n * ldx + k + u]), s[n][u]);
  }
  for (; k < depth; ++k) {
    const __m512 a0 = load(k);
    for (int n = 0; n < NC; ++n) s[n][0] = _mm512_fmadd_ps(a0, _mm512_set1_ps(x[n * ldx + k]), s[n][0]);
  }
  const __mmask16 m = lane_mask(m_valid);
  for (int n = 0; n < NC; ++n) {
    __m512 v = _mm512_add_ps(_mm512_add_ps(s[n][0], s[n][1]), _mm512_add_ps(s[n][2], s[n][3]));
    float* cp = c + n * ldc;
    if (accumulate) v = _mm512_add_ps(v, _mm512_maskz_loadu_ps(m, cp));
    _mm512_mask_storeu_ps(cp, m, v);
  }
}

// P consecutive 16-row panels times one column: P weight streams in flight at once. At B = 1 the
// step loop is bound by how fast the weights stream from cache, and several streams help
// (bench_infer). Same sums as vector_panel<kHalf, 1> on each panel.
template <bool kHalf, int P>
void vector_panel_group(const char* panel, Index step, Index depth, const float* x, float* c,
                        Index valid, bool accumulate) {
  constexpr int kChains = 4;
  __m512 s[P][kChains];
  for (int i = 0; i < P; ++i)
    for (int u = 0; u < kChains; ++u) s[i][u] = _mm512_setzero_ps();
  auto load = [&](int i, Index k) {
    if constexpr (kHalf)
      return _mm512_cvtph_ps(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(panel + i * step) + k));
    else
      return _mm512_loadu_ps(reinterpret_cast<const float*>(panel + i * step) + k * 16);
  };
  Index k = 0;
  for (; k + kChains <= depth; k += kChains)
    for (int u = 0; u < kChains; ++u) {
      const __m512 xk = _mm512_set1_ps(x[k + u]);
      for (int i = 0; i < P; ++i) s[i][u] = _mm512_fmadd_ps(load(i, k + u), xk, s[i][u]);
    }
  for (; k < depth; ++k) {
    const __m512 xk = _mm512_set1_ps(x[k]);
    for (int i = 0; i < P; ++i) s[i][0] = _mm512_fmadd_ps(load(i, k), xk, s[i][0]);
  }
  for (int i = 0; i < P; ++i) {
    __m512 v = _mm512_add_ps(_mm512_add_ps(s[i][0], s[i][1]), _mm512_add_ps(s[i][2], s[i][3]));
    const __mmask16 m = lane_mask(std::min<Index>(16, valid - 16 * i));
    float* cp = c + i * 16;
    if (accumulate) v = _mm512_add_ps(v, _mm512_maskz_loadu_ps(m, cp));
    _mm512_mask_storeu_ps(cp, m, v);
  }
}

template <bool kHalf, int NC>
void vector_panels_columns(const VectorPanels& a, Index panel0, Index panel1, const float* x, Index ldx,
                           float* c, Index ldc, bool accumulate) {
  const Index step = kHalf ? a.depth * 16 * 2 : a.depth * 16 * 4;  // bytes per panel
  const char* base = kHalf ? reinterpret_cast<const char*>(a.f16.data())
                           : reinterpret_cast<const char*>(a.f32.data());
  Index p = panel0;
  if constexpr (NC == 1) {
    constexpr int kGroup = 4;  // panels in flight; 2 and 4 measured alike, both above 1
    for (; p + kGroup <= panel1; p += kGroup)
      vector_panel_group<kHalf, kGroup>(base + p * step, step, a.depth, x, c + p * 16, a.rows - p * 16, accumulate);
  }
  for (; p < panel1; ++p)
    vector_panel<kHalf, NC>(base + p * step, a.depth, x, ldx, c + p * 16, ldc,
                            std::min<Index>(16, a.rows - p * 16), accumulate);
}

template <bool kHalf>
void vector_panels_any(const VectorPanels& a, Index p0, Index p1, const float* x, Index ldx, Index n, float* c,
                       Index ldc, bool accumulate) {
  Index j = 0;
  for (; j + 4 <= n; j += 4)
    vector_panels_columns<kHalf, 4>(a, p0, p1, x + j * ldx, ldx, c + j * ldc, ldc, accumulate);
  switch (n - j) {
    case 3: vector_panels_columns<kHalf, 3>(a, p0, p1, x + j * ldx, ldx, c + j * ldc, ldc, accumulate); break;
    case 2: vector_panels_columns<kHalf, 2>(a, p0, p1, x + j * ldx, ldx, c + j * ldc, ldc, accumulate); break;
    case 1: vector_panels_columns<kHalf, 1>(a, p0, p1, x + j * ldx, ldx, c + j * ldc, ldc, accumulate); break;
    default: break;
  }
}

#endif  // __AVX512F__

}  // namespace

bool available() noexcept {
#if defined(__AVX512F__)
  return true;
#else
  return false;
#endif
}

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
#if defined(__AVX512F__)
        if (depth_stride == 1) {
          // Row-major weights: 16×16 in-register transposes, whole 16-row halves only.
          Index m = m_begin;
          for (; (m - p * kPanelRows) % 16 == 0 && m + 16 <= m_end; m += 16)
            pack_16_rows(panel + (m - p * kPanelRows) + kb * kPanelRows,
                         src + (m - row0) * row_stride + kb, row_stride, k_end - kb);
          for (; m < m_end; ++m) {
            const float* s = src + (m - row0) * row_stride;
            float* d = panel + (m - p * kPanelRows);
            for (Index k = kb; k < k_end; ++k) d[k * kPanelRows] = s[k];
          }
          continue;
        }
#endif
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
#pragma omp parallel for schedule(static) if (run_parallel(a.rows * depth * n, kParallelMacs))
  for (Index item = 0; item < n_panels * n_tiles; ++item) {
    const Index p = item / n_tiles;
    const Index t = item % n_tiles;
    const Index m0 = p * kPanelRows, j0 = t * kTileCols;
    const Index m_valid = std::min(kPanelRows, a.rows - m0);
    const Index n_valid = std::min(kTileCols, n - j0);
#if defined(__AVX512F__)
    tile_direct_any(n_valid, ad + p * depth * kPanelRows, depth, x + j0 * ldx, ldx,
                    c + j0 * ldc + m0, ldc, m_valid, accumulate);
#else
    const float* ap = ad + p * depth * kPanelRows;
    for (Index j = 0; j < n_valid; ++j)
      for (Index r = 0; r < m_valid; ++r) {
        float s = 0.0f;
        for (Index k = 0; k < depth; ++k) s += ap[k * kPanelRows + r] * x[(j0 + j) * ldx + k];
        float& out = c[(j0 + j) * ldc + m0 + r];
        out = accumulate ? out + s : s;
      }
#endif
  }
}

void gemm(const PanelMatrix& a, const TileMatrix& x, float* c, Index ldc, bool accumulate) {
  assert(a.depth == x.depth);
  const Index n_panels = a.panels();
  const Index n_tiles = x.tiles();
  const Index depth = a.depth;
  const float* ad = a.data.data();
  const float* xd = x.data.data();
#pragma omp parallel for schedule(static) if (run_parallel(a.rows * depth * x.cols, kParallelMacs))
  for (Index item = 0; item < n_panels * n_tiles; ++item) {
    const Index p = item / n_tiles;
    const Index t = item % n_tiles;
    const Index m0 = p * kPanelRows, j0 = t * kTileCols;
    const Index m_valid = std::min(kPanelRows, a.rows - m0);
    const Index n_valid = std::min(kTileCols, x.cols - j0);
#if defined(__AVX512F__)
    tile_packed(ad + p * depth * kPanelRows, depth, xd + t * depth * kTileCols, c + j0 * ldc + m0,
                ldc, m_valid, n_valid, accumulate);
#else
    const float* ap = ad + p * depth * kPanelRows;
    const float* xt = xd + t * depth * kTileCols;
    for (Index j = 0; j < n_valid; ++j)
      for (Index r = 0; r < m_valid; ++r) {
        float s = 0.0f;
        for (Index k = 0; k < depth; ++k) s += ap[k * kPanelRows + r] * xt[k * kTileCols + j];
        float& out = c[(j0 + j) * ldc + m0 + r];
        out = accumulate ? out + s : s;
      }
#endif
  }
}

void gemm_rowmajor(const RowMajorPart* parts, int n_parts, Index rows, const float* x, Index ldx,
                   Index n, float* c, Index ldc, bool accumulate) {
#if defined(__AVX512F__)
  Index j = 0;
  for (; j + 4 <= n; j += 4)
    rowmajor_columns<4>(parts, n_parts, rows, x + j * ldx, ldx, c + j * ldc, ldc, accumulate);
  switch (n - j) {
    case 3: rowmajor_columns<3>(parts, n_parts, rows, x + j * ldx, ldx, c + j * ldc, ldc, accumulate); break;
    case 2: rowmajor_columns<2>(parts, n_parts, rows, x + j * ldx, ldx, c + j * ldc, ldc, accumulate); break;
    case 1: rowmajor_columns<1>(parts, n_parts, rows, x + j * ldx, ldx, c + j * ldc, ldc, accumulate); break;
    default: break;
  }
#else
  for (Index j = 0; j < n; ++j)
    for (Index m = 0; m < rows; ++m) {
      float s = 0.0f;
      for (int p = 0; p < n_parts; ++p)
        for (Index k = 0; k < parts[p].cols; ++k)
          s += parts[p].data[m * parts[p].ld + k] * x[j * ldx + parts[p].x_row0 + k];
      float& out = c[j * ldc + m];
      out = accumulate ? out + s : s;
    }
#endif
}

void VectorPanels::resize(Index n_rows, Index n_depth, bool half_precision) {
  half = half_precision && available();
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
#if defined(__AVX512F__)
      if (a.half) {
        a.f16[at] = static_cast<uint16_t>(_cvtss_sh(v, _MM_FROUND_TO_NEAREST_INT));
        continue;
      }
#endif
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
#if defined(__AVX512F__)
  if (a.half)
    vector_panels_any<true>(a, panel0, panel1, x, ldx, n, c, ldc, accumulate);
  else
    vector_panels_any<false>(a, panel0, panel1, x, ldx, n, c, ldc, accumulate);
#else
  for (Index j = 0; j < n; ++j)
    for (Index m = panel0 * VectorPanels::kRows; m < std::min(a.rows, panel1 * VectorPanels::kRows); ++m) {
      float s = 0.0f;
      for (Index k = 0; k < a.depth; ++k)
        s += a.f32[((m / 16) * a.depth + k) * 16 + m % 16] * x[j * ldx + k];
      float& out = c[j * ldc + m];
      out = accumulate ? out + s : s;
    }
#endif
}

}  // namespace inbetween::nn::packed
