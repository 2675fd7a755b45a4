// declare_artn_parameters(): the docs/artn.md table in order, and the analytic multiply-add
// count that bench_train turns into GFLOP/s (see artn_params.hpp).
#include "core/nn/artn_params.hpp"

#include <cassert>

namespace inbetween::nn {

template <class Scalar>
ArtnTensorIds declare_artn_parameters(const ArtnShape& s, ParamBuffer<Scalar>& p) {
  assert(p.tensors().empty());
  const int64_t D = s.feature_dim, H = s.hidden, E = s.encoder;
  ArtnTensorIds id{};
  id.init_w = p.add("init.weight", {2 * H, D});
  id.init_b = p.add("init.bias", {2 * H});
  id.e1_0_w = p.add("e1.0.weight", {E, D});
  id.e1_0_b = p.add("e1.0.bias", {E});
  id.e1_1_w = p.add("e1.1.weight", {E, E});
  id.e1_1_b = p.add("e1.1.bias", {E});
  id.e2_0_w = p.add("e2.0.weight", {E, D});
  id.e2_0_b = p.add("e2.0.bias", {E});
  id.e2_1_w = p.add("e2.1.weight", {E, E});
  id.e2_1_b = p.add("e2.1.bias", {E});
  id.e3_0_w = p.add("e3.0.weight", {E, D});
  id.e3_0_b = p.add("e3.0.bias", {E});
  id.e3_1_w = p.add("e3.1.weight", {E, E});
  id.e3_1_b = p.add("e3.1.bias", {E});
  id.lstm_w_ih = p.add("lstm.weight_ih", {4 * H, 3 * E});
  id.lstm_w_hh = p.add("lstm.weight_hh", {4 * H, H});
  id.lstm_b = p.add("lstm.bias", {4 * H});
  id.d1_0_w = p.add("d1.0.weight", {s.dec1, H});
  id.d1_0_b = p.add("d1.0.bias", {s.dec1});
  id.d1_1_w = p.add("d1.1.weight", {s.dec2, s.dec1});
  id.d1_1_b = p.add("d1.1.bias", {s.dec2});
  id.d1_2_w = p.add("d1.2.weight", {D, s.dec2});
  id.d1_2_b = p.add("d1.2.bias", {D});
  if (s.tta > 0) id.lstm_tta = p.add("lstm.tta", {s.tta, 4 * H});
  p.finalize();
  return id;
}

double artn_forward_macs(const ArtnShape& s, int frames) {
  const double D = s.feature_dim, H = s.hidden, E = s.encoder;
  const double once = 2 * H * D             // init
                      + E * D + E * E       // E2
                      + 4 * H * E;          // W_ih[:, e2] · e2
  const double step = 2 * (E * D + E * E)   // E1, E3
                      + 4 * H * (2 * E + H) // W_ih[:, e1 | e3], W_hh
                      + s.dec1 * H + s.dec2 * s.dec1 + D * s.dec2;  // D1
  return once + (frames - 1) * step;
}

template ArtnTensorIds declare_artn_parameters<float>(const ArtnShape&, ParamBuffer<float>&);
template ArtnTensorIds declare_artn_parameters<double>(const ArtnShape&, ParamBuffer<double>&);

}  // namespace inbetween::nn
