// core/nn's optimizers: Adam against PyTorch's formula, SGD with momentum, exact resume from a
// restored state, gradient-norm clipping.
#include <gtest/gtest.h>

#include "tests/core/nn_test_support.hpp"

namespace inbetween::nn {
namespace {

using namespace inbetween::nn::test;

ParamBuffer<double> one_parameter(double value) {
  ParamBuffer<double> p;
  p.add("w", {1});
  p.finalize();
  p.values()(0) = value;
  return p;
}

TEST(NnOptimizer, AdamMatchesTorchFormula) {
  ParamBuffer<double> p = one_parameter(1.0);
  Optimizer<double> adam(OptimizerKind::kAdam, p.size(), 0.1);
  p.grads()(0) = 0.5;
  adam.step(p);
  EXPECT_NEAR(p.values()(0), 0.900000002, kExactTol);
  p.grads()(0) = -1.0;
  adam.step(p);
  EXPECT_NEAR(p.values()(0), 0.9366103542405654, kExactTol);
  EXPECT_NEAR(adam.first_moment()(0), -0.055, kExactTol);
  EXPECT_NEAR(adam.second_moment()(0), 0.00124975, kExactTol);
  EXPECT_EQ(adam.step_count(), 2);
}

TEST(NnOptimizer, SgdMomentum) {
  ParamBuffer<double> p = one_parameter(1.0);
  Optimizer<double> sgd(OptimizerKind::kSgd, p.size(), 0.1, 0.9);
  p.grads()(0) = 0.5;
  sgd.step(p);
  EXPECT_NEAR(p.values()(0), 0.95, kExactTol);
  p.grads()(0) = -1.0;
  sgd.step(p);
  EXPECT_NEAR(p.values()(0), 1.005, kExactTol);  // buf = 0.9·0.5 − 1
  Optimizer<double> plain(OptimizerKind::kSgd, p.size(), 0.1);
  plain.step(p);
  EXPECT_NEAR(p.values()(0), 1.105, kExactTol);
  EXPECT_EQ(plain.first_moment().size(), 0);
}

TEST(NnOptimizer, RestoredStateResumesExactly) {
  for (OptimizerKind kind : {OptimizerKind::kAdam, OptimizerKind::kSgd}) {
    ParamBuffer<float> a;
    a.add("w", {3, 5});
    a.finalize();
    Optimizer<float> opt(kind, a.size(), 0.01f, 0.9f);
    Xoshiro256ss rng(9);
    auto step = [&](ParamBuffer<float>& p, Optimizer<float>& o) {
      for (Index i = 0; i < p.grads().size(); ++i) p.grads()(i) = static_cast<float>(rng.uniform(-1, 1));
      o.step(p);
    };
    for (int i = 0; i < 3; ++i) step(a, opt);
    ParamBuffer<float> b = a;
    Optimizer<float> resumed(kind, b.size(), 0.01f, 0.9f);
    resumed.first_moment() = opt.first_moment();
    resumed.second_moment() = opt.second_moment();
    resumed.set_step_count(opt.step_count());
    Xoshiro256ss saved = rng;
    step(a, opt);
    rng = saved;
    step(b, resumed);
    EXPECT_EQ(a.values(), b.values());
  }
}

TEST(NnOptimizer, ClipGradNorm) {
  ParamBuffer<double> p;
  p.add("w", {2});
  p.finalize();
  p.grads().head(2) << 3.0, 4.0;  // the tensor is padded to the buffer's alignment
  EXPECT_NEAR(clip_grad_norm(p, 1.0), 5.0, kExactTol);
  EXPECT_NEAR(p.grads()(0), 0.6, kExactTol);
  EXPECT_NEAR(p.grads()(1), 0.8, kExactTol);
  EXPECT_NEAR(clip_grad_norm(p, 10.0), 1.0, kExactTol);  // below the limit: unchanged
  EXPECT_NEAR(p.grads()(1), 0.8, kExactTol);
}


}  // namespace
}  // namespace inbetween::nn
