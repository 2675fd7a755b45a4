// A small untrained model on a given profile for the studio's tests (no file, no data): another
// model's metadata, a zero-mean unit-std normalizer and a 32-wide network (seed 3).
#pragma once

#include <memory>

#include "core/io/model_file.hpp"

namespace inbetween::test {

inline std::shared_ptr<Model> small_model_on(const Model& like, const JointProfile& profile) {
  auto m = std::make_shared<Model>(like);
  m->info.profile = profile;
  const int d = profile.feature_dim();
  m->info.normalizer.mean = Eigen::RowVectorXf::Zero(d);
  m->info.normalizer.std = Eigen::RowVectorXf::Ones(d);
  nn::ArtnShape shape;
  shape.feature_dim = d;
  shape.hidden = 32, shape.encoder = 32, shape.dec1 = 16, shape.dec2 = 16;
  m->net = nn::Artn<float>(shape);
  m->net.init(3);
  return m;
}

}  // namespace inbetween::test
