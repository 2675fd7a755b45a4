// core/nn's parameter table (names, shapes, offsets, row-major views), the init contract, and the
// training batch (teacher-forcing masks, validation messages).
#include <gtest/gtest.h>

#include "tests/core/nn_test_support.hpp"

namespace inbetween::nn {
namespace {

using namespace inbetween::nn::test;

TEST(NnParams, TableNamesShapesOffsets) {
  const Artn<float> model(ArtnShape{});
  const auto& t = model.params().tensors();
  ASSERT_EQ(t.size(), 23u);
  EXPECT_EQ(t[0].name, "init.weight");
  EXPECT_EQ(t[0].shape, (std::vector<int64_t>{1024, 66}));
  const TensorInfo* w_ih = model.params().find("lstm.weight_ih");
  ASSERT_NE(w_ih, nullptr);
  EXPECT_EQ(w_ih->shape, (std::vector<int64_t>{2048, 1536}));
  EXPECT_EQ(model.params().find("d1.2.bias")->shape, (std::vector<int64_t>{66}));
  EXPECT_EQ(model.params().find("nope"), nullptr);
  size_t end = 0, numel = 0;
  std::set<std::string> names;
  for (const TensorInfo& info : t) {
    EXPECT_EQ(info.offset % ParamBuffer<float>::kAlignment, 0u) << info.name;
    EXPECT_GE(info.offset, end) << info.name;  // in order, no overlap
    end = info.offset + info.numel;
    numel += info.numel;
    names.insert(info.name);
  }
  EXPECT_EQ(names.size(), t.size());
  EXPECT_LE(end, model.params().size());
  // The paper's network (D = 66): 5,328,578 parameters, weights and biases of every layer.
  const size_t expected = 1024 * 67 + 3 * (512 * 67 + 512 * 513) + 2048 * 1536 + 2048 * 512 + 2048 +
                          256 * 513 + 128 * 257 + 66 * 129;
  EXPECT_EQ(numel, expected);
}

TEST(NnParams, MatrixViewIsRowMajor) {
  Artn<double> model(ArtnShape{2, 1, 1, 1, 1});
  set(model, "init.weight", {1, 2, 3, 4});  // (2H, D) = (2, 2)
  const auto W = std::as_const(model.params()).matrix(model.ids().init_w);
  EXPECT_EQ(W(0, 1), 2);
  EXPECT_EQ(W(1, 0), 3);
}

TEST(NnParams, InitFollowsTheContract) {
  const ArtnShape s{};
  Artn<float> a(s), b(s), c(s);
  a.init(123);
  b.init(123);
  c.init(124);
  EXPECT_EQ(a.params().values(), b.params().values());
  EXPECT_NE(a.params().values(), c.params().values());
  auto bound_of = [&](const char* name) {
    const TensorInfo* t = a.params().find(name);
    return a.params().values().segment(static_cast<Index>(t->offset), static_cast<Index>(t->numel)).cwiseAbs().maxCoeff();
  };
  // Kaiming sqrt(6 / fan_in), Xavier sqrt(6 / (fan_in + fan_out)), LSTM 1/sqrt(H); a uniform
  // draw of ≥ 30k values comes within 1% of its bound.
  const std::pair<const char*, double> bounds[] = {
      {"e1.0.weight", std::sqrt(6.0 / 66)},         {"e2.1.weight", std::sqrt(6.0 / 512)},
      {"d1.0.weight", std::sqrt(6.0 / 512)},        {"d1.1.weight", std::sqrt(6.0 / 256)},
      {"d1.2.weight", std::sqrt(6.0 / (128 + 66))}, {"init.weight", std::sqrt(6.0 / (66 + 1024))},
      {"lstm.weight_ih", 1.0 / std::sqrt(512.0)},   {"lstm.weight_hh", 1.0 / std::sqrt(512.0)}};
  for (const auto& [name, bound] : bounds) {
    EXPECT_LE(bound_of(name), bound) << name;
    EXPECT_GE(bound_of(name), 0.99 * bound) << name;
  }
  const auto bias = std::as_const(a.params()).vector(a.ids().lstm_b);
  EXPECT_EQ(bias.segment(512, 512), Vector<float>::Ones(512));
  EXPECT_LE(bias.head(512).cwiseAbs().maxCoeff(), 1.0 / std::sqrt(512.0));
  EXPECT_GT(bias.head(512).cwiseAbs().maxCoeff(), 0.0f);
  for (const char* zero : {"init.bias", "e1.0.bias", "e2.1.bias", "e3.1.bias", "d1.0.bias", "d1.2.bias"})
    EXPECT_EQ(bound_of(zero), 0.0f) << zero;
}

TEST(NnBatch, TeacherMaskRowsAndRate) {
  MaskMatrix mask(30, 2000);
  draw_teacher_mask(7, kTeacherForcingProbability, mask);
  EXPECT_EQ(mask.row(0).cast<int>().sum(), 0);
  EXPECT_EQ(mask.row(29).cast<int>().sum(), 0);
  const double rate = mask.middleRows(1, 28).cast<double>().mean();
  EXPECT_NEAR(rate, 0.2, 0.01);
  MaskMatrix again(30, 2000);
  draw_teacher_mask(7, kTeacherForcingProbability, again);
  EXPECT_EQ(mask, again);
}

TEST(NnBatch, ValidateNamesTheMember) {
  SequenceBatch<float> batch;
  batch.resize(66, 30, 4);
  EXPECT_TRUE(batch.validate(66).is_ok());
  EXPECT_NE(batch.validate(65).message().find("truth"), std::string::npos);
  batch.target.resize(66, 3);
  EXPECT_NE(batch.validate(66).message().find("target"), std::string::npos);
}


}  // namespace
}  // namespace inbetween::nn
