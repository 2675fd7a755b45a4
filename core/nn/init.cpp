// init_artn_parameters(): one seeded uniform stream over the table, a bound per tensor by the
// rule of docs/artn.md "Initialisation" (see init.hpp).
#include "core/nn/init.hpp"

#include <cmath>

#include "core/random.hpp"

namespace inbetween::nn {

namespace {

enum class Rule { kKaiming, kXavier, kLstm, kZero };

Rule rule_for(const ArtnTensorIds& id, size_t i) {
  if (i == id.lstm_w_ih || i == id.lstm_w_hh || i == id.lstm_b) return Rule::kLstm;
  if (i == id.d1_2_w || i == id.init_w) return Rule::kXavier;
  if (i == id.e1_0_w || i == id.e1_1_w || i == id.e2_0_w || i == id.e2_1_w || i == id.e3_0_w ||
      i == id.e3_1_w || i == id.d1_0_w || i == id.d1_1_w)
    return Rule::kKaiming;
  return Rule::kZero;
}

}  // namespace

template <class Scalar>
void init_artn_parameters(const ArtnShape& shape, const ArtnTensorIds& ids,
                          ParamBuffer<Scalar>& params, uint64_t seed) {
  Xoshiro256ss rng(seed);
  params.values().setZero();
  const double lstm_bound = 1.0 / std::sqrt(static_cast<double>(shape.hidden));
  const auto& tensors = params.tensors();
  for (size_t i = 0; i < tensors.size(); ++i) {
    const TensorInfo& t = tensors[i];
    const double fan_in = t.shape.size() == 2 ? static_cast<double>(t.shape[1]) : 1.0;
    const double fan_out = static_cast<double>(t.shape[0]);
    double bound = 0.0;
    switch (rule_for(ids, i)) {
      case Rule::kKaiming: bound = std::sqrt(6.0 / fan_in); break;
      case Rule::kXavier: bound = std::sqrt(6.0 / (fan_in + fan_out)); break;
      case Rule::kLstm: bound = lstm_bound; break;
      case Rule::kZero: bound = 0.0; break;
    }
    Scalar* w = params.data() + t.offset;
    for (size_t k = 0; k < t.numel; ++k) w[k] = static_cast<Scalar>(rng.uniform(-bound, bound));
  }
  auto bias = params.vector(ids.lstm_b);
  bias.segment(shape.hidden, shape.hidden).setOnes();
}

template void init_artn_parameters<float>(const ArtnShape&, const ArtnTensorIds&,
                                          ParamBuffer<float>&, uint64_t);
template void init_artn_parameters<double>(const ArtnShape&, const ArtnTensorIds&,
                                           ParamBuffer<double>&, uint64_t);

}  // namespace inbetween::nn
