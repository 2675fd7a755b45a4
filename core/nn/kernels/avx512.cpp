// The AVX-512 kernel table (this file alone is compiled with -mavx512f -mavx512bw -mavx512dq
// -mavx512vl -mfma -mf16c; see kernel_table.hpp): a 32×8 register tile over panels of A,
// in-register 16×16 transposes for packing, and two matrix × few-vectors kernels (row-major dot
// products on the parameters, 16-row float/fp16 panels for snapshots).
#include <immintrin.h>

#include "core/nn/kernels/kernel_table.hpp"

namespace inbetween::nn::packed::kernels {

namespace {

constexpr Index kPanel = 32;  // rows per panel: two 16-float registers
constexpr Index kTile = 8;    // columns per register tile

inline Index imin(Index a, Index b) { return a < b ? a : b; }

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
    const Index nk = imin(16, n_depth - k);
    const __mmask16 m = lane_mask(nk);
    for (int i = 0; i < 16; ++i) r[i] = _mm512_maskz_loadu_ps(m, s + i * row_stride + k);
    transpose16(r);
    for (Index j = 0; j < nk; ++j) _mm512_storeu_ps(d + (k + j) * kPanel, r[j]);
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
    const __m512 a_lo = _mm512_load_ps(a + k * kPanel);
    const __m512 a_hi = _mm512_load_ps(a + k * kPanel + 16);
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
  constexpr int NR = static_cast<int>(kTile);
  __m512 lo[NR], hi[NR];
  for (int j = 0; j < NR; ++j) {
    lo[j] = _mm512_setzero_ps();
    hi[j] = _mm512_setzero_ps();
  }
  for (Index k = 0; k < depth; ++k) {
    const __m512 a_lo = _mm512_load_ps(a + k * kPanel);
    const __m512 a_hi = _mm512_load_ps(a + k * kPanel + 16);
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
    const __mmask16 m = lane_mask(imin(16, valid - 16 * i));
    float* cp = c + i * 16;
    if (accumulate) v = _mm512_add_ps(v, _mm512_maskz_loadu_ps(m, cp));
    _mm512_mask_storeu_ps(cp, m, v);
  }
}

template <bool kHalf, int NC>
void vector_panels_columns(const VectorPanelsRef& a, Index panel0, Index panel1, const float* x, Index ldx,
                           float* c, Index ldc, bool accumulate) {
  const Index step = kHalf ? a.depth * 16 * 2 : a.depth * 16 * 4;  // bytes per panel
  const char* base = kHalf ? reinterpret_cast<const char*>(a.f16)
                           : reinterpret_cast<const char*>(a.f32);
  Index p = panel0;
  if constexpr (NC == 1) {
    constexpr int kGroup = 4;  // panels in flight; 2 and 4 measured alike, both above 1
    for (; p + kGroup <= panel1; p += kGroup)
      vector_panel_group<kHalf, kGroup>(base + p * step, step, a.depth, x, c + p * 16, a.rows - p * 16, accumulate);
  }
  for (; p < panel1; ++p)
    vector_panel<kHalf, NC>(base + p * step, a.depth, x, ldx, c + p * 16, ldc,
                            imin(16, a.rows - p * 16), accumulate);
}

void panel_tile(const float* a, Index depth, const float* x, Index x_col, Index x_k, float* c,
                Index ldc, Index m_valid, Index n_valid, bool accumulate) {
  if (x_k == 1)
    tile_direct_any(n_valid, a, depth, x, x_col, c, ldc, m_valid, accumulate);
  else if (x_col == 1 && x_k == kTile)
    tile_packed(a, depth, x, c, ldc, m_valid, n_valid, accumulate);
  else
    __builtin_trap();  // no caller passes another X layout (packed_gemm.cpp)
}

// The register type and operations the shared blocks (vector_common.inl) are written in.
struct Isa {
  using V = __m512;
  using Mask = __mmask16;
  static constexpr Index kLanes = 16;
  static V zero() { return _mm512_setzero_ps(); }
  static V load(const float* p) { return _mm512_loadu_ps(p); }
  static Mask mask(Index valid) { return lane_mask(valid); }
  static V load_masked(const float* p, Mask m) { return _mm512_maskz_loadu_ps(m, p); }
  static V fma(V a, V b, V c) { return _mm512_fmadd_ps(a, b, c); }
  static float sum(V v) { return horizontal_sum(v); }
  static constexpr int rowmajor_rows(int) { return 4; }
};

#include "core/nn/kernels/vector_common.inl"

constexpr KernelTable kTable{"avx512", panel_tile, pack_16_rows, gemm_rowmajor, gemv_panels};

}  // namespace

const KernelTable& avx512_table() { return kTable; }

}  // namespace inbetween::nn::packed::kernels
