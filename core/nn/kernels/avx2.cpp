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

// R rows × NC columns of C from row-major weight parts: R·NC running dot products (8 lanes each).
template <int R, int NC>
void rowmajor_block(const RowMajorBlock* parts, int n_parts, Index m0, const float* x, Index ldx,
                    float* c, Index ldc, bool accumulate) {
  __m256 s[R][NC];
  for (int r = 0; r < R; ++r)
    for (int n = 0; n < NC; ++n) s[r][n] = _mm256_setzero_ps();
  for (int p = 0; p < n_parts; ++p) {
    const RowMajorBlock& part = parts[p];
    const float* w = part.data + m0 * part.ld;
    const float* xp = x + part.x_row0;
    Index k = 0;
    for (; k + 8 <= part.cols; k += 8) {
      __m256 xv[NC];
      for (int n = 0; n < NC; ++n) xv[n] = _mm256_loadu_ps(xp + n * ldx + k);
      for (int r = 0; r < R; ++r) {
        const __m256 wv = _mm256_loadu_ps(w + r * part.ld + k);
        for (int n = 0; n < NC; ++n) s[r][n] = _mm256_fmadd_ps(wv, xv[n], s[r][n]);
      }
    }
    if (k < part.cols) {
      const __m256i m = lane_mask(part.cols - k);
      __m256 xv[NC];
      for (int n = 0; n < NC; ++n) xv[n] = _mm256_maskload_ps(xp + n * ldx + k, m);
      for (int r = 0; r < R; ++r) {
        const __m256 wv = _mm256_maskload_ps(w + r * part.ld + k, m);
        for (int n = 0; n < NC; ++n) s[r][n] = _mm256_fmadd_ps(wv, xv[n], s[r][n]);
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
void rowmajor_columns(const RowMajorBlock* parts, int n_parts, Index rows, const float* x, Index ldx,
                      float* c, Index ldc, bool accumulate) {
  constexpr int R = NC == 1 ? 8 : (NC == 2 ? 4 : 2);  // R·NC ≤ 8 accumulators
  Index m = 0;
  for (; m + R <= rows; m += R) rowmajor_block<R, NC>(parts, n_parts, m, x, ldx, c, ldc, accumulate);
  for (; m < rows; ++m) rowmajor_block<1, NC>(parts, n_parts, m, x, ldx, c, ldc, accumulate);
}

void gemm_rowmajor(const RowMajorBlock* parts, int n_parts, Index rows, const float* x, Index ldx,
                   Index n, float* c, Index ldc, bool accumulate) {
  Index j = 0;
  for (; j + 4 <= n; j += 4)
    rowmajor_columns<4>(parts, n_parts, rows, x + j * ldx, ldx, c + j * ldc, ldc, accumulate);
  switch (n - j) {
    case 3: rowmajor_columns<3>(parts, n_parts, rows, x + j * ldx, ldx, c + j * ldc, ldc, accumulate); break;
    case 2: rowmajor_columns<2>(parts, n_parts, rows, x + j * ldx, ldx, c + j * ldc, ldc, accumulate); break;
    case 1: rowmajor_columns<1>(parts, n_parts, rows, x + j * ldx, ldx, c + j * ldc, ldc, accumulate); break;
    default: break;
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

template <bool kHalf>
void vector_panels_any(const VectorPanelsRef& a, Index p0, Index p1, const float* x, Index ldx,
                       Index n, float* c, Index ldc, bool accumulate) {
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

void gemv_panels(const VectorPanelsRef& a, Index panel0, Index panel1, const float* x, Index ldx,
                 Index n, float* c, Index ldc, bool accumulate) {
  if (a.half)
    vector_panels_any<true>(a, panel0, panel1, x, ldx, n, c, ldc, accumulate);
  else
    vector_panels_any<false>(a, panel0, panel1, x, ldx, n, c, ldc, accumulate);
}

constexpr KernelTable kTable{"avx2", panel_tile, pack_16_rows, gemm_rowmajor, gemv_panels};

}  // namespace

const KernelTable& avx2_table() { return kTable; }

}  // namespace inbetween::nn::packed::kernels
