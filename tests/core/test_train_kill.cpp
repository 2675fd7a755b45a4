// Work is never lost: `inbetween train` killed with SIGKILL at random moments (mid-batch, mid-
// checkpoint write, mid-model write) and resumed each time ends with exactly the weights of an
// uninterrupted run with the same seed and threads.
// Runs the real command-line binary on three small synthetic clips (a few seconds a run).
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "core/motion/bvh.hpp"
#include "core/io/model_file.hpp"
#include "core/motion/synthetic.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kKills = 5;
// Each run is killed after a random fraction of one uninterrupted run's time in this range, so
// the five kills together cover about 3/4 of the work and land at any point of it.
constexpr double kMinDelay = 0.05, kMaxDelay = 0.25;

const fs::path kInbetween = fs::path(INBETWEEN_BINARY_DIR) / "app" / "inbetween";

// Starts `inbetween train ...` with stdout/stderr into `log`; returns its pid.
pid_t start_train(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all = {kInbetween.string(), "train"};
  all.insert(all.end(), args.begin(), args.end());
  const pid_t pid = fork();
  if (pid == 0) {
    if (std::FILE* f = std::freopen(log.c_str(), "a", stdout)) dup2(fileno(f), STDERR_FILENO);
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

std::vector<float> weights(const fs::path& p) {
  auto m = load_model(p);
  EXPECT_TRUE(m) << m.message();
  if (!m) return {};
  const auto& v = m->net.params().values();
  return std::vector<float>(v.data(), v.data() + v.size());
}

std::vector<std::string> train_args(const fs::path& data, const fs::path& out) {
  return {data.string(), "--out", out.string(), "--frames", "10", "--stride", "15", "--epochs", "24",
          "--hidden", "16", "--batch", "8", "--threads", "1", "--seed", "3", "--no-select",
          "--checkpoint-every", "1", "--validation-clips", "1"};
}

TEST(TrainKill, SigkillAtRandomMomentsThenResumeGivesTheUninterruptedWeights) {
  ASSERT_TRUE(fs::exists(kInbetween)) << kInbetween << " not built";
  const fs::path dir = test::scratch_dir("train-kill");
  const fs::path data = dir / "clips";
  fs::create_directories(data);
  int n = 0;
  for (int frames : {600, 700, 800})
    ASSERT_TRUE(write_bvh(synthetic_clip(frames), data / ("clip" + std::to_string(++n) + ".bvh")));

  const fs::path straight = dir / "straight" / "m.safetensors";
  fs::create_directories(straight.parent_path());
  const auto t0 = Clock::now();
  ASSERT_EQ(wait_exit(start_train(train_args(data, straight), dir / "straight.log")), 0)
      << "see " << dir / "straight.log";
  const double run_s = std::chrono::duration<double>(Clock::now() - t0).count();

  const fs::path killed = dir / "killed" / "m.safetensors";
  const fs::path ckpt = dir / "killed" / "m.safetensors.ckpt";
  fs::create_directories(killed.parent_path());
  const unsigned seed = std::random_device{}();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> moment(kMinDelay, kMaxDelay);
  int kills_landed = 0;
  for (int k = 0; k < kKills; ++k) {
    std::vector<std::string> args = train_args(data, killed);
    const bool resume = fs::exists(ckpt);
    if (resume) args.push_back("--resume");
    const pid_t pid = start_train(args, dir / "killed.log");
    const double delay_s = moment(rng) * run_s;
    std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
    const bool was_running = kill(pid, SIGKILL) == 0;
    const int rc = wait_exit(pid);
    if (was_running && rc == -SIGKILL) ++kills_landed;
    else ASSERT_EQ(rc, 0) << "kill " << k << " (random seed " << seed << "): see " << dir / "killed.log";
  }
  std::vector<std::string> args = train_args(data, killed);
  if (fs::exists(ckpt)) args.push_back("--resume");
  ASSERT_EQ(wait_exit(start_train(args, dir / "killed.log")), 0) << "random seed " << seed << ": see " << dir / "killed.log";
  EXPECT_GE(kills_landed, 3) << "random seed " << seed << ": the kills should land inside the run";

  EXPECT_EQ(weights(killed), weights(straight)) << "best model, random seed " << seed;
  EXPECT_EQ(weights(ckpt), weights(dir / "straight" / "m.safetensors.ckpt")) << "last checkpoint, random seed " << seed;
}

}  // namespace
}  // namespace inbetween
