// Inference latency of the paper-size ARTN on one thread: generate() of one transition (B = 1)
// for f = 30 and f = 60, median of many runs, against the targets (5 ms and 10 ms) and against
// the memory traffic it implies (every step streams all per-step weights once). Three weight
// sources: the parameters in place (default, exact), a float snapshot, an fp16 snapshot
// (ArtnWorkspace::snapshot_inference_weights). Peer measured in the same run: the PyTorch
// implementation of the same network (tools/artn_torch.py infer, /usr/bin/python3, one thread).
// The product: TransitionGenerator uses the float snapshot (exact float values) for `generate`
// and the studio, and the fp16 snapshot for the studio's drag preview. Not a test.
//
// Usage: bench_infer [--runs 200] [--no-torch]
#include <Eigen/Core>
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
#include "core/nn/cpu_features.hpp"
#include "core/random.hpp"
#include "core/nn/threads.hpp"
#include "bench/cpu_report.hpp"

namespace {

using namespace inbetween::nn;
using inbetween::Xoshiro256ss;
using Clock = std::chrono::steady_clock;

struct Timing {
  double median_ms, p10_ms, p90_ms;
};

enum class Source { kParameters, kFloatSnapshot, kHalfSnapshot };

const char* name(Source s) {
  switch (s) {
    case Source::kParameters: return "parameters in place (exact)";
    case Source::kFloatSnapshot: return "float snapshot";
    case Source::kHalfSnapshot: return "fp16 snapshot";
  }
  return "";
}

Timing time_generate(const Artn<float>& model, int frames, int batch, int runs, Source source) {
  const int D = model.shape().feature_dim;
  Xoshiro256ss rng(frames);
  Matrix<float> first(D, batch), target(D, batch), out(D, static_cast<Eigen::Index>(frames) * batch);
  for (Eigen::Index i = 0; i < first.size(); ++i) first.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  for (Eigen::Index i = 0; i < target.size(); ++i) target.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  ArtnWorkspace<float> ws;
  if (source != Source::kParameters)
    ws.snapshot_inference_weights(model, source == Source::kHalfSnapshot ? InferencePrecision::kHalf
                                                                         : InferencePrecision::kFloat);
  for (int i = 0; i < 5; ++i) model.generate(first, target, frames, ws, out);  // size and warm
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = Clock::now();
    model.generate(first, target, frames, ws, out);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms[ms.size() / 10], ms[ms.size() * 9 / 10]};
}

// Sum of n floats (n a multiple of 16 × 16, p 64-byte aligned), read as `streams` sequential
// streams at once (the buffer's parts, one accumulator each): CPUs differ in how many streams
// their prefetchers follow and how many misses a core keeps in flight, so the peer tries several.
// GCC vector extensions, each function compiled for its own ISA (target attribute, leaf code with
// no inline library calls), so the loads are as wide as the CPU allows and the adds never limit
// the rate.
template <class Lanes>
inline float sum_lanes(const float* p, size_t n, int streams) {
  constexpr size_t kW = sizeof(Lanes) / sizeof(float);
  const size_t part = n / static_cast<size_t>(streams);
  Lanes acc[16] = {};
  for (size_t i = 0; i < part; i += kW)
    for (int s = 0; s < streams; ++s) acc[s] += *reinterpret_cast<const Lanes*>(p + s * part + i);
  Lanes t = acc[0];
  for (int s = 1; s < streams; ++s) t += acc[s];
  float sum = 0;
  for (size_t k = 0; k < kW; ++k) sum += t[k];
  return sum;
}
typedef float Lanes4 __attribute__((vector_size(16)));
typedef float Lanes8 __attribute__((vector_size(32)));
typedef float Lanes16 __attribute__((vector_size(64)));
float sum_sse2(const float* p, size_t n, int streams) { return sum_lanes<Lanes4>(p, n, streams); }
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"))) float sum_avx2(const float* p, size_t n, int streams) {
  return sum_lanes<Lanes8>(p, n, streams);
}
__attribute__((target("avx512f"))) float sum_avx512(const float* p, size_t n, int streams) {
  return sum_lanes<Lanes16>(p, n, streams);
}
#endif

// The memory peer: GB/s at which one thread reads `bytes` of floats (the sum above with the widest
// vectors cpuid allows, as 1, 2, 4, 8 or 16 streams: the fastest pattern's median over `runs`
// passes; the same buffer each pass, as a B = 1 step re-reads its weights). A B = 1 step cannot
// stream its weights much faster than this. `isa` and `streams` receive what was used.
double streaming_gb_per_s(double bytes, int runs, const char** isa, int* best_streams) {
  const size_t n = static_cast<size_t>(bytes / sizeof(float)) / 256 * 256;
  float* buffer = static_cast<float*>(std::aligned_alloc(64, n * sizeof(float)));
  std::fill(buffer, buffer + n, 1.0f);
  float (*sum)(const float*, size_t, int) = sum_sse2;
  *isa = "sse2";
#if defined(__x86_64__) && defined(__GNUC__)
  const inbetween::nn::CpuFeatures& cpu = inbetween::nn::cpu_features();
  if (cpu.avx512f && cpu.os_saves_avx512) {
    sum = sum_avx512;
    *isa = "avx512";
  } else if (cpu.avx2 && cpu.os_saves_avx) {
    sum = sum_avx2;
    *isa = "avx2";
  }
#endif
  volatile float sink = 0.0f;
  double best = 0;
  for (int streams : {1, 2, 4, 8, 16}) {
    std::vector<double> rates;
    for (int r = 0; r < runs + 2; ++r) {
      const auto t0 = Clock::now();
      sink = sink + sum(buffer, n, streams);
      const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      if (r >= 2) rates.push_back(static_cast<double>(n * sizeof(float)) / seconds / 1e9);  // two warm-up passes
    }
    std::sort(rates.begin(), rates.end());
    if (rates[rates.size() / 2] > best) {
      best = rates[rates.size() / 2];
      *best_streams = streams;
    }
  }
  std::free(buffer);
  return best;
}

// Median ms of one B = 1 transition in PyTorch (tools/artn_torch.py infer), or < 0 (torch_peer.hpp).
double torch_ms(int frames) {
  return inbetween::bench::torch_peer_number("infer --frames " + std::to_string(frames) + " --threads 1", "ms", "torch");
}

}  // namespace

int main(int argc, char** argv) {
  inbetween::bench::print_cpu_report();
  int runs = 200;
  bool torch = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--no-torch")) {
      torch = false;
    } else {
      std::fprintf(stderr, "usage: bench_infer [--runs N] [--no-torch]\n");
      return 2;
    }
  }
  set_threads(1);
  const ArtnShape shape{};
  Artn<float> model(shape);
  model.init(1);
  // Per step the weights of E1, E3, W_ih[:, e1|e3], W_hh and D1 are read once (float).
  const double step_macs = (artn_forward_macs(shape, 3) - artn_forward_macs(shape, 2));
  std::printf("bench_infer: ARTN D=%d H=%d, B=1, 1 thread, %d runs; %.2f M MACs = %.1f MB of weights per step\n",
              shape.feature_dim, shape.hidden, runs, step_macs / 1e6, step_macs * 4 / 1e6);
  const struct {
    int frames;
    double target_ms;
  } cases[] = {{30, 5.0}, {60, 10.0}};
  double peer_ms[2] = {-1, -1};
  if (torch) {
    peer_ms[0] = torch_ms(cases[0].frames);
    peer_ms[1] = torch_ms(cases[1].frames);
    if (peer_ms[0] > 0)
      std::printf(" peer: PyTorch %s, B=1, 1 thread: f=30 %.2f ms, f=60 %.2f ms\n", "(tools/artn_torch.py infer)",
                  peer_ms[0], peer_ms[1]);
    else
      std::printf(" peer: PyTorch unavailable (needs /usr/bin/python3 with torch: apt-get install python3-torch)\n");
  }
  const char* stream_isa = "";
  int streams = 1;
  const double stream = streaming_gb_per_s(step_macs * 4, runs, &stream_isa, &streams);
  std::printf(" memory peer: one thread reads a step's %.1f MB of floats (%s loads, %d streams) at %.1f GB/s -> at "
              "least %.0f us/step (f=30 %.2f ms, f=60 %.2f ms) for float weights\n",
              step_macs * 4 / 1e6, stream_isa, streams, stream, step_macs * 4 / (stream * 1e9) * 1e6,
              step_macs * 4 * 29 / (stream * 1e9) * 1e3, step_macs * 4 * 59 / (stream * 1e9) * 1e3);
  double one_thread_ms[2][2] = {};  // [source: in place, float snapshot][case]: the 2-thread lines' reference
  for (Source source : {Source::kParameters, Source::kFloatSnapshot, Source::kHalfSnapshot}) {
    std::printf(" %s:\n", name(source));
    const double bytes_per_weight = source == Source::kHalfSnapshot ? 2.0 : 4.0;
    for (int ci = 0; ci < 2; ++ci) {
      const auto& c = cases[ci];
      const Timing t = time_generate(model, c.frames, 1, runs, source);
      const double steps = c.frames - 1;
      std::printf("  f=%d: median %.2f ms (p10 %.2f, p90 %.2f) = %.0f us/step, %.1f GB/s of weights; "
                  "target %.1f ms -> median/target %.2f (%s)\n",
                  c.frames, t.median_ms, t.p10_ms, t.p90_ms, t.median_ms * 1e3 / steps,
                  step_macs * bytes_per_weight * steps / (t.median_ms * 1e-3) / 1e9, c.target_ms,
                  t.median_ms / c.target_ms, t.median_ms <= c.target_ms ? "met" : "NOT met");
      if (peer_ms[ci] > 0) std::printf("        PyTorch / this: %.1fx\n", peer_ms[ci] / t.median_ms);
      if (source != Source::kHalfSnapshot) one_thread_ms[source == Source::kFloatSnapshot][ci] = t.median_ms;
    }
  }
  // Both cores: WeightOperator::apply splits each product's output rows between the threads, so
  // each streams its share of the weights (the studio's worker keeps one thread: the other core
  // rasterizes).
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (cores > 1) {
    set_threads(cores);
    for (Source source : {Source::kParameters, Source::kFloatSnapshot}) {
      std::printf(" %s%s, %d threads (output rows split between them):\n", name(source),
                  source == Source::kFloatSnapshot ? " (exact)" : "", cores);
      for (int ci = 0; ci < 2; ++ci) {
        const auto& c = cases[ci];
        const Timing t = time_generate(model, c.frames, 1, runs, source);
        std::printf("  f=%d: median %.2f ms (p10 %.2f, p90 %.2f); target %.1f ms -> median/target %.2f (%s); "
                    "1 thread / %d threads: %.2fx\n",
                    c.frames, t.median_ms, t.p10_ms, t.p90_ms, c.target_ms, t.median_ms / c.target_ms,
                    t.median_ms <= c.target_ms ? "met" : "NOT met", cores,
                    one_thread_ms[source == Source::kFloatSnapshot][ci] / t.median_ms);
      }
    }
    set_threads(1);
  }
  // The width the shipped default models have (assets/models/<style>-<f>.safetensors: H = E = 128),
  // which `generate`, `render` and the studio load unless given another model.
  {
    const ArtnShape shipped{66, 128, 128, 256, 128};
    Artn<float> small(shipped);
    small.init(2);
    const double macs = artn_forward_macs(shipped, 3) - artn_forward_macs(shipped, 2);
    std::printf(" shipped default width (H=E=128, %.2f M MACs = %.2f MB of weights per step), 1 thread:\n", macs / 1e6,
                macs * 4 / 1e6);
    for (Source source : {Source::kParameters, Source::kFloatSnapshot})
      for (const auto& c : cases) {
        const Timing t = time_generate(small, c.frames, 1, runs, source);
        std::printf("  %s, f=%d: median %.2f ms (p10 %.2f, p90 %.2f); target %.1f ms -> median/target %.2f (%s)\n",
                    name(source), c.frames, t.median_ms, t.p10_ms, t.p90_ms, c.target_ms, t.median_ms / c.target_ms,
                    t.median_ms <= c.target_ms ? "met" : "NOT met");
      }
  }
  const Timing b32 = time_generate(model, 30, 32, std::max(5, runs / 10), Source::kParameters);
  std::printf("  (batch inference, f=30, B=32: median %.2f ms = %.0f transitions/s)\n", b32.median_ms,
              32 / (b32.median_ms * 1e-3));
  return 0;
}
