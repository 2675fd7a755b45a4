// ARTN forward, backward through time, and inference (see artn.hpp; equations in docs/artn.md).
// Layout: a layer's activations over the whole sequence are one (dim, (f−1)·B) matrix whose
// column block j = t−1 holds step t. The step loop multiplies prepared weights by block views
// (no copies, no allocation); the backward walks the steps in exact reverse order for the data
// gradients, then forms each weight gradient with ONE product over all steps (dW += Δ·Xᵀ).
#include "core/nn/artn.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cassert>
#include <omp.h>
#include <optional>
#include <type_traits>

#include "core/nn/activation.hpp"
#include "core/nn/init.hpp"
#include "core/nn/lstm.hpp"

namespace inbetween::nn {

template <class Scalar>
struct ArtnWorkspace<Scalar>::State {
  std::optional<MatmulBackend> forced_backend;
  const Scalar* snapshot_of = nullptr;  // params().data() of the model an inference snapshot copies

  // The per-step weight matrices (W (rows, depth) comments give the shape).
  WeightOperator<Scalar> w_e1_0;  // (E, D)
  WeightOperator<Scalar> w_e3_0;  // (E, D)
  WeightOperator<Scalar> w_e1_1;  // (E, E)
  WeightOperator<Scalar> w_e3_1;  // (E, E)
  WeightOperator<Scalar> w_gates; // (4H, 2E + H) = [W_ih[:, e1] | W_ih[:, e3] | W_hh]
  WeightOperator<Scalar> w_d1_0;  // (dec1, H)
  WeightOperator<Scalar> w_d1_1;  // (dec2, dec1)
  WeightOperator<Scalar> w_d1_2;  // (D, dec2)
  // The once-per-sequence layers.
  WeightOperator<Scalar> w_init;      // (2H, D)
  WeightOperator<Scalar> w_e2_0;      // (E, D)
  WeightOperator<Scalar> w_e2_1;      // (E, E)
  WeightOperator<Scalar> w_gates_e2;  // (4H, E) = W_ih[:, e2]
  OuterProductAccumulator<Scalar> outer;

  // --- Training sequence buffers, N = (f − 1)·B columns unless noted. ---
  Matrix<Scalar> x;          // (D, N) x_t fed at step t
  Matrix<Scalar> v;          // (D, N) x_t − c, the E3 input
  Matrix<Scalar> a_e1_0;     // (E, N) leaky_relu(e1.0 x)
  Matrix<Scalar> a_e3_0;     // (E, N) leaky_relu(e3.0 v)
  Matrix<Scalar> lstm_in;    // (2E + H, f·B) block j: [e1_t; e3_t; h_{t−1}], block f−1: h_{f−1} only
  Matrix<Scalar> gates;      // (4H, N) σ/tanh gate values [i f g o]
  Matrix<Scalar> cell;       // (H, f·B) block j = c_j: block 0 = c_0 (init), block t = c_t
  Matrix<Scalar> tanh_cell;  // (H, N) tanh(c_t)
  Matrix<Scalar> a_d1_0;     // (dec1, N)
  Matrix<Scalar> a_d1_1;     // (dec2, N)
  Matrix<Scalar> y;          // (D, N) î_{t+1}
  // Once per batch, (·, B).
  Matrix<Scalar> a_e2_0;     // (E, B)
  Matrix<Scalar> e2;         // (E, B)
  Matrix<Scalar> e2_gates;   // (4H, B) W_ih[:, e2] e2 + lstm.bias
  Matrix<Scalar> z_init;     // (2H, B) init(i_1)
  // Saved deltas of the backward (one weight-gradient product each at the end).
  Matrix<Scalar> d_gates;    // (4H, N)
  Matrix<Scalar> dz_e1_1, dz_e1_0, dz_e3_1, dz_e3_0;  // (E, N)
  Matrix<Scalar> dz_d1_0;    // (dec1, N)
  Matrix<Scalar> dz_d1_1;    // (dec2, N)
  Matrix<Scalar> dz_d1_2;    // (D, N) = ∂L/∂î_{t+1}
  // Per-step scratch, (·, B).
  Matrix<Scalar> dx;         // (D, B) ∂L/∂x_t
  Matrix<Scalar> dfeed;      // (D, B) ∂L/∂î_t through x_t (0 where teacher-forced)
  Matrix<Scalar> dh;         // (H, B)
  Matrix<Scalar> dcell;      // (H, B) carried back in time
  Matrix<Scalar> dlstm_in;   // (2E + H, B) [de1; de3; dh_{t−1}]
  Matrix<Scalar> da_e1_0, da_e3_0;  // (E, B)
  Matrix<Scalar> da_d1_0;    // (dec1, B)
  Matrix<Scalar> da_d1_1;    // (dec2, B)
  Matrix<Scalar> sum_d_gates;  // (4H, B) Σ_t ∂L/∂gates, for E2 and W_ih[:, e2]
  Matrix<Scalar> de2, da_e2_0;  // (E, B)
  Matrix<Scalar> dz_init;    // (2H, B)

  // --- Inference buffers, (·, B). ---
  Matrix<Scalar> g_v, g_a_e1_0, g_a_e3_0, g_gates, g_tanh_cell, g_a_d1_0, g_a_d1_1;
  Matrix<Scalar> g_lstm_in[2], g_cell[2];  // ping-pong: step t reads [(t−1)%2], writes [t%2]
  Matrix<Scalar> g_a_e2_0, g_e2, g_e2_gates, g_z_init;

  // Training always packs (its backward needs Wᵀ panels); inference packs for B ≥ kPackedMinBatch.
  MatmulBackend backend_for(Index batch, bool training) const {
    if (forced_backend) return *forced_backend;
    if constexpr (std::is_same_v<Scalar, float>)
      if (packed::available())
        return training || batch >= kPackedMinBatch ? MatmulBackend::kPacked : MatmulBackend::kRowMajor;
    return MatmulBackend::kEigen;
  }
};

namespace {

// Resizes only when the size changes (Eigen reallocates only when rows·cols changes).
template <class Scalar>
void ensure(Matrix<Scalar>& m, Index rows, Index cols) {
  if (m.rows() != rows || m.cols() != cols) m.resize(rows, cols);
}

template <class Scalar>
size_t bytes(const Matrix<Scalar>& m) {
  return static_cast<size_t>(m.size()) * sizeof(Scalar);
}

// Columns [b0, b0 + nb) of column block j (of width B) of m: one thread's sequences at step j.
template <class Scalar>
MatView<Scalar> cols(Matrix<Scalar>& m, Index j, Index B, Index b0, Index nb) {
  return MatView<Scalar>(m.data() + (j * B + b0) * m.rows(), m.rows(), nb,
                         Eigen::OuterStride<>(m.rows()));
}
template <class Scalar>
ConstMatView<Scalar> cols(const Matrix<Scalar>& m, Index j, Index B, Index b0, Index nb) {
  return ConstMatView<Scalar>(m.data() + (j * B + b0) * m.rows(), m.rows(), nb,
                              Eigen::OuterStride<>(m.rows()));
}

// Threads get whole sequences (columns) for the entire step loop, so the recurrence needs no
// synchronisation per step; each keeps at least this many columns (the packed kernel's tile).
constexpr Index kMinColumnsPerThread = 8;

// Runs work(b0, nb, slot) on a split of the B columns over the OpenMP threads (one slot each),
// or on all columns in the calling thread (slot 0) when B is small or we are already parallel.
template <class Work>
int split_columns(Index B, Work&& work) {
  const int n = omp_in_parallel() ? 1
                                  : static_cast<int>(std::max<Index>(
                                        1, std::min<Index>(omp_get_max_threads(), B / kMinColumnsPerThread)));
  if (n == 1) {
    work(Index(0), B, 0);
    return 1;
  }
#pragma omp parallel num_threads(n)
  {
    const int slot = omp_get_thread_num(), used = omp_get_num_threads();
    const Index b0 = B * slot / used, b1 = B * (slot + 1) / used;
    work(b0, b1 - b0, slot);
  }
  return n;
}

// Biases of the per-step layers.
template <class Scalar>
struct StepBiases {
  ConstVecView<Scalar> e1_0, e1_1, e3_0, e3_1, d1_0, d1_1, d1_2;
};

template <class Scalar>
StepBiases<Scalar> step_biases(const ParamBuffer<Scalar>& p, const ArtnTensorIds& id) {
  return {p.vector(id.e1_0_b), p.vector(id.e1_1_b), p.vector(id.e3_0_b), p.vector(id.e3_1_b),
          p.vector(id.d1_0_b), p.vector(id.d1_1_b), p.vector(id.d1_2_b)};
}

// Views of one step t (all (rows, B)).
template <class Scalar>
struct StepViews {
  ConstMatView<Scalar> x;          // (D, B) x_t
  ConstMatView<Scalar> target;     // (D, B) c
  ConstMatView<Scalar> e2_gates;   // (4H, B)
  MatView<Scalar> v;               // (D, B) x_t − c
  MatView<Scalar> a_e1_0, a_e3_0;  // (E, B)
  MatView<Scalar> lstm_in;         // (2E + H, B) [e1; e3; h_{t−1}]; e1, e3 written here
  MatView<Scalar> gates;           // (4H, B)
  ConstMatView<Scalar> cell_prev;  // (H, B) c_{t−1}
  MatView<Scalar> cell;            // (H, B) c_t
  MatView<Scalar> tanh_cell;       // (H, B)
  MatView<Scalar> h;               // (H, B) h_t
  MatView<Scalar> a_d1_0;          // (dec1, B)
  MatView<Scalar> a_d1_1;          // (dec2, B)
  MatView<Scalar> y;               // (D, B) î_{t+1}
  ConstMatView<Scalar> skip;       // (D, B) what D1's output is added to: x_t, or base_{t+1} (residual)
  const Scalar* tta = nullptr;     // (4H) the step's row of lstm.tta, added to every column's gates; null: none
};

// The step's row of lstm.tta (artn_params.hpp tta_column), or null without a table.
template <class Scalar>
const Scalar* tta_row(const ArtnShape& s, const ParamBuffer<Scalar>& p, const ArtnTensorIds& id, Index frames, Index t) {
  if (s.tta == 0) return nullptr;
  return p.data() + p.tensors()[id.lstm_tta].offset +
         static_cast<Index>(tta_column(static_cast<int>(frames), static_cast<int>(t), s.tta)) * 4 * s.hidden;
}

template <class Scalar>
using State = typename ArtnWorkspace<Scalar>::State;

// Points the weight operators at the parameters.
template <class Scalar, class St>
void set_weights(const ArtnShape& s, const ParamBuffer<Scalar>& p, const ArtnTensorIds& id, St& st) {
  const Index D = s.feature_dim, H = s.hidden, E = s.encoder;
  auto at = [&](size_t i) { return p.data() + p.tensors()[i].offset; };
  using Part = typename WeightOperator<Scalar>::Part;
  st.w_e1_0.set(E, {Part{at(id.e1_0_w), D, D}});
  st.w_e3_0.set(E, {Part{at(id.e3_0_w), D, D}});
  st.w_e1_1.set(E, {Part{at(id.e1_1_w), E, E}});
  st.w_e3_1.set(E, {Part{at(id.e3_1_w), E, E}});
  st.w_gates.set(4 * H, {Part{at(id.lstm_w_ih), E, 3 * E}, Part{at(id.lstm_w_ih) + 2 * E, E, 3 * E},
                         Part{at(id.lstm_w_hh), H, H}});
  st.w_d1_0.set(s.dec1, {Part{at(id.d1_0_w), H, H}});
  st.w_d1_1.set(s.dec2, {Part{at(id.d1_1_w), s.dec1, s.dec1}});
  st.w_d1_2.set(D, {Part{at(id.d1_2_w), s.dec2, s.dec2}});
  st.w_init.set(2 * H, {Part{at(id.init_w), D, D}});
  st.w_e2_0.set(E, {Part{at(id.e2_0_w), D, D}});
  st.w_e2_1.set(E, {Part{at(id.e2_1_w), E, E}});
  st.w_gates_e2.set(4 * H, {Part{at(id.lstm_w_ih) + E, E, 3 * E}});
}

// The per-step operators (what an inference snapshot copies) and the once-per-sequence ones.
template <class Scalar, class St>
std::array<WeightOperator<Scalar>*, 8> step_operators(St& st) {
  return {&st.w_e1_0, &st.w_e3_0, &st.w_e1_1, &st.w_e3_1, &st.w_gates, &st.w_d1_0, &st.w_d1_1, &st.w_d1_2};
}
template <class Scalar, class St>
std::array<WeightOperator<Scalar>*, 4> sequence_operators(St& st) {
  return {&st.w_init, &st.w_e2_0, &st.w_e2_1, &st.w_gates_e2};
}

// Points the weight operators at the parameters and prepares them for `backend` (kPacked
// copies W, and Wᵀ when the backward will run; use_snapshot lets kRowMajor read the snapshot).
template <class Scalar, class St>
void prepare_weights(const ArtnShape& s, const ParamBuffer<Scalar>& p, const ArtnTensorIds& id,
                     MatmulBackend backend, bool transposed, St& st, bool use_snapshot = false) {
  set_weights(s, p, id, st);
  for (WeightOperator<Scalar>* w : step_operators<Scalar>(st)) w->prepare(backend, transposed, use_snapshot);
  // Only W_ih[:, e2] and e2.1 have a data gradient to pass on (init and e2.0 read data).
  st.w_init.prepare(backend, false);
  st.w_e2_0.prepare(backend, false);
  st.w_e2_1.prepare(backend, transposed);
  st.w_gates_e2.prepare(backend, transposed);
}

// The once-per-sequence layers: E2 on c and init on i_1 (docs/artn.md "Forward").
// target, first (D, B); writes a_e2_0, e2 (E, B), e2_gates (4H, B) = W_ih[:, e2] e2 + b,
// z_init (2H, B), h0 = tanh(z[0:H]) and cell0 = z[H:2H] (H, B).
template <class Scalar, class St>
void sequence_prologue(const ParamBuffer<Scalar>& p, const ArtnTensorIds& id, const St& st,
                       ConstMatView<Scalar> target, ConstMatView<Scalar> first,
                       MatView<Scalar> a_e2_0, MatView<Scalar> e2, MatView<Scalar> e2_gates,
                       MatView<Scalar> z_init, MatView<Scalar> h0, MatView<Scalar> cell0) {
  const Index H = h0.rows();
  st.w_e2_0.apply(a_e2_0, target, false);
  bias_leaky_relu_forward(a_e2_0, p.vector(id.e2_0_b));
  st.w_e2_1.apply(e2, as_const(a_e2_0), false);
  bias_leaky_relu_forward(e2, p.vector(id.e2_1_b));
  st.w_gates_e2.apply(e2_gates, as_const(e2), false);
  e2_gates.colwise() += p.vector(id.lstm_b);
  st.w_init.apply(z_init, first, false);
  z_init.colwise() += p.vector(id.init_b);
  tanh_forward<Scalar>(h0, sub(as_const(z_init), 0, H, 0, z_init.cols()));
  cell0 = z_init.middleRows(H, H);
}

// One step of docs/artn.md "Forward" (t ≥ 1), on column blocks.
template <class Scalar, class St>
void step_forward(const St& st, const StepBiases<Scalar>& b, StepViews<Scalar>& s) {
  const Index E = s.a_e1_0.rows(), B = s.x.cols();
  s.v = s.x - s.target;
  st.w_e1_0.apply(s.a_e1_0, s.x, false);
  bias_leaky_relu_forward(s.a_e1_0, b.e1_0);
  st.w_e3_0.apply(s.a_e3_0, as_const(s.v), false);
  bias_leaky_relu_forward(s.a_e3_0, b.e3_0);
  MatView<Scalar> e1 = sub(s.lstm_in, 0, E, 0, B);
  MatView<Scalar> e3 = sub(s.lstm_in, E, E, 0, B);
  st.w_e1_1.apply(e1, as_const(s.a_e1_0), false);
  bias_leaky_relu_forward(e1, b.e1_1);
  st.w_e3_1.apply(e3, as_const(s.a_e3_0), false);
  bias_leaky_relu_forward(e3, b.e3_1);
  st.w_gates.apply(s.gates, as_const(s.lstm_in), false);
  s.gates += s.e2_gates;
  if (s.tta) s.gates.colwise() += Eigen::Map<const Vector<Scalar>>(s.tta, s.gates.rows());
  lstm_cell_forward(s.gates, s.cell_prev, s.cell, s.tanh_cell, s.h);
  st.w_d1_0.apply(s.a_d1_0, as_const(s.h), false);
  bias_leaky_relu_forward(s.a_d1_0, b.d1_0);
  st.w_d1_1.apply(s.a_d1_1, as_const(s.a_d1_0), false);
  bias_leaky_relu_forward(s.a_d1_1, b.d1_1);
  st.w_d1_2.apply(s.y, as_const(s.a_d1_1), false);
  s.y.colwise() += b.d1_2;
  s.y += s.skip;
}

// The loss of one step's predictions y against truth (both (D, B)), summed over the columns
// (docs/artn.md "Loss"); divided by loss_count() it is the batch's loss. Plain loops in double:
// the training step allocates nothing.
template <class Scalar>
double step_loss_sum(const SequenceBatch<Scalar>& batch, ConstMatView<Scalar> y, ConstMatView<Scalar> truth) {
  const bool weighted = batch.loss_weight.size() != 0;
  double total = 0;
  for (Index b = 0; b < y.cols(); ++b) {
    double sum = 0;
    for (Index d = 0; d < y.rows(); ++d) {
      const double e = static_cast<double>(y(d, b)) - static_cast<double>(truth(d, b));
      sum += (weighted ? static_cast<double>(batch.loss_weight(d)) : 1.0) * e * e;
    }
    total += batch.loss == LossKind::kSquared ? sum : std::sqrt(sum + kFrameNormEpsilon);
  }
  return total;
}

// How many terms the loss averages: (f − 1)·B·D for kSquared, (f − 1)·B for kFrameNorm.
template <class Scalar>
double loss_count(const SequenceBatch<Scalar>& batch, Index D) {
  const double terms = static_cast<double>(batch.frames - 1) * batch.batch;
  return batch.loss == LossKind::kSquared ? terms * D : terms;
}

// ∂L/∂y of one step (D, nb) into out: kSquared 2 w_d e_d / count; kFrameNorm
// w_d e_d / (sqrt(Σ w e² + ε) · count).
template <class Scalar>
void step_loss_gradient(const SequenceBatch<Scalar>& batch, Index D, ConstMatView<Scalar> y,
                        ConstMatView<Scalar> truth, MatView<Scalar> out) {
  const Scalar inv_count = Scalar(1.0 / loss_count(batch, D));
  const bool weighted = batch.loss_weight.size() != 0;
  out = y - truth;
  if (batch.loss == LossKind::kSquared) {
    if (weighted) out.array().colwise() *= batch.loss_weight.array();
    out *= Scalar(2) * inv_count;
    return;
  }
  for (Index b = 0; b < out.cols(); ++b) {
    double sum = 0;
    for (Index d = 0; d < D; ++d) {
      const double e = out(d, b);
      sum += (weighted ? static_cast<double>(batch.loss_weight(d)) : 1.0) * e * e;
    }
    const Scalar scale = static_cast<Scalar>(1.0 / std::sqrt(sum + kFrameNormEpsilon)) * inv_count;
    if (weighted)
      out.col(b).array() *= batch.loss_weight.array() * scale;
    else
      out.col(b) *= scale;
  }
}

// Sizes the training buffers for (shape, f, B).
template <class Scalar, class St>
void ensure_training_buffers(const ArtnShape& s, Index f, Index B, St& st) {
  const Index D = s.feature_dim, H = s.hidden, E = s.encoder, N = (f - 1) * B;
  ensure(st.x, D, N);
  ensure(st.v, D, N);
  ensure(st.a_e1_0, E, N);
  ensure(st.a_e3_0, E, N);
  ensure(st.lstm_in, 2 * E + H, f * B);
  ensure(st.gates, 4 * H, N);
  ensure(st.cell, H, f * B);
  ensure(st.tanh_cell, H, N);
  ensure(st.a_d1_0, s.dec1, N);
  ensure(st.a_d1_1, s.dec2, N);
  ensure(st.y, D, N);
  ensure(st.a_e2_0, E, B);
  ensure(st.e2, E, B);
  ensure(st.e2_gates, 4 * H, B);
  ensure(st.z_init, 2 * H, B);
}

template <class Scalar, class St>
void ensure_backward_buffers(const ArtnShape& s, Index f, Index B, St& st) {
  const Index D = s.feature_dim, H = s.hidden, E = s.encoder, N = (f - 1) * B;
  ensure(st.d_gates, 4 * H, N);
  for (Matrix<Scalar>* m : {&st.dz_e1_1, &st.dz_e1_0, &st.dz_e3_1, &st.dz_e3_0}) ensure(*m, E, N);
  ensure(st.dz_d1_0, s.dec1, N);
  ensure(st.dz_d1_1, s.dec2, N);
  ensure(st.dz_d1_2, D, N);
  ensure(st.dx, D, B);
  ensure(st.dfeed, D, B);
  ensure(st.dh, H, B);
  ensure(st.dcell, H, B);
  ensure(st.dlstm_in, 2 * E + H, B);
  for (Matrix<Scalar>* m : {&st.da_e1_0, &st.da_e3_0, &st.de2, &st.da_e2_0}) ensure(*m, E, B);
  ensure(st.da_d1_0, s.dec1, B);
  ensure(st.da_d1_1, s.dec2, B);
  ensure(st.sum_d_gates, 4 * H, B);
  ensure(st.dz_init, 2 * H, B);
}

// Training/validation forward of sequences [b0, b0 + nb); fills their columns of the sequence
// buffers and returns their loss sum over t = 2 … f (step_loss_sum, in double).
template <class Scalar, class St>
double forward_columns(const ArtnShape& s, const ParamBuffer<Scalar>& p, const ArtnTensorIds& id,
                       const SequenceBatch<Scalar>& batch, Feedback feedback, St& st, Index b0,
                       Index nb) {
  const Index B = batch.batch, f = batch.frames, H = s.hidden, E = s.encoder;
  const ConstMatView<Scalar> target = cols(batch.target, 0, B, b0, nb);
  const ConstMatView<Scalar> e2_gates = cols(std::as_const(st.e2_gates), 0, B, b0, nb);
  sequence_prologue<Scalar>(p, id, st, target, cols(batch.truth, 0, B, b0, nb),
                            cols(st.a_e2_0, 0, B, b0, nb), cols(st.e2, 0, B, b0, nb),
                            cols(st.e2_gates, 0, B, b0, nb), cols(st.z_init, 0, B, b0, nb),
                            sub(cols(st.lstm_in, 0, B, b0, nb), 2 * E, H, 0, nb),
                            cols(st.cell, 0, B, b0, nb));
  const StepBiases<Scalar> biases = step_biases(p, id);
  double sum_loss = 0.0;
  for (Index t = 1; t < f; ++t) {
    const Index j = t - 1;
    MatView<Scalar> x = cols(st.x, j, B, b0, nb);
    if (t == 1) {
      x = cols(batch.truth, 0, B, b0, nb);
    } else {
      for (Index b = b0; b < b0 + nb; ++b) {
        const bool teacher = feedback == Feedback::kTeacherMask && batch.teacher_mask(t - 1, b) != 0;
        if (teacher)
          x.col(b - b0) = batch.truth.col((t - 1) * B + b);
        else
          x.col(b - b0) = st.y.col((j - 1) * B + b);
      }
    }
    StepViews<Scalar> sv{as_const(x),
                         target,
                         e2_gates,
                         cols(st.v, j, B, b0, nb),
                         cols(st.a_e1_0, j, B, b0, nb),
                         cols(st.a_e3_0, j, B, b0, nb),
                         cols(st.lstm_in, j, B, b0, nb),
                         cols(st.gates, j, B, b0, nb),
                         cols(std::as_const(st.cell), j, B, b0, nb),
                         cols(st.cell, j + 1, B, b0, nb),
                         cols(st.tanh_cell, j, B, b0, nb),
                         sub(cols(st.lstm_in, j + 1, B, b0, nb), 2 * E, H, 0, nb),
                         cols(st.a_d1_0, j, B, b0, nb),
                         cols(st.a_d1_1, j, B, b0, nb),
                         cols(st.y, j, B, b0, nb),
                         batch.residual ? cols(batch.base, t, B, b0, nb) : as_const(x),
                         tta_row(s, p, id, f, t)};
    step_forward(st, biases, sv);
    sum_loss += step_loss_sum(batch, as_const(sv.y), cols(batch.truth, t, B, b0, nb));
  }
  return sum_loss;
}

// Forward of the whole batch, sequences split over the threads; returns the loss.
template <class Scalar, class St>
Scalar sequence_forward(const ArtnShape& s, const ParamBuffer<Scalar>& p, const ArtnTensorIds& id,
                        const SequenceBatch<Scalar>& batch, Feedback feedback, St& st) {
  std::array<double, 256> partial{};
  const int n = split_columns(batch.batch, [&](Index b0, Index nb, int slot) {
    partial[static_cast<size_t>(slot)] = forward_columns(s, p, id, batch, feedback, st, b0, nb);
  });
  double sum_loss = 0.0;
  for (int k = 0; k < n; ++k) sum_loss += partial[static_cast<size_t>(k)];
  return static_cast<Scalar>(sum_loss / loss_count(batch, s.feature_dim));
}

// Backward through time of sequences [b0, b0 + nb): the data gradients, steps in exact reverse
// order, into their columns of the saved deltas (d_gates, dz_*), of dlstm_in's h rows (∂L/∂h_0),
// dcell (∂L/∂c_0) and sum_d_gates (Σ_t ∂L/∂gates). Writes no parameter gradient.
template <class Scalar, class St>
void backward_columns(const ArtnShape& s, const SequenceBatch<Scalar>& batch, St& st, Index b0,
                      Index nb) {
  const Index B = batch.batch, f = batch.frames, D = s.feature_dim, H = s.hidden, E = s.encoder;
  MatView<Scalar> dx = cols(st.dx, 0, B, b0, nb), dfeed = cols(st.dfeed, 0, B, b0, nb);
  MatView<Scalar> dh = cols(st.dh, 0, B, b0, nb), dcell = cols(st.dcell, 0, B, b0, nb);
  MatView<Scalar> dlstm_in = cols(st.dlstm_in, 0, B, b0, nb);
  MatView<Scalar> da_e1_0 = cols(st.da_e1_0, 0, B, b0, nb), da_e3_0 = cols(st.da_e3_0, 0, B, b0, nb);
  MatView<Scalar> da_d1_0 = cols(st.da_d1_0, 0, B, b0, nb), da_d1_1 = cols(st.da_d1_1, 0, B, b0, nb);
  MatView<Scalar> sum_d_gates = cols(st.sum_d_gates, 0, B, b0, nb);
  dfeed.setZero();
  dcell.setZero();
  sum_d_gates.setZero();
  for (Index t = f - 1; t >= 1; --t) {
    const Index j = t - 1;
    // D1 and the skip: î_{t+1} = x_t + D1(h_t), or base_{t+1} + D1(h_t) (a constant) when residual.
    MatView<Scalar> dz_d1_2 = cols(st.dz_d1_2, j, B, b0, nb);  // ∂L/∂î_{t+1}
    step_loss_gradient(batch, D, cols(std::as_const(st.y), j, B, b0, nb), cols(batch.truth, t, B, b0, nb), dz_d1_2);
    dz_d1_2 += dfeed;
    if (batch.residual)
      dx.setZero();
    else
      dx = dz_d1_2;
    MatView<Scalar> dz_d1_1 = cols(st.dz_d1_1, j, B, b0, nb);
    MatView<Scalar> dz_d1_0 = cols(st.dz_d1_0, j, B, b0, nb);
    st.w_d1_2.apply_transposed(da_d1_1, as_const(dz_d1_2), false);
    leaky_relu_backward(dz_d1_1, as_const(da_d1_1), cols(std::as_const(st.a_d1_1), j, B, b0, nb));
    st.w_d1_1.apply_transposed(da_d1_0, as_const(dz_d1_1), false);
    leaky_relu_backward(dz_d1_0, as_const(da_d1_0), cols(std::as_const(st.a_d1_0), j, B, b0, nb));
    st.w_d1_0.apply_transposed(dh, as_const(dz_d1_0), false);
    if (t < f - 1) dh += dlstm_in.middleRows(2 * E, H);  // ∂L/∂h_t from step t+1
    // LSTM cell; dcell carries ∂L/∂c_t in and ∂L/∂c_{t−1} out.
    MatView<Scalar> d_gates = cols(st.d_gates, j, B, b0, nb);
    lstm_cell_backward(d_gates, dcell, dcell, as_const(dh), cols(std::as_const(st.gates), j, B, b0, nb),
                       cols(std::as_const(st.cell), j, B, b0, nb),
                       cols(std::as_const(st.tanh_cell), j, B, b0, nb));
    sum_d_gates += d_gates;
    st.w_gates.apply_transposed(dlstm_in, as_const(d_gates), false);
    // E1 and E3.
    const ConstMatView<Scalar> lstm_in_j = cols(std::as_const(st.lstm_in), j, B, b0, nb);
    MatView<Scalar> dz_e1_1 = cols(st.dz_e1_1, j, B, b0, nb);
    MatView<Scalar> dz_e3_1 = cols(st.dz_e3_1, j, B, b0, nb);
    MatView<Scalar> dz_e1_0 = cols(st.dz_e1_0, j, B, b0, nb);
    MatView<Scalar> dz_e3_0 = cols(st.dz_e3_0, j, B, b0, nb);
    leaky_relu_backward(dz_e1_1, sub(as_const(dlstm_in), 0, E, 0, nb), sub(lstm_in_j, 0, E, 0, nb));
    leaky_relu_backward(dz_e3_1, sub(as_const(dlstm_in), E, E, 0, nb), sub(lstm_in_j, E, E, 0, nb));
    st.w_e1_1.apply_transposed(da_e1_0, as_const(dz_e1_1), false);
    leaky_relu_backward(dz_e1_0, as_const(da_e1_0), cols(std::as_const(st.a_e1_0), j, B, b0, nb));
    st.w_e3_1.apply_transposed(da_e3_0, as_const(dz_e3_1), false);
    leaky_relu_backward(dz_e3_0, as_const(da_e3_0), cols(std::as_const(st.a_e3_0), j, B, b0, nb));
    if (t >= 2) {
      // x_t = î_t where not teacher-forced: its gradient joins ∂L/∂î_t at step t−1.
      st.w_e1_0.apply_transposed(dx, as_const(dz_e1_0), true);
      st.w_e3_0.apply_transposed(dx, as_const(dz_e3_0), true);  // v_t = x_t − c
      for (Index b = b0; b < b0 + nb; ++b) {
        if (batch.teacher_mask(t - 1, b) != 0)
          dfeed.col(b - b0).setZero();
        else
          dfeed.col(b - b0) = dx.col(b - b0);
      }
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// ArtnWorkspace

template <class Scalar>
ArtnWorkspace<Scalar>::ArtnWorkspace() : state_(std::make_unique<State>()) {}
template <class Scalar>
ArtnWorkspace<Scalar>::~ArtnWorkspace() = default;
template <class Scalar>
ArtnWorkspace<Scalar>::ArtnWorkspace(ArtnWorkspace&&) noexcept = default;
template <class Scalar>
ArtnWorkspace<Scalar>& ArtnWorkspace<Scalar>::operator=(ArtnWorkspace&&) noexcept = default;

template <class Scalar>
void ArtnWorkspace<Scalar>::set_backend(MatmulBackend backend) {
  state_->forced_backend = backend;
}

template <class Scalar>
void ArtnWorkspace<Scalar>::set_auto_backend() {
  state_->forced_backend.reset();
}

template <class Scalar>
void ArtnWorkspace<Scalar>::snapshot_inference_weights(const Artn<Scalar>& model,
                                                       InferencePrecision precision) {
  State& st = *state_;
  set_weights(model.shape(), model.params(), model.ids(), st);
  for (WeightOperator<Scalar>* w : step_operators<Scalar>(st)) w->snapshot(precision == InferencePrecision::kHalf);
  st.snapshot_of = model.params().data();
}

template <class Scalar>
void ArtnWorkspace<Scalar>::clear_inference_snapshot() {
  for (WeightOperator<Scalar>* w : step_operators<Scalar>(*state_)) w->drop_snapshot();
  state_->snapshot_of = nullptr;
}

template <class Scalar>
size_t ArtnWorkspace<Scalar>::allocated_bytes() const {
  const State& st = *state_;
  size_t total = 0;
  for (const Matrix<Scalar>* m :
       {&st.x, &st.v, &st.a_e1_0, &st.a_e3_0, &st.lstm_in, &st.gates, &st.cell, &st.tanh_cell,
        &st.a_d1_0, &st.a_d1_1, &st.y, &st.a_e2_0, &st.e2, &st.e2_gates, &st.z_init, &st.d_gates,
        &st.dz_e1_1, &st.dz_e1_0, &st.dz_e3_1, &st.dz_e3_0, &st.dz_d1_0, &st.dz_d1_1,
        &st.dz_d1_2, &st.dx, &st.dfeed, &st.dh, &st.dcell, &st.dlstm_in, &st.da_e1_0,
        &st.da_e3_0, &st.da_d1_0, &st.da_d1_1, &st.sum_d_gates, &st.de2, &st.da_e2_0,
        &st.dz_init, &st.g_v, &st.g_a_e1_0, &st.g_a_e3_0, &st.g_gates, &st.g_tanh_cell,
        &st.g_a_d1_0, &st.g_a_d1_1, &st.g_lstm_in[0], &st.g_lstm_in[1], &st.g_cell[0],
        &st.g_cell[1], &st.g_a_e2_0, &st.g_e2, &st.g_e2_gates, &st.g_z_init})
    total += bytes(*m);
  for (const WeightOperator<Scalar>* w : {&st.w_e1_0, &st.w_e3_0, &st.w_e1_1, &st.w_e3_1,
                                          &st.w_gates, &st.w_d1_0, &st.w_d1_1, &st.w_d1_2,
                                          &st.w_init, &st.w_e2_0, &st.w_e2_1, &st.w_gates_e2})
    total += w->packed_bytes();
  return total + st.outer.packed_bytes();
}

// ---------------------------------------------------------------------------------------------
// Artn

template <class Scalar>
Artn<Scalar>::Artn(const ArtnShape& shape)
    : shape_(shape), ids_(declare_artn_parameters(shape, params_)) {}

template <class Scalar>
void Artn<Scalar>::init(uint64_t seed) {
  init_artn_parameters(shape_, ids_, params_, seed);
}

template <class Scalar>
Scalar Artn<Scalar>::loss_only(const SequenceBatch<Scalar>& batch, Feedback feedback,
                               ArtnWorkspace<Scalar>& ws) const {
  assert(batch.validate(shape_.feature_dim).is_ok());
  auto& st = *ws.state_;
  ensure_training_buffers<Scalar>(shape_, batch.frames, batch.batch, st);
  prepare_weights(shape_, params_, ids_, st.backend_for(batch.batch, false), false, st);
  return sequence_forward(shape_, params_, ids_, batch, feedback, st);
}

template <class Scalar>
Scalar Artn<Scalar>::forward_backward(const SequenceBatch<Scalar>& batch,
                                      ArtnWorkspace<Scalar>& ws) {
  assert(batch.validate(shape_.feature_dim).is_ok());
  auto& st = *ws.state_;
  const ArtnShape& s = shape_;
  const ArtnTensorIds& id = ids_;
  ParamBuffer<Scalar>& p = params_;
  const Index B = batch.batch, f = batch.frames, D = s.feature_dim, H = s.hidden, E = s.encoder;
  const Index N = (f - 1) * B;
  const MatmulBackend backend = st.backend_for(B, true);
  ensure_training_buffers<Scalar>(s, f, B, st);
  ensure_backward_buffers<Scalar>(s, f, B, st);
  prepare_weights(s, std::as_const(p), id, backend, true, st);
  // ---- Forward, then backward through time: sequences split over the threads. ----
  std::array<double, 256> partial{};
  const int n_split = split_columns(B, [&](Index b0, Index nb, int slot) {
    partial[static_cast<size_t>(slot)] =
        forward_columns(s, std::as_const(p), id, batch, Feedback::kTeacherMask, st, b0, nb);
    backward_columns(s, batch, st, b0, nb);
  });
  double sum_loss = 0.0;
  for (int k = 0; k < n_split; ++k) sum_loss += partial[static_cast<size_t>(k)];
  const Scalar loss = static_cast<Scalar>(sum_loss / loss_count(batch, D));
  const MatView<Scalar> dlstm_in = view(st.dlstm_in), dcell = view(st.dcell);

  // ---- Once-per-sequence layers: init (h_0, c_0) and E2 (reverse order of the prologue). ----
  auto grad_at = [&](size_t i) { return p.grad_data() + p.tensors()[i].offset; };
  OuterProductAccumulator<Scalar>& outer = st.outer;
  MatView<Scalar> dz_init = view(st.dz_init);
  tanh_backward<Scalar>(sub(dz_init, 0, H, 0, B), sub(as_const(dlstm_in), 2 * E, H, 0, B),
                        sub(as_const(view(st.lstm_in)), 2 * E, H, 0, B));
  dz_init.middleRows(H, H) = dcell;
  outer.set_delta(as_const(dz_init), backend);
  outer.accumulate(grad_at(id.init_w), D, step_block(batch.truth, 0, B));
  p.grad_vector(id.init_b) += dz_init.rowwise().sum();
  const ConstMatView<Scalar> sum_d_gates = view(std::as_const(st.sum_d_gates));
  MatView<Scalar> de2 = view(st.de2), da_e2_0 = view(st.da_e2_0);
  st.w_gates_e2.apply_transposed(de2, sum_d_gates, false);
  outer.set_delta(sum_d_gates, backend);
  outer.accumulate(grad_at(id.lstm_w_ih) + E, 3 * E, view(std::as_const(st.e2)));
  p.grad_vector(id.lstm_b) += sum_d_gates.rowwise().sum();
  leaky_relu_backward<Scalar>(de2, as_const(de2), view(std::as_const(st.e2)));
  outer.set_delta(as_const(de2), backend);
  outer.accumulate(grad_at(id.e2_1_w), E, view(std::as_const(st.a_e2_0)));
  p.grad_vector(id.e2_1_b) += de2.rowwise().sum();
  st.w_e2_1.apply_transposed(da_e2_0, as_const(de2), false);
  leaky_relu_backward<Scalar>(da_e2_0, as_const(da_e2_0), view(std::as_const(st.a_e2_0)));
  outer.set_delta(as_const(da_e2_0), backend);
  outer.accumulate(grad_at(id.e2_0_w), D, view(batch.target));
  p.grad_vector(id.e2_0_b) += da_e2_0.rowwise().sum();

  // ---- Weight gradients: one product over all steps per matrix, bias = row sums. ----
  const ConstMatView<Scalar> lstm_in_all = view(std::as_const(st.lstm_in));
  const ConstMatView<Scalar> e1_all = sub(lstm_in_all, 0, E, 0, N);
  const ConstMatView<Scalar> e3_all = sub(lstm_in_all, E, E, 0, N);
  const ConstMatView<Scalar> h_prev_all = sub(lstm_in_all, 2 * E, H, 0, N);  // h_0 … h_{f−2}
  const ConstMatView<Scalar> h_all = sub(lstm_in_all, 2 * E, H, B, N);       // h_1 … h_{f−1}
  outer.set_delta(view(std::as_const(st.d_gates)), backend);
  outer.accumulate(grad_at(id.lstm_w_ih), 3 * E, e1_all);
  outer.accumulate(grad_at(id.lstm_w_ih) + 2 * E, 3 * E, e3_all);
  outer.accumulate(grad_at(id.lstm_w_hh), H, h_prev_all);
  if (s.tta > 0) {
    // lstm.tta: each step's gate deltas, summed over the batch, into the row it read (forward: the
    // row broadcast over the B columns of step t = j + 1).
    const ConstMatView<Scalar> d_gates_all = view(std::as_const(st.d_gates));
    for (Index j = 0; j + 1 < f; ++j) {
      Eigen::Map<Vector<Scalar>> row(grad_at(id.lstm_tta) + static_cast<Index>(tta_column(static_cast<int>(f), static_cast<int>(j + 1), s.tta)) * 4 * H, 4 * H);
      row += d_gates_all.middleCols(j * B, B).rowwise().sum().transpose();
    }
  }
  struct Layer {
    const Matrix<Scalar>* delta;
    ConstMatView<Scalar> input;
    size_t w, b;
  };
  const Layer layers[] = {
      {&st.dz_e1_1, view(std::as_const(st.a_e1_0)), id.e1_1_w, id.e1_1_b},
      {&st.dz_e1_0, view(std::as_const(st.x)), id.e1_0_w, id.e1_0_b},
      {&st.dz_e3_1, view(std::as_const(st.a_e3_0)), id.e3_1_w, id.e3_1_b},
      {&st.dz_e3_0, view(std::as_const(st.v)), id.e3_0_w, id.e3_0_b},
      {&st.dz_d1_0, h_all, id.d1_0_w, id.d1_0_b},
      {&st.dz_d1_1, view(std::as_const(st.a_d1_0)), id.d1_1_w, id.d1_1_b},
      {&st.dz_d1_2, view(std::as_const(st.a_d1_1)), id.d1_2_w, id.d1_2_b},
  };
  for (const Layer& layer : layers) {
    outer.set_delta(view(*layer.delta), backend);
    outer.accumulate(grad_at(layer.w), layer.input.rows(), layer.input);
    p.grad_vector(layer.b) += layer.delta->rowwise().sum();
  }
  return loss;
}

template <class Scalar>
void Artn<Scalar>::generate(const ConstMatrixRef& first, const ConstMatrixRef& target, int frames,
                            ArtnWorkspace<Scalar>& ws, MatrixRef out) const {
  generate(first, target, Matrix<Scalar>(), frames, ws, out);
}

template <class Scalar>
void Artn<Scalar>::generate(const ConstMatrixRef& first, const ConstMatrixRef& target, const ConstMatrixRef& base,
                            int frames, ArtnWorkspace<Scalar>& ws, MatrixRef out) const {
  const ArtnShape& s = shape_;
  const Index B = first.cols(), D = s.feature_dim, H = s.hidden, E = s.encoder;
  assert(frames >= 2 && first.rows() == D && target.rows() == D && target.cols() == B);
  assert(out.rows() == D && out.cols() == frames * B);
  const bool residual = base.size() != 0;
  assert(!residual || (base.rows() == D && base.cols() == frames * B));
  auto& st = *ws.state_;
  assert(st.snapshot_of == nullptr || st.snapshot_of == params_.data());
  prepare_weights(s, params_, ids_, st.backend_for(B, false), false, st, st.snapshot_of != nullptr);
  ensure(st.g_v, D, B);
  ensure(st.g_a_e1_0, E, B);
  ensure(st.g_a_e3_0, E, B);
  ensure(st.g_gates, 4 * H, B);
  ensure(st.g_tanh_cell, H, B);
  ensure(st.g_a_d1_0, s.dec1, B);
  ensure(st.g_a_d1_1, s.dec2, B);
  for (int k = 0; k < 2; ++k) {
    ensure(st.g_lstm_in[k], 2 * E + H, B);
    ensure(st.g_cell[k], H, B);
  }
  ensure(st.g_a_e2_0, E, B);
  ensure(st.g_e2, E, B);
  ensure(st.g_e2_gates, 4 * H, B);
  ensure(st.g_z_init, 2 * H, B);

  const ConstMatView<Scalar> c(target.data(), D, B, Eigen::OuterStride<>(target.outerStride()));
  const ConstMatView<Scalar> i1(first.data(), D, B, Eigen::OuterStride<>(first.outerStride()));
  MatView<Scalar> all(out.data(), D, frames * B, Eigen::OuterStride<>(out.outerStride()));
  const ConstMatView<Scalar> base_all(base.data(), base.rows(), base.cols(), Eigen::OuterStride<>(base.outerStride()));
  sub(all, 0, D, 0, B) = i1;
  const StepBiases<Scalar> biases = step_biases(params_, ids_);
  split_columns(B, [&](Index b0, Index nb, int) {
    const ConstMatView<Scalar> c_cols = sub(c, 0, D, b0, nb);
    sequence_prologue<Scalar>(params_, ids_, st, c_cols, sub(i1, 0, D, b0, nb),
                              cols(st.g_a_e2_0, 0, B, b0, nb), cols(st.g_e2, 0, B, b0, nb),
                              cols(st.g_e2_gates, 0, B, b0, nb), cols(st.g_z_init, 0, B, b0, nb),
                              sub(cols(st.g_lstm_in[0], 0, B, b0, nb), 2 * E, H, 0, nb),
                              cols(st.g_cell[0], 0, B, b0, nb));
    for (Index t = 1; t < frames; ++t) {
      const int cur = static_cast<int>((t - 1) % 2), nxt = static_cast<int>(t % 2);
      StepViews<Scalar> sv{sub(as_const(all), 0, D, (t - 1) * B + b0, nb),
                           c_cols,
                           cols(std::as_const(st.g_e2_gates), 0, B, b0, nb),
                           cols(st.g_v, 0, B, b0, nb),
                           cols(st.g_a_e1_0, 0, B, b0, nb),
                           cols(st.g_a_e3_0, 0, B, b0, nb),
                           cols(st.g_lstm_in[cur], 0, B, b0, nb),
                           cols(st.g_gates, 0, B, b0, nb),
                           cols(std::as_const(st.g_cell[cur]), 0, B, b0, nb),
                           cols(st.g_cell[nxt], 0, B, b0, nb),
                           cols(st.g_tanh_cell, 0, B, b0, nb),
                           sub(cols(st.g_lstm_in[nxt], 0, B, b0, nb), 2 * E, H, 0, nb),
                           cols(st.g_a_d1_0, 0, B, b0, nb),
                           cols(st.g_a_d1_1, 0, B, b0, nb),
                           sub(all, 0, D, t * B + b0, nb),
                           residual ? sub(base_all, 0, D, t * B + b0, nb)
                                    : sub(as_const(all), 0, D, (t - 1) * B + b0, nb),
                           tta_row(s, params_, ids_, frames, t)};
      step_forward(st, biases, sv);
    }
  });
}

template class ArtnWorkspace<float>;
template class ArtnWorkspace<double>;
template class Artn<float>;
template class Artn<double>;

}  // namespace inbetween::nn
