// Library-internal, included by the vector kernel units only (avx2.cpp, avx512.cpp), inside their
// anonymous namespace, after they define `Isa` (their register type and its operations) and
// `vector_panels_columns`: the parts of a kernel table whose algorithm is the same for every
// vector width. Being textually included into an anonymous namespace, each unit gets its own
// copy compiled with its own ISA flags (no inline function is shared across units; see
// kernel_table.hpp).
//
// Isa provides: V (a register of kLanes floats), Mask, zero(), load(p), mask(valid) (lanes
// [0, valid) on), load_masked(p, m) (off lanes read as 0), fma(a, b, c) = a·b + c, sum(v) (of the
// lanes), and rowmajor_rows(NC) (rows per block: R·NC accumulators fit the register file).

// R rows × NC columns of C from row-major weight parts: R·NC running dot products of kLanes lanes.
// C(m0 + r, n) (+)= Σ_p Σ_k W_p(m0 + r, k) · X(x_row0_p + k, n), X(k, n) = x[n·ldx + k].
template <int R, int NC>
void rowmajor_block(const RowMajorBlock* parts, int n_parts, Index m0, const float* x, Index ldx,
                    float* c, Index ldc, bool accumulate) {
  using V = typename Isa::V;
  constexpr Index L = Isa::kLanes;
  V s[R][NC];
  for (int r = 0; r < R; ++r)
    for (int n = 0; n < NC; ++n) s[r][n] = Isa::zero();
  for (int p = 0; p < n_parts; ++p) {
    const RowMajorBlock& part = parts[p];
    const float* w = part.data + m0 * part.ld;
    const float* xp = x + part.x_row0;
    Index k = 0;
    for (; k + L <= part.cols; k += L) {
      V xv[NC];
      for (int n = 0; n < NC; ++n) xv[n] = Isa::load(xp + n * ldx + k);
      for (int r = 0; r < R; ++r) {
        const V wv = Isa::load(w + r * part.ld + k);
        for (int n = 0; n < NC; ++n) s[r][n] = Isa::fma(wv, xv[n], s[r][n]);
      }
    }
    if (k < part.cols) {
      const typename Isa::Mask m = Isa::mask(part.cols - k);
      V xv[NC];
      for (int n = 0; n < NC; ++n) xv[n] = Isa::load_masked(xp + n * ldx + k, m);
      for (int r = 0; r < R; ++r) {
        const V wv = Isa::load_masked(w + r * part.ld + k, m);
        for (int n = 0; n < NC; ++n) s[r][n] = Isa::fma(wv, xv[n], s[r][n]);
      }
    }
  }
  for (int n = 0; n < NC; ++n)
    for (int r = 0; r < R; ++r) {
      const float v = Isa::sum(s[r][n]);
      float& out = c[n * ldc + m0 + r];
      out = accumulate ? out + v : v;
    }
}

template <int NC>
void rowmajor_columns(const RowMajorBlock* parts, int n_parts, Index rows, const float* x, Index ldx,
                      float* c, Index ldc, bool accumulate) {
  constexpr int R = Isa::rowmajor_rows(NC);
  Index m = 0;
  for (; m + R <= rows; m += R) rowmajor_block<R, NC>(parts, n_parts, m, x, ldx, c, ldc, accumulate);
  for (; m < rows; ++m) rowmajor_block<1, NC>(parts, n_parts, m, x, ldx, c, ldc, accumulate);
}

// KernelTable::gemm_rowmajor: columns in groups of 4, then the 1–3 left.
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

// KernelTable::gemv_panels on the unit's vector_panels_columns: columns in groups of 4, then the
// 1–3 left, float or half panels.
template <bool kHalf>
void vector_panels_any(const VectorPanelsRef& a, Index p0, Index p1, const float* x, Index ldx, Index n,
                       float* c, Index ldc, bool accumulate) {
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
