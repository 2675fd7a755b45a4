// Training throughput of the paper-size ARTN (B = 32) against two peers measured in the same run:
// a large Eigen float matrix product on the same threads (achieved/peak GFLOP/s) and, when
// tools/artn_torch.py exists, the PyTorch implementation of the same network. Not a test.
//
// FLOP count (analytic, element-wise work excluded): forward = 2 · MACs, with MACs from
// artn_forward_macs() (init + E2 once, (f − 1) steps of E1, E3, the LSTM products and D1);
// backward = 4 · MACs (the data gradients, one product per forward product, and the weight
// gradients, one more). So one training pass = 6 · MACs · B FLOPs.
//
// Usage: bench_train [--frames 30] [--min-frames M] [--hidden 512] [--threads 1] [--steps 10] [--batch 32] [--no-torch]
// --hidden 256 --frames 60 --min-frames 5 is the general model's training (lengths 5 … 60).
#include <sys/resource.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/torch_peer.hpp"
#include "core/nn/artn.hpp"
#include "core/nn/optimizer.hpp"
#include "core/random.hpp"
#include "core/nn/threads.hpp"
#include "bench/cpu_report.hpp"

namespace {

using namespace inbetween::nn;
using inbetween::Xoshiro256ss;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

struct Options {
  int frames = 30;
  int threads = 1;
  int steps = 10;
  int batch = 32;
  int hidden = 512;      // H = E, as `inbetween train --hidden` sets them (the general model: 256)
  int min_frames = 0;    // > 0: the timed steps' lengths spread over min_frames … frames (bench_lengths)
  bool torch = true;
};

// The lengths of the timed steps: f every step, or spread evenly over min_frames … frames, as
// tools/artn_torch.py bench_lengths spreads them for the PyTorch peer.
std::vector<int> bench_lengths(const Options& o) {
  std::vector<int> lengths(static_cast<size_t>(o.steps), o.frames);
  if (o.min_frames > 0 && o.steps > 1)
    for (int s = 0; s < o.steps; ++s)
      lengths[static_cast<size_t>(s)] =
          o.min_frames + static_cast<int>(std::lround((o.frames - o.min_frames) * static_cast<double>(s) / (o.steps - 1)));
  return lengths;
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    auto value = [&](int& out) {
      if (i + 1 >= argc) return false;
      out = std::atoi(argv[++i]);
      return out > 0;
    };
    if (!std::strcmp(argv[i], "--frames")) {
      if (!value(o.frames) || o.frames < 2) return false;
    } else if (!std::strcmp(argv[i], "--threads")) {
      if (!value(o.threads)) return false;
    } else if (!std::strcmp(argv[i], "--steps")) {
      if (!value(o.steps)) return false;
    } else if (!std::strcmp(argv[i], "--batch")) {
      if (!value(o.batch)) return false;
    } else if (!std::strcmp(argv[i], "--hidden")) {
      if (!value(o.hidden)) return false;
    } else if (!std::strcmp(argv[i], "--min-frames")) {
      if (!value(o.min_frames) || o.min_frames < 2) return false;
    } else if (!std::strcmp(argv[i], "--no-torch")) {
      o.torch = false;
    } else {
      return false;
    }
  }
  return o.min_frames <= o.frames;
}

// Median GFLOP/s of C = A·X, A (2048, 2048), X (2048, 256), float, Eigen, current threads.
double eigen_peak_gflops() {
  const Eigen::Index M = 2048, K = 2048, N = 256;
  const Eigen::MatrixXf A = Eigen::MatrixXf::Random(M, K), X = Eigen::MatrixXf::Random(K, N);
  Eigen::MatrixXf C(M, N);
  std::vector<double> t;
  for (int rep = 0; rep < 12; ++rep) {
    const auto t0 = Clock::now();
    C.noalias() = A * X;
    t.push_back(seconds(t0, Clock::now()));
  }
  std::sort(t.begin(), t.end());
  return 2.0 * M * K * N / t[t.size() / 2] / 1e9;
}

// The packed kernel of core/nn on the same product, for reference.
double packed_peak_gflops() {
  const Eigen::Index M = 2048, K = 2048, N = 256;
  const Eigen::MatrixXf A = Eigen::MatrixXf::Random(M, K), X = Eigen::MatrixXf::Random(K, N);
  Eigen::MatrixXf C(M, N);
  packed::PanelMatrix panels;
  panels.resize(M, K);
  packed::pack_panels(panels, 0, 0, A.data(), M, K, 1, M);
  std::vector<double> t;
  for (int rep = 0; rep < 12; ++rep) {
    const auto t0 = Clock::now();
    packed::gemm(panels, X.data(), K, N, C.data(), M, false);
    t.push_back(seconds(t0, Clock::now()));
  }
  std::sort(t.begin(), t.end());
  return 2.0 * M * K * N / t[t.size() / 2] / 1e9;
}

// tools/artn_torch.py bench: samples/s, or a negative value (torch_peer.hpp).
double torch_samples_per_s(int frames, int batch, int threads, int hidden, int min_frames, int steps) {
  return inbetween::bench::torch_peer_number("bench --frames " + std::to_string(frames) + " --hidden " + std::to_string(hidden) +
                                             " --min-frames " + std::to_string(min_frames) + " --steps " + std::to_string(steps) +
                                             " --batch " +
                                                 std::to_string(batch) + " --threads " + std::to_string(threads),
                                             "samples_per_s", "torch (threads " + std::to_string(threads) + ")");
}

}  // namespace

int main(int argc, char** argv) {
  inbetween::bench::print_cpu_report();
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr, "usage: bench_train [--frames F>=2] [--min-frames M] [--hidden H] [--threads N] [--steps S] [--batch B] [--no-torch]\n");
    return 2;
  }
  set_threads(o.threads);
  ArtnShape shape{};
  shape.hidden = shape.encoder = o.hidden;
  if (o.min_frames > 0) shape.tta = o.frames - 1;  // the time-to-arrival table of a variable-length model
  Artn<float> model(shape);
  model.init(1);
  Optimizer<float> adam(OptimizerKind::kAdam, model.params().size(), 5e-4f);
  SequenceBatch<float> batch;
  batch.resize(shape.feature_dim, o.frames, o.batch);
  Xoshiro256ss rng(2);
  // Smooth sequences (sines), so the loss is finite and realistic in scale.
  for (Eigen::Index b = 0; b < o.batch; ++b)
    for (Eigen::Index d = 0; d < shape.feature_dim; ++d) {
      const double w = rng.uniform(0.05, 0.3), phase = rng.uniform(0, 6.28), amp = rng.uniform(0.5, 1.5);
      for (Eigen::Index t = 0; t < o.frames; ++t)
        batch.truth(d, t * o.batch + b) = static_cast<float>(amp * std::sin(w * t + phase));
      batch.target(d, b) = batch.truth(d, (o.frames - 1) * o.batch + b);
    }
  draw_teacher_mask(3, kTeacherForcingProbability, batch.teacher_mask);
  ArtnWorkspace<float> ws;
  // One batch per timed length: the first L frames of the full one (filled before timing).
  const std::vector<int> lengths = bench_lengths(o);
  std::vector<SequenceBatch<float>> batches;
  for (int f : lengths) {
    SequenceBatch<float> b;
    b.resize(shape.feature_dim, f, o.batch);
    b.truth = batch.truth.leftCols(static_cast<Eigen::Index>(f) * o.batch);
    for (Eigen::Index k = 0; k < o.batch; ++k) b.target.col(k) = b.truth.col((f - 1) * o.batch + k);
    b.teacher_mask = batch.teacher_mask.topRows(f);
    batches.push_back(std::move(b));
  }

  auto train_step = [&] {
    model.zero_grad();
    const float loss = model.forward_backward(batch, ws);
    adam.step(model.params());
    return loss;
  };
  train_step();  // sizes the workspace, packs, warms caches
  train_step();
  std::vector<double> step_s, fb_s;
  float loss = 0;
  double total_s = 0, total_macs = 0;
  for (int s = 0; s < o.steps; ++s) {
    const SequenceBatch<float>& timed = batches[static_cast<size_t>(s)];
    const auto t0 = Clock::now();
    model.zero_grad();
    loss = model.forward_backward(timed, ws);
    const auto t1 = Clock::now();
    adam.step(model.params());
    const auto t2 = Clock::now();
    fb_s.push_back(seconds(t0, t1));
    step_s.push_back(seconds(t0, t2));
    total_s += seconds(t0, t2);
    total_macs += artn_forward_macs(shape, timed.frames) * o.batch;
  }
  std::sort(step_s.begin(), step_s.end());
  std::sort(fb_s.begin(), fb_s.end());
  const double step_med = step_s[step_s.size() / 2], fb_med = fb_s[fb_s.size() / 2];
  const double macs = artn_forward_macs(shape, o.frames) * o.batch;
  const double flops = 6.0 * macs;
  // Variable lengths: the mean over the spread of lengths (total samples / total time), as the
  // trainer's rate; one length: the median step.
  const bool variable = o.min_frames > 0;
  const double samples_per_s = variable ? o.batch * o.steps / total_s : o.batch / step_med;
  const double fb_total = [&] { double t = 0; for (double x : fb_s) t += x; return t; }();
  const double achieved = variable ? 6.0 * total_macs / fb_total / 1e9 : flops / fb_med / 1e9;
  const double peak = eigen_peak_gflops();
  const double packed_peak = packed_peak_gflops();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);

  std::printf("bench_train: ARTN D=%d H=%d E=%d D1=%d/%d, frames %s%d, batch %d, threads %d, %d steps (%s)\n",
              shape.feature_dim, shape.hidden, shape.encoder, shape.dec1, shape.dec2,
              variable ? (std::to_string(o.min_frames) + "…").c_str() : "", o.frames, o.batch, o.threads, o.steps,
              variable ? "lengths spread evenly, mean rate" : "median");
  std::printf("  loss %.4f\n", loss);
  std::printf("  train step (zero_grad + forward_backward + Adam): %.1f ms  -> %.1f samples/s\n", step_med * 1e3,
              samples_per_s);
  if (variable)
    std::printf("  forward_backward alone: %.1f ms a step on average, %.2f GFLOP a step on average -> %.1f GFLOP/s achieved\n",
                fb_total / o.steps * 1e3, 6.0 * total_macs / o.steps / 1e9, achieved);
  else
    std::printf("  forward_backward alone: %.1f ms, %.2f GFLOP (6 x %.3f GMAC) -> %.1f GFLOP/s achieved\n",
                fb_med * 1e3, flops / 1e9, macs / 1e9, achieved);
  std::printf("  Eigen peak (2048x2048 * 2048x256 float, %d threads): %.1f GFLOP/s -> achieved/peak %.2f\n",
              o.threads, peak, achieved / peak);
  std::printf("  (core/nn packed kernel on the same product: %.1f GFLOP/s -> achieved/that %.2f)\n", packed_peak,
              achieved / packed_peak);
  std::printf("  workspace %.1f MB, parameters+grads %.1f MB, peak RSS %.1f MB\n", ws.allocated_bytes() / 1e6,
              2.0 * model.params().size() * sizeof(float) / 1e6, usage.ru_maxrss / 1024.0);
  if (o.torch) {
    double best = -1;
    int best_threads = 0;
    for (int n : {1, 2}) {
      const double s = torch_samples_per_s(o.frames, o.batch, n, o.hidden, o.min_frames, o.steps);
      if (s == -1.0) {
        std::printf("  torch: tools/artn_torch.py not found in %s: ratio skipped\n", INBETWEEN_SOURCE_DIR);
        break;
      }
      if (s > 0) std::printf("  torch (threads %d, H = %d, the same lengths, no time-to-arrival table): %.1f samples/s\n", n, o.hidden, s);
      if (s > best) {
        best = s;
        best_threads = n;
      }
    }
    if (best > 0)
      std::printf("  ours / best torch (%d threads): %.2fx (target >= 4x)\n", best_threads, samples_per_s / best);
  }
  return 0;
}
