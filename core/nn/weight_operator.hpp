// WeightOperator: one weight matrix of the ARTN step loop, W (rows, depth) = the horizontal
// concatenation of up to three row-major parameter blocks (e.g. [W_ih[:, e1] | W_ih[:, e3] | W_hh]),
// prepared for out = W·in and out = Wᵀ·in on column blocks. OuterProductAccumulator: dW += Δ·Xᵀ
// over all steps at once. Both pick Eigen or the packed float kernels; neither owns parameters.
#pragma once

#include <cstddef>
#include <initializer_list>

#include "core/nn/packed_gemm.hpp"
#include "core/nn/views.hpp"

namespace inbetween::nn {

// How products run. kEigen works for every Scalar; kPacked (panel copies of W, made once per
// batch) and kRowMajor (reads the parameters in place, for a few columns) are float with a
// vector kernel (AVX2 or AVX-512, packed::available()) only and fall back to kEigen elsewhere.
enum class MatmulBackend { kEigen, kPacked, kRowMajor };

template <class Scalar>
class WeightOperator {
 public:
  static constexpr int kMaxParts = 3;
  struct Part {
    const Scalar* data = nullptr;  // W_p(r, k) = data[r · ld + k]
    Index cols = 0;
    Index ld = 0;
  };

  // W has `rows` rows; parts are concatenated left to right. Keeps pointers, copies nothing.
  void set(Index rows, std::initializer_list<Part> parts);
  // Chooses the backend; kPacked copies W into panels (and Wᵀ too if transposed is true).
  // With use_snapshot, kRowMajor reads the snapshot below instead of the parameters.
  void prepare(MatmulBackend backend, bool transposed, bool use_snapshot = false);

  // Copies W (as set() describes it now) into 16-row panels that stream in one pass, in float
  // or IEEE half precision (float with a vector kernel only; a no-op otherwise). Kept across set/prepare.
  void snapshot(bool half);
  void drop_snapshot() { has_snapshot_ = false; }

  Index rows() const { return rows_; }
  Index depth() const { return depth_; }
  // Bytes of the packed copies (0 unless kPacked).
  size_t packed_bytes() const;

  // out (rows, N) = W · in (depth, N), or += if accumulate. At a few columns (inference, N <
  // kRowSplitMaxColumns) outside a parallel region, the output rows are split between the OpenMP
  // threads (threads(), at least kMinRowsPerThread rows each), so each core streams its share of
  // W: at B = 1 the step is bound by how fast the weights stream, not by arithmetic.
  void apply(MatView<Scalar> out, ConstMatView<Scalar> in, bool accumulate) const;
  static constexpr Index kRowSplitMaxColumns = 8;
  static constexpr Index kMinRowsPerThread = 256;
  // The thread count apply() uses for `columns` columns.
  int row_threads(Index columns) const;
  // out (depth, N) = Wᵀ · in (rows, N), or += if accumulate.
  void apply_transposed(MatView<Scalar> out, ConstMatView<Scalar> in, bool accumulate) const;

 private:
  ConstRowMajorView<Scalar> part_view(int p) const;
  // Rows [r0, r1) of out = W · in (r0, r1 multiples of 16 unless r1 = rows).
  void apply_rows(MatView<Scalar> out, ConstMatView<Scalar> in, bool accumulate, Index r0, Index r1) const;

  Part parts_[kMaxParts];
  Index part_row0_[kMaxParts] = {};  // first column of part p inside W
  int n_parts_ = 0;
  Index rows_ = 0;
  Index depth_ = 0;
  MatmulBackend backend_ = MatmulBackend::kEigen;
  bool has_transposed_ = false;
  bool has_snapshot_ = false;
  bool use_snapshot_ = false;
  packed::VectorPanels snapshot_;          // W for matrix × vector (inference)
  packed::PanelMatrix panels_;             // W
  packed::PanelMatrix panels_transposed_;  // Wᵀ
};

// Accumulates weight gradients of one layer over all steps with one product:
// dW (out, in) += Δ (out, N) · Xᵀ (N, in), N = (f − 1)·B columns.
template <class Scalar>
class OuterProductAccumulator {
 public:
  // Δ (out, N); kept by pointer until the next set_delta. Packs it once for several accumulate()
  // (float with a vector kernel and any backend but kEigen; plain Eigen otherwise).
  void set_delta(ConstMatView<Scalar> delta, MatmulBackend backend);
  // dW += Δ · xᵀ, dW the (out, in) row-major block at dw with row stride ld; x (in, N).
  void accumulate(Scalar* dw, Index ld, ConstMatView<Scalar> x);
  // Bytes of the packing scratch.
  size_t packed_bytes() const;

 private:
  const Scalar* delta_ = nullptr;
  Index delta_rows_ = 0, delta_cols_ = 0, delta_stride_ = 0;
  bool use_packed_ = false;
  packed::TileMatrix delta_tiles_;  // Δᵀ (N, out) in tiles
  packed::PanelMatrix x_panels_;    // x (in, N) in panels
};

extern template class WeightOperator<float>;
extern template class WeightOperator<double>;
extern template class OuterProductAccumulator<float>;
extern template class OuterProductAccumulator<double>;

}  // namespace inbetween::nn
