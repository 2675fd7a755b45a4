// WeightOperator and OuterProductAccumulator: dispatch of each product to the packed float
// kernels or to Eigen, and the packing of weights, snapshots and deltas (see weight_operator.hpp).
#include "core/nn/weight_operator.hpp"

#include <omp.h>

#include <algorithm>
#include <cassert>
#include <type_traits>

namespace inbetween::nn {

namespace {

// The packed kernels are float only; whether one is active (not the portable loops) is asked at
// run time (packed::available()).
template <class Scalar>
constexpr bool kPackedScalar = std::is_same_v<Scalar, float>;

}  // namespace

template <class Scalar>
void WeightOperator<Scalar>::set(Index rows, std::initializer_list<Part> parts) {
  assert(parts.size() >= 1 && parts.size() <= kMaxParts);
  rows_ = rows;
  depth_ = 0;
  n_parts_ = 0;
  for (const Part& p : parts) {
    part_row0_[n_parts_] = depth_;
    parts_[n_parts_++] = p;
    depth_ += p.cols;
  }
  backend_ = MatmulBackend::kEigen;
  has_transposed_ = false;
  use_snapshot_ = false;
}

template <class Scalar>
ConstRowMajorView<Scalar> WeightOperator<Scalar>::part_view(int p) const {
  return ConstRowMajorView<Scalar>(parts_[p].data, rows_, parts_[p].cols,
                                   Eigen::OuterStride<>(parts_[p].ld));
}

template <class Scalar>
void WeightOperator<Scalar>::snapshot(bool half) {
  if constexpr (kPackedScalar<Scalar>) {
    if (!packed::available()) return;
    snapshot_.resize(rows_, depth_, half);
    for (int p = 0; p < n_parts_; ++p)
      packed::pack_vector_panels(snapshot_, part_row0_[p], parts_[p].data, rows_, parts_[p].cols,
                                 parts_[p].ld, 1);
    has_snapshot_ = true;
  } else {
    (void)half;
  }
}

template <class Scalar>
void WeightOperator<Scalar>::prepare(MatmulBackend backend, bool transposed, bool use_snapshot) {
  backend_ = kPackedScalar<Scalar> && packed::available() ? backend : MatmulBackend::kEigen;
  has_transposed_ = false;
  use_snapshot_ = use_snapshot && has_snapshot_ && backend_ == MatmulBackend::kRowMajor;
  if constexpr (kPackedScalar<Scalar>) {
    if (backend_ != MatmulBackend::kPacked) return;
    panels_.resize(rows_, depth_);
    for (int p = 0; p < n_parts_; ++p)
      packed::pack_panels(panels_, 0, part_row0_[p], parts_[p].data, rows_, parts_[p].cols,
                          parts_[p].ld, 1);
    if (transposed) {
      // Wᵀ (depth, rows): Wᵀ(part_row0 + k, r) = W_p(r, k) = data[r·ld + k].
      panels_transposed_.resize(depth_, rows_);
      for (int p = 0; p < n_parts_; ++p)
        packed::pack_panels(panels_transposed_, part_row0_[p], 0, parts_[p].data, parts_[p].cols,
                            rows_, 1, parts_[p].ld);
      has_transposed_ = true;
    }
  }
}

template <class Scalar>
int WeightOperator<Scalar>::row_threads(Index columns) const {
  if (columns >= kRowSplitMaxColumns || backend_ == MatmulBackend::kPacked || omp_in_parallel()) return 1;
  return static_cast<int>(std::clamp<Index>(rows_ / kMinRowsPerThread, 1, omp_get_max_threads()));
}

template <class Scalar>
void WeightOperator<Scalar>::apply(MatView<Scalar> out, ConstMatView<Scalar> in,
                                   bool accumulate) const {
  assert(out.rows() == rows_ && in.rows() == depth_ && out.cols() == in.cols());
  const int n = row_threads(in.cols());
  if (n == 1) {
    apply_rows(out, in, accumulate, 0, rows_);
    return;
  }
  // Whole 16-row panels per thread (the snapshot's layout), the last thread takes the rest.
  const Index panels = (rows_ + packed::VectorPanels::kRows - 1) / packed::VectorPanels::kRows;
#pragma omp parallel num_threads(n)
  {
    const int t = omp_get_thread_num(), used = omp_get_num_threads();
    const Index r0 = std::min(rows_, panels * t / used * packed::VectorPanels::kRows);
    const Index r1 = t + 1 == used ? rows_ : std::min(rows_, panels * (t + 1) / used * packed::VectorPanels::kRows);
    if (r1 > r0) apply_rows(out, in, accumulate, r0, r1);
  }
}

template <class Scalar>
void WeightOperator<Scalar>::apply_rows(MatView<Scalar> out, ConstMatView<Scalar> in, bool accumulate,
                                        Index r0, Index r1) const {
  const Index nr = r1 - r0;
  if constexpr (kPackedScalar<Scalar>) {
    if (backend_ == MatmulBackend::kPacked) {
      assert(r0 == 0 && r1 == rows_);
      packed::gemm(panels_, in.data(), in.outerStride(), in.cols(), out.data(), out.outerStride(),
                   accumulate);
      return;
    }
    if (use_snapshot_) {
      constexpr Index kR = packed::VectorPanels::kRows;
      packed::gemv_panels(snapshot_, r0 / kR, (r1 + kR - 1) / kR, in.data(), in.outerStride(), in.cols(), out.data(),
                          out.outerStride(), accumulate);
      return;
    }
    if (backend_ == MatmulBackend::kRowMajor) {
      packed::RowMajorPart parts[kMaxParts];
      for (int p = 0; p < n_parts_; ++p)
        parts[p] = {parts_[p].data + r0 * parts_[p].ld, parts_[p].cols, parts_[p].ld, part_row0_[p]};
      packed::gemm_rowmajor(parts, n_parts_, nr, in.data(), in.outerStride(), in.cols(), out.data() + r0,
                            out.outerStride(), accumulate);
      return;
    }
  }
  auto rows = out.middleRows(r0, nr);
  for (int p = 0; p < n_parts_; ++p) {
    const auto x = in.middleRows(part_row0_[p], parts_[p].cols);
    if (p == 0 && !accumulate)
      rows.noalias() = part_view(p).middleRows(r0, nr) * x;
    else
      rows.noalias() += part_view(p).middleRows(r0, nr) * x;
  }
}

template <class Scalar>
void WeightOperator<Scalar>::apply_transposed(MatView<Scalar> out, ConstMatView<Scalar> in,
                                              bool accumulate) const {
  assert(out.rows() == depth_ && in.rows() == rows_ && out.cols() == in.cols());
  if constexpr (kPackedScalar<Scalar>) {
    if (has_transposed_) {
      packed::gemm(panels_transposed_, in.data(), in.outerStride(), in.cols(), out.data(),
                   out.outerStride(), accumulate);
      return;
    }
  }
  for (int p = 0; p < n_parts_; ++p) {
    auto y = out.middleRows(part_row0_[p], parts_[p].cols);
    if (accumulate)
      y.noalias() += part_view(p).transpose() * in;
    else
      y.noalias() = part_view(p).transpose() * in;
  }
}

template <class Scalar>
void OuterProductAccumulator<Scalar>::set_delta(ConstMatView<Scalar> delta,
                                                MatmulBackend backend) {
  delta_ = delta.data();
  delta_rows_ = delta.rows();
  delta_cols_ = delta.cols();
  delta_stride_ = delta.outerStride();
  use_packed_ = kPackedScalar<Scalar> && packed::available() && backend != MatmulBackend::kEigen;
  if constexpr (kPackedScalar<Scalar>) {
    // Δᵀ (N, out): Δᵀ(k, j) = Δ(j, k) = delta[k·stride + j].
    if (use_packed_)
      packed::pack_tiles(delta_tiles_, delta_, delta_cols_, delta_rows_, delta_stride_, 1);
  }
}

template <class Scalar>
void OuterProductAccumulator<Scalar>::accumulate(Scalar* dw, Index ld, ConstMatView<Scalar> x) {
  assert(x.cols() == delta_cols_);
  if constexpr (kPackedScalar<Scalar>) {
    if (use_packed_) {
      // dWᵀ (in, out), column-major with stride ld, is exactly row-major dW: dWᵀ += x · Δᵀ.
      x_panels_.resize(x.rows(), x.cols());
      packed::pack_panels(x_panels_, 0, 0, x.data(), x.rows(), x.cols(), 1, x.outerStride());
      packed::gemm(x_panels_, delta_tiles_, dw, ld, true);
      return;
    }
  }
  RowMajorView<Scalar> dW(dw, delta_rows_, x.rows(), Eigen::OuterStride<>(ld));
  ConstMatView<Scalar> delta(delta_, delta_rows_, delta_cols_, Eigen::OuterStride<>(delta_stride_));
  dW.noalias() += delta * x.transpose();
}

template <class Scalar>
size_t WeightOperator<Scalar>::packed_bytes() const {
  return static_cast<size_t>(panels_.data.size() + panels_transposed_.data.size()) * sizeof(float) +
         (has_snapshot_ ? snapshot_.bytes() : 0);
}

template <class Scalar>
size_t OuterProductAccumulator<Scalar>::packed_bytes() const {
  return static_cast<size_t>(delta_tiles_.data.size() + x_panels_.data.size()) * sizeof(float);
}

template class WeightOperator<float>;
template class WeightOperator<double>;
template class OuterProductAccumulator<float>;
template class OuterProductAccumulator<double>;

}  // namespace inbetween::nn
