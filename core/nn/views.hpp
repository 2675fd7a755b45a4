// Eigen view types shared by every core/nn op: column-major (rows, cols) maps with an outer
// stride, so a step's column block or a row band of a larger matrix is passed without a copy.
// Not owning: the caller keeps the storage alive.
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI

namespace inbetween::nn {

using Index = Eigen::Index;

template <class Scalar>
using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
template <class Scalar>
using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
using MaskMatrix = Eigen::Matrix<uint8_t, Eigen::Dynamic, Eigen::Dynamic>;

// Column-major view, element (r, c) at data[c * stride + r].
template <class Scalar>
using MatView = Eigen::Map<Matrix<Scalar>, 0, Eigen::OuterStride<>>;
template <class Scalar>
using ConstMatView = Eigen::Map<const Matrix<Scalar>, 0, Eigen::OuterStride<>>;

// Row-major view of a parameter tensor (out, in) as stored in safetensors / torch.nn.Linear.
template <class Scalar>
using RowMajorView =
    Eigen::Map<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>, 0,
               Eigen::OuterStride<>>;
template <class Scalar>
using ConstRowMajorView =
    Eigen::Map<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>, 0,
               Eigen::OuterStride<>>;

template <class Scalar>
using VecView = Eigen::Map<Vector<Scalar>>;
template <class Scalar>
using ConstVecView = Eigen::Map<const Vector<Scalar>>;

// Whole-matrix view of a column-major matrix.
template <class Scalar>
MatView<Scalar> view(Matrix<Scalar>& m) {
  return MatView<Scalar>(m.data(), m.rows(), m.cols(), Eigen::OuterStride<>(m.rows()));
}
template <class Scalar>
ConstMatView<Scalar> view(const Matrix<Scalar>& m) {
  return ConstMatView<Scalar>(m.data(), m.rows(), m.cols(), Eigen::OuterStride<>(m.rows()));
}

// Rows [row0, row0 + n) and columns [col0, col0 + n_cols) of a view.
template <class Scalar>
MatView<Scalar> sub(const MatView<Scalar>& m, Index row0, Index n_rows, Index col0, Index n_cols) {
  return MatView<Scalar>(const_cast<Scalar*>(m.data()) + col0 * m.outerStride() + row0, n_rows,
                         n_cols, Eigen::OuterStride<>(m.outerStride()));
}
template <class Scalar>
ConstMatView<Scalar> sub(const ConstMatView<Scalar>& m, Index row0, Index n_rows, Index col0,
                         Index n_cols) {
  return ConstMatView<Scalar>(m.data() + col0 * m.outerStride() + row0, n_rows, n_cols,
                              Eigen::OuterStride<>(m.outerStride()));
}

// Column block t of width b (step t of a frame-major sequence matrix), all rows.
template <class Scalar>
MatView<Scalar> step_block(Matrix<Scalar>& m, Index t, Index b) {
  return MatView<Scalar>(m.data() + t * b * m.rows(), m.rows(), b, Eigen::OuterStride<>(m.rows()));
}
template <class Scalar>
ConstMatView<Scalar> step_block(const Matrix<Scalar>& m, Index t, Index b) {
  return ConstMatView<Scalar>(m.data() + t * b * m.rows(), m.rows(), b,
                              Eigen::OuterStride<>(m.rows()));
}

template <class Scalar>
ConstMatView<Scalar> as_const(const MatView<Scalar>& m) {
  return ConstMatView<Scalar>(m.data(), m.rows(), m.cols(), Eigen::OuterStride<>(m.outerStride()));
}

}  // namespace inbetween::nn
