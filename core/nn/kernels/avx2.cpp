// The AVX2 kernel table (this file alone is compiled with -mavx2 -mfma -mf16c; see
// kernel_table.hpp), for CPUs without AVX-512 (e.g. AMD EPYC before Zen 4). 16 registers of 8
// floats: a panel (32 rows) is multiplied as two 16-row strips, each strip × 4 columns in 8
// accumulators (+ 2 for A, 1 broadcast); 8×8 in-register transposes for packing; the two
// matrix × few-vectors kernels keep 8 accumulators in flight.
#include <immintrin.h>

#include "core/nn/kernels/kernel_table.hpp"

namespace inbetween::nn::packed::kernels {

namespace {

constexpr Index kPanel = 32;  // rows per panel

inline Index imin(Index a, Index b) { return a < b ? a : b; }

// Lanes [0, valid) on (valid clamped to [0, 8]).
inline __m256i lane_mask(Index valid) {
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const int v = static_cast<int>(valid < 0 ? 0 : (valid > 8 ? 8 : valid));
  return _mm256_cmpgt_epi32(_mm256_set1_epi32(v), iota);
}

inline float horizontal_sum(__m256 v) {
  __m128 s = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
  s = _mm_add_ps(s, _mm_movehl_ps(s, s));
  s = _mm_add_ss(s, _mm_movehdup_ps(s));
  return _mm_cvtss_f32(s);
}

// c[0:valid] (+)= the 16 lanes (lo, hi), valid ≤ 16.
inline void store_16(float* c, __m256 lo, __m256 hi, Index valid, bool accumulate) {
  if (valid >= 16) {
    if (accumulate) {
      lo = _mm256_add_ps(lo, _mm256_loadu_ps(c));
      hi = _mm256_add_ps(hi, _mm256_loadu_ps(c + 8));
    }
    _mm256_storeu_ps(c, lo);
    _mm256_storeu_ps(c + 8, hi);
    return;
  }
  const __m256i m_lo = lane_mask(valid), m_hi = lane_mask(valid - 8);
  if (accumulate) {
    lo = _mm256_add_ps(lo, _mm256_maskload_ps(c, m_lo));
    hi = _mm256_add_ps(hi, _mm256_maskload_ps(c + 8, m_hi));
  }
  _mm256_maskstore_ps(c, m_lo, lo);
  _mm256_maskstore_ps(c + 8, m_hi, hi);
}

// C[0:m_valid, 0:NC] (+)= strip (16 rows at a[k·a_stride], depth) · X, X(k, j) = x[j·x_col + k·x_k].
template <int NC>
void strip(const float* a, Index a_stride, Index depth, const float* x, Index x_col, Index x_k,
           float* c, Index ldc, Index m_valid, bool accumulate) {
  __m256 lo[NC], hi[NC];
  for (int j = 0; j < NC; ++j) {
    lo[j] = _mm256_setzero_ps();
    hi[j] = _mm256_setzero_ps();
  }
  for (Index k = 0; k < depth; ++k) {
    const __m256 a_lo = _mm256_loadu_ps(a + k * a_stride);
    const __m256 a_hi = _mm256_loadu_ps(a + k * a_stride + 8);
    const float* xk = x + k * x_k;
    for (int j = 0; j < NC; ++j) {
      const __m256 b = _mm256_broadcast_ss(xk + j * x_col);
      lo[j] = _mm256_fmadd_ps(a_lo, b, lo[j]);
      hi[j] = _mm256_fmadd_ps(a_hi, b, hi[j]);
    }
  }
  for (int j = 0; j < NC; ++j) store_16(c + j * ldc, lo[j], hi[j], m_valid, accumulate);
}

void strip_any(Index n_cols, const float* a, Index a_stride, Index depth, const float* x, Index x_col,
               Index x_k, float* c, Index ldc, Index m_valid, bool accumulate) {
  switch (n_cols) {
    case 1: strip<1>(a, a_stride, depth, x, x_col, x_k, c, ldc, m_valid, accumulate); break;
    case 2: strip<2>(a, a_stride, depth, x, x_col, x_k, c, ldc, m_valid, accumulate); break;
    case 3: strip<3>(a, a_stride, depth, x, x_col, x_k, c, ldc, m_valid, accumulate); break;
    default: strip<4>(a, a_stride, depth, x, x_col, x_k, c, ldc, m_valid, accumulate); break;
  }
}

void panel_tile(const float* a, Index depth, const float* x, Index x_col, Index x_k, float* c,
                Index ldc, Index m_valid, Index n_valid, bool accumulate) {
  for (Index h = 0; h < 2 && m_valid > 16 * h; ++h)
    for (Index j = 0; j < n_valid; j += 4)
      strip_any(imin(4, n_valid - j), a + 16 * h, kPanel, depth, x + j * x_col, x_col, x_k,
                c + j * ldc + 16 * h, ldc, m_valid - 16 * h, accumulate);
}

// In-register transpose of an 8×8 block: in r[i] = row i, out r[j] = column j.
inline void transpose8(__m256 r[8]) {
  __m256 t[8], u[8];
  for (int i = 0; i < 4; ++i) {
    t[2 * i] = _mm256_unpacklo_ps(r[2 * i], r[2 * i + 1]);
    t[2 * i + 1] = _mm256_unpackhi_ps(r[2 * i], r[2 * i + 1]);
  }
  for (int b = 0; b < 2; ++b) {
    u[4 * b + 0] = _mm256_shuffle_ps(t[4 * b], t[4 * b + 2], 0x44);
    u[4 * b + 1] = _mm256_shuffle_ps(t[4 * b], t[4 * b + 2], 0xEE);
    u[4 * b + 2] = _mm256_shuffle_ps(t[4 * b + 1], t[4 * b + 3], 0x44);
    u[4 * b + 3] = _mm256_shuffle_ps(t[4 * b + 1], t[4 * b + 3], 0xEE);
  }
  for (int q = 0; q < 4; ++q) {
    r[q] = _mm256_permute2f128_ps(u[q], u[4 + q], 0x20);
    r[4 + q] = _mm256_permute2f128_ps(u[q], u[4 + q], 0x31);
  }
}

// d[k·32 + i] = s[i·row_stride + k], i < 16, k < n_depth: two 8-row halves, 8 depths at a time.
void pack_16_rows(float* d, const float* s, Index row_stride, Index n_depth) {
  __m256 r[8];
  for (Index half = 0; half < 2; ++half) {
    const float* sh = s + half * 8 * row_stride;
    float* dh = d + half * 8;
    for (Index k = 0; k < n_depth; k += 8) {
      const Index nk = imin(8, n_depth - k);
      const __m256i m = lane_mask(nk);
      for (int i = 0; i < 8; ++i) r[i] = _mm256_maskload_ps(sh + i * row_stride + k, m);
      transpose8(r);
      for (Index j = 0; j < nk; ++j) _mm256_storeu_ps(dh + (k + j) * kPanel, r[j]);
    }
  }
}

// The 16 rows of vector panel i at depth k, widened to float (two registers).
template <bool kHalf>
inline void load_16(const char* panel, Index k, __m256& lo, __m256& hi) {
  if constexpr (kHalf) {
    const __m128i* p = reinterpret_cast<const __m128i*>(panel) + 2 * k;
    lo = _mm256_cvtph_ps(_mm_loadu_si128(p));
    hi = _mm256_cvtph_ps(_mm_loadu_si128(p + 1));
  } else {
    const float* p = reinterpret_cast<const float*>(panel) + 16 * k;
    lo = _mm256_loadu_ps(p);
    hi = _mm256_loadu_ps(p + 8);
  }
}

// P consecutive 16-row panels (byte step apart) times NC columns: P·NC·2 ≤ 8 accumulators, P
// weight streams in flight. C[16·i + r, n] (+)= Σ_k panel_i(r, k) · x[n·ldx + k].
template <bool kHalf, int P, int NC>
void vector_panel_block(const char* panel, Index step, Index depth, const float* x, Index ldx,
                        float* c, Index ldc, Index valid, bool accumulate) {
  __m256 lo[P][NC], hi[P][NC];
  for (int i = 0; i < P; ++i)
    for (int n = 0; n < NC; ++n) lo[i][n] = hi[i][n] = _mm256_setzero_ps();
  for (Index k = 0; k < depth; ++k) {
    __m256 b[NC];
    for (int n = 0; n < NC; ++n) b[n] = _mm256_broadcast_ss(x + n * ldx + k);
    for (int i = 0; i < P; ++i) {
      __m256 a_lo, a_hi;
      load_16<kHalf>(panel + i * step, k, a_lo, a_hi);
      for (int n = 0; n < NC; ++n) {
        lo[i][n] = _mm256_fmadd_ps(a_lo, b[n], lo[i][n]);
        hi[i][n] = _mm256_fmadd_ps(a_hi, b[n], hi[i][n]);
      }
    }
  }
  for (int i = 0; i < P; ++i)
    for (int n = 0; n < NC; ++n)
      store_16(c + n * ldc + 16 * i, lo[i][n], hi[i][n], imin(16, valid - 16 * i), accumulate);
}

template <bool kHalf, int NC>
void vector_panels_columns(const VectorPanelsRef& a, Index panel0, Index panel1, const float* x,
                           Index ldx, float* c, Index ldc, bool accumulate) {
  const Index step = kHalf ? a.depth * 16 * 2 : a.depth * 16 * 4;  // bytes per panel
  const char* base = kHalf ? reinterpret_cast<const char*>(a.f16) : reinterpret_cast<const char*>(a.f32);
  constexpr int P = NC == 1 ? 4 : (NC == 2 ? 2 : 1);
  Index p = panel0;
  for (; p + P <= panel1; p += P)
    vector_panel_block<kHalf, P, NC>(base + p * step, step, a.depth, x, ldx, c + p * 16, ldc,
                                     a.rows - p * 16, accumulate);
  for (; p < panel1; ++p)
    vector_panel_block<kHalf, 1, NC>(base + p * step, step, a.depth, x, ldx, c + p * 16, ldc,
                                     a.rows - p * 16, accumulate);
}

// The register type and operations the shared blocks (vector_common.inl) are written in.
struct Isa {
  using V = __m256;
  using Mask = __m256i;
  static constexpr Index kLanes = 8;
  static V zero() { return _mm256_setzero_ps(); }
  static V load(const float* p) { return _mm256_loadu_ps(p); }
  static Mask mask(Index valid) { return lane_mask(valid); }
  static V load_masked(const float* p, Mask m) { return _mm256_maskload_ps(p, m); }
  static V fma(V a, V b, V c) { return _mm256_fmadd_ps(a, b, c); }
  static float sum(V v) { return horizontal_sum(v); }
  static constexpr int rowmajor_rows(int nc) { return nc == 1 ? 8 : (nc == 2 ? 4 : 2); }  // R·NC ≤ 8 accumulators
};

#include "core/nn/kernels/vector_common.inl"

constexpr KernelTable kTable{"avx2", panel_tile, pack_16_rows, gemm_rowmajor, gemv_panels};

}  // namespace

const KernelTable& avx2_table() { return kTable; }

}  // namespace inbetween::nn::packed::kernels
