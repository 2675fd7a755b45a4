// Exact small-case checks of core/nn's layers: each layer's forward and backward (Linear,
// activations, the LSTM cell) on hand-computed values.
#include <gtest/gtest.h>

#include "tests/core/nn_test_support.hpp"

namespace inbetween::nn {
namespace {

using namespace inbetween::nn::test;


TEST(NnLayers, LinearForwardBackward) {
  RowMat W(2, 3);
  W << 1, 2, 3, 4, 5, 6;
  Vector<double> b(2);
  b << 0.5, -1.0;
  Matrix<double> x(3, 2);
  x << 1, 0, -1, 1, 2, 0;  // columns (1, −1, 2) and (0, 1, 0)
  Matrix<double> y(2, 2);
  linear_forward<double>(view(y), view(std::as_const(x)), rm(W), ConstVecView<double>(b.data(), 2));
  EXPECT_NEAR(y(0, 0), 5.5, kExactTol);  // 1 − 2 + 6 + 0.5
  EXPECT_NEAR(y(1, 0), 10.0, kExactTol); // 4 − 5 + 12 − 1
  EXPECT_NEAR(y(0, 1), 2.5, kExactTol);
  EXPECT_NEAR(y(1, 1), 4.0, kExactTol);

  Matrix<double> dy(2, 2);
  dy << 1, 0, 0, 2;
  RowMat dW = RowMat::Zero(2, 3);
  Vector<double> db = Vector<double>::Zero(2);
  Matrix<double> dx = Matrix<double>::Zero(3, 2);
  linear_backward<double>(view(dx), RowMajorView<double>(dW.data(), 2, 3, Eigen::OuterStride<>(3)),
                          VecView<double>(db.data(), 2), view(std::as_const(dy)),
                          view(std::as_const(x)), rm(W));
  Matrix<double> dx_expected(3, 2);
  dx_expected << 1, 8, 2, 10, 3, 12;  // Wᵀ dy
  RowMat dW_expected(2, 3);
  dW_expected << 1, -1, 2, 0, 2, 0;   // dy xᵀ
  EXPECT_LE((dx - dx_expected).cwiseAbs().maxCoeff(), kExactTol);
  EXPECT_LE((dW - dW_expected).cwiseAbs().maxCoeff(), kExactTol);
  EXPECT_NEAR(db(0), 1.0, kExactTol);
  EXPECT_NEAR(db(1), 2.0, kExactTol);
}

TEST(NnLayers, Activations) {
  Matrix<double> x(3, 1), y(3, 1), dy = Matrix<double>::Ones(3, 1), dx(3, 1);
  x << -2.0, 0.0, 3.0;
  leaky_relu_forward<double>(view(y), view(std::as_const(x)));
  EXPECT_NEAR(y(0), -0.02, kExactTol);
  EXPECT_NEAR(y(1), 0.0, kExactTol);
  EXPECT_NEAR(y(2), 3.0, kExactTol);
  leaky_relu_backward<double>(view(dx), view(std::as_const(dy)), view(std::as_const(y)));
  EXPECT_NEAR(dx(0), 0.01, kExactTol);
  EXPECT_NEAR(dx(1), 0.01, kExactTol);  // torch: slope at 0 is the negative slope
  EXPECT_NEAR(dx(2), 1.0, kExactTol);

  x << 0.0, std::log(3.0), -std::log(3.0);
  sigmoid_forward<double>(view(y), view(std::as_const(x)));
  EXPECT_NEAR(y(0), 0.5, kExactTol);
  EXPECT_NEAR(y(1), 0.75, kExactTol);
  EXPECT_NEAR(y(2), 0.25, kExactTol);
  sigmoid_backward<double>(view(dx), view(std::as_const(dy)), view(std::as_const(y)));
  EXPECT_NEAR(dx(0), 0.25, kExactTol);
  EXPECT_NEAR(dx(1), 0.1875, kExactTol);

  x << 0.0, std::log(2.0), -std::log(2.0);  // tanh(ln 2) = (4 − 1) / (4 + 1)
  tanh_forward<double>(view(y), view(std::as_const(x)));
  EXPECT_NEAR(y(0), 0.0, kExactTol);
  EXPECT_NEAR(y(1), 0.6, kExactTol);
  EXPECT_NEAR(y(2), -0.6, kExactTol);
  tanh_backward<double>(view(dx), view(std::as_const(dy)), view(std::as_const(y)));
  EXPECT_NEAR(dx(0), 1.0, kExactTol);
  EXPECT_NEAR(dx(1), 0.64, kExactTol);

  Matrix<double> z(2, 1);
  z << -1.0, 1.0;
  Vector<double> b(2);
  b << 0.5, -2.0;
  bias_leaky_relu_forward<double>(view(z), ConstVecView<double>(b.data(), 2));
  EXPECT_NEAR(z(0), -0.005, kExactTol);
  EXPECT_NEAR(z(1), -0.01, kExactTol);
}

TEST(NnLayers, LstmCellForwardBackward) {
  // H = 1: pre-activations i 0, f ln 3, g ln 2, o 0 → i 0.5, f 0.75, g 0.6, o 0.5; c_prev 2.
  Matrix<double> gates(4, 1), cell_prev(1, 1), cell(1, 1), tanh_cell(1, 1), h(1, 1);
  gates << 0.0, std::log(3.0), std::log(2.0), 0.0;
  cell_prev << 2.0;
  lstm_cell_forward<double>(view(gates), view(std::as_const(cell_prev)), view(cell),
                            view(tanh_cell), view(h));
  EXPECT_NEAR(gates(0), 0.5, kExactTol);
  EXPECT_NEAR(gates(1), 0.75, kExactTol);
  EXPECT_NEAR(gates(2), 0.6, kExactTol);
  EXPECT_NEAR(gates(3), 0.5, kExactTol);
  EXPECT_NEAR(cell(0), 1.8, kExactTol);  // 0.75·2 + 0.5·0.6
  EXPECT_NEAR(tanh_cell(0), 0.9468060128462683, kExactTol);
  EXPECT_NEAR(h(0), 0.47340300642313415, kExactTol);

  // dh = 1, ∂L/∂c_t from later = 0.5: dc = 0.5 + o(1 − tanh²c) = 0.551779187019076.
  Matrix<double> dh = Matrix<double>::Ones(1, 1), dcell(1, 1), dgates(4, 1);
  dcell << 0.5;
  lstm_cell_backward<double>(view(dgates), view(dcell), view(dcell), view(std::as_const(dh)),
                             view(std::as_const(gates)), view(std::as_const(cell_prev)),
                             view(std::as_const(tanh_cell)));
  EXPECT_NEAR(dgates(0), 0.0827668780528614, kExactTol);   // dc·g·i(1−i)
  EXPECT_NEAR(dgates(1), 0.2069171951321535, kExactTol);   // dc·c_prev·f(1−f)
  EXPECT_NEAR(dgates(2), 0.17656933984610432, kExactTol);  // dc·i·(1−g²)
  EXPECT_NEAR(dgates(3), 0.23670150321156708, kExactTol);  // dh·tanh(c)·o(1−o)
  EXPECT_NEAR(dcell(0), 0.413834390264307, kExactTol);     // dc·f
}

}  // namespace
}  // namespace inbetween::nn
