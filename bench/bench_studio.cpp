// The studio's speed under Xvfb/llvmpipe: frame time with its panes at 1280x720 (target ≥ 60 fps),
// the latency from a pose edit to updated panes, and the CPU it burns while idle (paused, nothing
// dragged or generating; target under 5 % of a core). The first two come from the real
// inbetween-studio --bench (it measures itself in its own frame loop); idle CPU is read from
// outside, from /proc/<pid>/stat of the studio and of its Xvfb, after the studio was paused with a
// real Space key press (xdotool), so any build of the studio can be measured the same way.
// Usage: bench_studio [--studio PATH] [--model M.safetensors] [--clip F.bvh --start S --end E]
//                     [--idle-only] [--idle-seconds S]
//        (default studio: ../app/studio/inbetween-studio from this binary; default model: the
//        studio's own; --clip/--start/--end set the keys, in the clip's frames; default martial
//        clip 03 from frame 200 and the studio's default span).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "bench/cpu_report.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kIdleTargetPercent = 5.0;
constexpr int kWarmupSeconds = 12;  // the first result on llvmpipe, with the other core busy

// utime + stime of a process, seconds.
double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');  // the command name may hold spaces
  if (close == std::string::npos) return -1;
  std::vector<std::string> fields;
  std::string field;
  for (size_t i = close + 2; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == ' ') fields.push_back(field), field.clear();
    else field += text[i];
  }
  if (fields.size() < 13) return -1;  // fields after ')' start at state (3); utime is 14, stime 15
  return (std::atof(fields[11].c_str()) + std::atof(fields[12].c_str())) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

pid_t start(const std::vector<std::string>& args, const std::vector<std::string>& env) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int null = ::open("/dev/null", O_WRONLY);
  dup2(null, 1), dup2(null, 2);
  execv(argv[0], argv.data());
  _exit(127);
}

void stop(pid_t pid) {
  if (pid <= 0) return;
  kill(pid, SIGTERM);
  for (int i = 0; i < 50; ++i) {
    if (waitpid(pid, nullptr, WNOHANG) == pid) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

// Idle CPU: Xvfb on a free display, the studio on the clip (default 03) at --start (default 200),
// paused by Space.
int idle_bench(const fs::path& studio, const fs::path& clip, const std::string& start_frame, int seconds) {
  const char* xdotool = "/usr/bin/xdotool";
  if (!fs::exists("/usr/bin/Xvfb") || !fs::exists(xdotool))
    return std::fprintf(stderr, "bench_studio: idle CPU needs Xvfb and xdotool (apt-get install xvfb xdotool)\n"), 1;
  int fds[2];
  if (pipe(fds) != 0) return 1;
  const pid_t xvfb = start({"/usr/bin/Xvfb", "-displayfd", std::to_string(fds[1]), "-screen", "0", "1280x720x24", "-nolisten", "tcp", "-noreset"}, {});
  close(fds[1]);
  std::string number;
  for (char c; read(fds[0], &c, 1) == 1 && c != '\n';) number += c;
  close(fds[0]);
  if (number.empty()) return stop(xvfb), std::fprintf(stderr, "bench_studio: Xvfb did not start\n"), 1;
  const std::string display = "DISPLAY=:" + number;
  const fs::path home = fs::temp_directory_path() / "bench-studio-idle-home";
  fs::remove_all(home);
  fs::create_directories(home);
  const std::vector<std::string> env{display, "HOME=" + home.string(), "XDG_CONFIG_HOME=" + home.string()};
  std::vector<std::string> args{studio.string(), "--width", "1280", "--height", "720"};
  if (fs::exists(clip)) args.insert(args.end(), {"--clip", clip.string(), "--start", start_frame});
  const pid_t app = start(args, env);
  std::this_thread::sleep_for(std::chrono::seconds(kWarmupSeconds));
  // Over the panes, then a held Space (ImGui samples keys once a frame): pause.
  const std::string pause = "DISPLAY=:" + number + " " + xdotool + " mousemove 800 250 sleep 0.2 keydown space sleep 0.12 keyup space";
  if (std::system(pause.c_str()) != 0) std::fprintf(stderr, "bench_studio: xdotool failed\n");
  std::this_thread::sleep_for(std::chrono::seconds(3));
  const double s0 = cpu_seconds(app), x0 = cpu_seconds(xvfb);
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::seconds(seconds));
  const double s1 = cpu_seconds(app), x1 = cpu_seconds(xvfb);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool alive = waitpid(app, nullptr, WNOHANG) == 0;
  stop(app), stop(xvfb);
  fs::remove_all(home);
  if (!alive || s0 < 0 || s1 < 0) return std::fprintf(stderr, "bench_studio: the studio exited before the idle measurement\n"), 1;
  const double studio_pct = 100 * (s1 - s0) / wall, xvfb_pct = 100 * (x1 - x0) / wall;
  std::printf("idle (paused, nothing dragged or generating) over %.1f s on %s:\n", wall, inbetween::nn::cpu_model_name().c_str());
  std::printf("  studio %.2f %% of a core = %.2fx the %.0f %% target; its Xvfb %.2f %%\n", studio_pct,
              studio_pct / kIdleTargetPercent, kIdleTargetPercent, xvfb_pct);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  inbetween::bench::print_cpu_report();
  fs::path studio = fs::absolute(fs::path(argv[0])).parent_path() / ".." / "app" / "studio" / "inbetween-studio";
  bool idle_only = false;
  int idle_seconds = 10;
  std::string model, start = "200", end;
  bool clip_given = false;
  fs::path clip = fs::path(INBETWEEN_TEST_DATA_DIR) / "martial" / "03.bvh";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--studio" && i + 1 < argc) studio = argv[++i];
    else if (a == "--model" && i + 1 < argc) model = fs::absolute(argv[++i]).string();
    else if (a == "--clip" && i + 1 < argc) clip = fs::absolute(argv[++i]), clip_given = true;
    else if (a == "--start" && i + 1 < argc) start = argv[++i];
    else if (a == "--end" && i + 1 < argc) end = argv[++i];
    else if (a == "--idle-only") idle_only = true;
    else if (a == "--idle-seconds" && i + 1 < argc) idle_seconds = std::max(1, std::atoi(argv[++i]));
    else return std::fprintf(stderr, "usage: bench_studio [--studio PATH] [--model M.safetensors] [--clip F.bvh --start S --end E] [--idle-only] "
                                "[--idle-seconds S]\n"), 2;
  }
  if (!fs::exists(studio)) return std::fprintf(stderr, "bench_studio: %s not found (--studio PATH)\n", studio.c_str()), 1;
  if (!model.empty() && !fs::exists(model)) return std::fprintf(stderr, "bench_studio: --model: %s not found\n", model.c_str()), 1;
  if (clip_given && !fs::exists(clip)) return std::fprintf(stderr, "bench_studio: --clip: %s not found\n", clip.c_str()), 1;
  std::printf("bench_studio on %s\n", inbetween::nn::cpu_model_name().c_str());
  if (!idle_only) {
    const fs::path home = fs::temp_directory_path() / "bench-studio-home";
    fs::create_directories(home);
    std::string command = "HOME='" + home.string() + "' XDG_CONFIG_HOME='" + home.string() +
                          "' xvfb-run -a -s '-screen 0 1280x720x24' '" + studio.string() + "' --bench --width 1280 --height 720";
    if (fs::exists(clip)) command += " --clip '" + clip.string() + "' --start " + start + (end.empty() ? "" : " --end " + end);
    if (!model.empty()) command += " --model '" + model + "'";
    std::printf("bench_studio: %s\n", command.c_str());
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return std::fprintf(stderr, "bench_studio: cannot run the studio\n"), 1;
    char line[1024];
    std::string json;
    while (std::fgets(line, sizeof line, pipe)) json += line;
    if (pclose(pipe) != 0 || json.find("frame_ms_mean") == std::string::npos)
      return std::fprintf(stderr, "bench_studio: the studio did not report (%s)\n", json.c_str()), 1;
    std::printf("%s", json.c_str());
    const auto value = [&](const char* key) {
      const auto at = json.find(key);
      return at == std::string::npos ? 0.0 : std::atof(json.c_str() + json.find(':', at) + 1);
    };
    const double fps = value("\"fps\"");
    std::printf("%d panes at 1280x720: %.1f fps = %.2fx the 60 fps target; pose edit -> updated panes %.1f ms "
                "(mean), %.1f ms (max)\n",
                static_cast<int>(value("\"panes\"")), fps, fps / 60.0, value("edit_to_panes_ms_mean"),
                value("edit_to_panes_ms_max"));
  }
  return idle_bench(studio, clip, start, idle_seconds);
}
