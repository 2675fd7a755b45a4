// Speed of the BVH reader (MB/s against the 50 MB/s target) and of forward kinematics
// (frames/s) on the real CMU acLSTM files, one thread. A benchmark, not a test.
// Usage: bench_bvh [repeats]   (data from $INBETWEEN_DATA or the build-time data folder)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/motion/bvh.hpp"
#include "core/motion/kinematics.hpp"
#include "bench/cpu_report.hpp"

namespace {

constexpr double kTargetMBps = 50.0;  // parse speed the project asks for, one core
constexpr int kDefaultRepeats = 5;

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Input {
  std::string path;
  std::string text;
};

}  // namespace

int main(int argc, char** argv) {
  inbetween::bench::print_cpu_report();
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : kDefaultRepeats;
  const char* env = std::getenv("INBETWEEN_DATA");
  const std::filesystem::path data = env ? env : INBETWEEN_TEST_DATA_DIR;

  // File reading is not timed: the bench measures parsing of text already in memory.
  std::vector<Input> inputs;
  size_t total_bytes = 0;
  for (const char* folder : {"martial", "indian"}) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(data / folder, ec)) {
      if (entry.path().extension() != ".bvh") continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      inputs.push_back({entry.path().string(), text.str()});
      total_bytes += inputs.back().text.size();
    }
  }
  if (inputs.empty()) {
    std::fprintf(stderr,
                 "bench_bvh: no .bvh files under %s/martial or %s/indian "
                 "(set INBETWEEN_DATA)\n",
                 data.string().c_str(), data.string().c_str());
    return 1;
  }
  std::sort(inputs.begin(), inputs.end(),
            [](const Input& a, const Input& b) { return a.path < b.path; });

  std::vector<inbetween::Clip> clips;
  double best_parse_s = 1e300;
  for (int r = 0; r < repeats; ++r) {
    clips.clear();
    const auto start = Clock::now();
    for (const Input& in : inputs) {
      inbetween::Result<inbetween::Clip> clip = inbetween::parse_bvh(in.text, in.path);
      if (!clip.is_ok()) {
        std::fprintf(stderr, "bench_bvh: %s\n", clip.message().c_str());
        return 1;
      }
      clips.push_back(std::move(clip).value());
    }
    best_parse_s = std::min(best_parse_s, seconds_since(start));
  }
  const double mb = static_cast<double>(total_bytes) / 1e6;
  const double mbps = mb / best_parse_s;
  std::printf(
      "parse_bvh: %zu files, %.1f MB, best of %d: %.3f s = %.1f MB/s, %.2fx the %.0f MB/s target\n",
      inputs.size(), mb, repeats, best_parse_s, mbps, mbps / kTargetMBps, kTargetMBps);

  long long frames = 0;
  for (const auto& c : clips) frames += c.frame_count();
  double best_fk_s = 1e300;
  double checksum = 0.0;  // keeps the work observable
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    for (const auto& c : clips) {
      const inbetween::JointPositions p = inbetween::forward_kinematics(c);
      checksum += p(p.rows() - 1, p.cols() - 1);
    }
    best_fk_s = std::min(best_fk_s, seconds_since(start));
  }
  const size_t joints = clips.front().skeleton.joints.size();
  std::printf(
      "forward_kinematics: %lld frames x %zu joints, best of %d: %.3f s = %.0f frames/s "
      "(checksum %.3f)\n",
      frames, joints, repeats, best_fk_s, static_cast<double>(frames) / best_fk_s, checksum);
  return 0;
}
