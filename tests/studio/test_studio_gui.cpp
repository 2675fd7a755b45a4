// The studio's first minute, driven like a user: the real inbetween-studio in its own Xvfb
// (1600x900 screen, window opened at 1280x720 on an empty config), real X input events from
// xdotool, and a drop of a BVH file through XDND as a file manager sends it. Each step waits on
// the state report the studio keeps (--report-state: the document in the state library's project
// format, and where every panel and control is on screen), asserts on it, and saves a screenshot
// (F12) to <build>/tests/studio/gui/; pixels are checked where the state cannot tell (bodies
// drawn inside their panes). Not for: unit-level checks (test_studio_first_minute.cpp).
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/select.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/studio/state/project_file.hpp"
#include "core/io/json.hpp"
#include "test_support.hpp"
#include "xdnd_drop.hpp"

extern char** environ;

namespace fs = std::filesystem;
using namespace inbetween;
using namespace inbetween::studio;

namespace {

constexpr int kScreenWidth = 1600, kScreenHeight = 900;
constexpr int kWindowWidth = 1280, kWindowHeight = 720;
// The studio under a sanitizer runs several times slower (ASan, UBSan, coverage counters).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr double kSanitizerSlowdown = 4;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr double kSanitizerSlowdown = 4;
#else
constexpr double kSanitizerSlowdown = 1;
#endif
#else
constexpr double kSanitizerSlowdown = 1;
#endif
// llvmpipe on a busy core: generation and a frame can take a while. An upper bound only: a
// passing step waits as long as the studio takes.
constexpr double kStepTimeoutS = 30 * kSanitizerSlowdown;
constexpr double kKeyHoldS = 0.12;         // ImGui 1.86 samples keys once a frame: hold them
constexpr float kBodyMarginPx = 2;         // a body counts as inside a pane up to this overhang
constexpr int kMinBodyPixels = 300;        // a body in a ~420x280 pane covers thousands of pixels
constexpr int kIdleFramesPerSecondMax = 4;  // idle: one frame a second, plus settling after a wake
constexpr int kColourTolerance = 40;       // channel spread of a saturated method colour, 0..255

// ---- processes (each one we start, ended by its pid) ----

struct Child {
  pid_t pid = -1;
  ~Child() { stop(); }
  void stop() {
    if (pid <= 0) return;
    ::kill(pid, SIGTERM);
    for (int i = 0; i < 50; ++i) {
      if (::waitpid(pid, nullptr, WNOHANG) == pid) return void(pid = -1);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    pid = -1;
  }
  // False once it exited (then reaped, so stop() never signals a reused pid).
  bool running() {
    if (pid > 0 && ::waitpid(pid, nullptr, WNOHANG) == pid) pid = -1;
    return pid > 0;
  }
};

std::vector<std::string> environment_with(const std::vector<std::string>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    bool replaced = false;
    for (const auto& x : extra) replaced = replaced || entry.substr(0, entry.find('=') + 1) == x.substr(0, x.find('=') + 1);
    if (!replaced) env.push_back(entry);
  }
  env.insert(env.end(), extra.begin(), extra.end());
  return env;
}

// Starts `args` with `env`; stdout/stderr to `log` (appended). Inherited fds stay open (Xvfb's
// -displayfd). The child gets SIGTERM when the test process dies, even killed by a timeout, so no
// Xvfb or studio outlives a run.
pid_t spawn(const std::vector<std::string>& args, const std::vector<std::string>& env, const fs::path& log) {
  std::vector<char*> argv, envp;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(1);  // the parent died before prctl
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd >= 0) ::dup2(fd, 1), ::dup2(fd, 2);
  ::execve(argv[0], argv.data(), envp.data());
  ::_exit(127);
}

// Runs a program to its end; its exit code (−1 when it could not start) and its stdout.
int run(const std::vector<std::string>& args, const std::vector<std::string>& env, std::string* out = nullptr) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 1);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  std::vector<char*> argv, envp;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  std::string text;
  char buffer[512];
  for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<size_t>(n));
  ::close(pipe_fds[0]);
  if (rc != 0) return -1;
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (out) *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::optional<fs::path> find_program(const char* name) {
  for (const char* dir : {"/usr/bin", "/usr/local/bin", "/bin"})
    if (fs::exists(fs::path(dir) / name)) return fs::path(dir) / name;
  return std::nullopt;
}

// ---- screenshots ----

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  const unsigned char* at(int x, int y) const { return rgba.data() + 4 * (static_cast<size_t>(y) * width + x); }
};

std::optional<Image> load_png(const fs::path& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) return std::nullopt;
  Image image{w, h, std::vector<unsigned char>(data, data + 4 * static_cast<size_t>(w) * h)};
  stbi_image_free(data);
  return image;
}

// Pixels of a saturated colour (a method's skeleton: INTER red, HERMITE amber, ARTN green, ARTN+
// blue) in a rectangle; shading scales the colour, so the direction of (r, g, b) is compared.
int count_colour(const Image& img, int x0, int y0, int x1, int y1, int r, int g, int b) {
  int n = 0;
  const float n2 = std::sqrt(float(r * r + g * g + b * b));
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) {
      const unsigned char* p = img.at(x, y);
      const float n1 = std::sqrt(float(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]));
      if (n1 < 40) continue;
      const float cosine = (p[0] * r + p[1] * g + p[2] * b) / (n1 * n2);
      const int spread = std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]});
      n += cosine > 0.97f && spread > kColourTolerance;
    }
  return n;
}

// ---- the studio as a user sees it ----

struct Rect {
  double x = 0, y = 0, width = 0, height = 0;
  double right() const { return x + width; }
  double bottom() const { return y + height; }
  int cx() const { return static_cast<int>(std::lround(x + width / 2)); }
  int cy() const { return static_cast<int>(std::lround(y + height / 2)); }
};

Rect rect_of(const Json& j) {
  auto n = [&](const char* k) { return j.find(k) && j.find(k)->is_number() ? j.find(k)->as_number() : 0.0; };
  return {n("x"), n("y"), n("width"), n("height")};
}

std::string str(const Json& j, const char* key) {
  const Json* v = j.find(key);
  return v && v->is_string() ? v->as_string() : "";
}
double num(const Json& j, const char* key) {
  const Json* v = j.find(key);
  return v && v->is_number() ? v->as_number() : -1;
}
bool flag(const Json& j, const char* key) {
  const Json* v = j.find(key);
  return v && v->is_bool() && v->as_bool();
}
const Json& member(const Json& j, const char* key) {
  static const Json kNull;
  const Json* v = j.find(key);
  return v ? *v : kNull;
}

class StudioGui : public ::testing::Test {
 protected:
  fs::path work, home, shots, report, log;
  std::string display;
  std::vector<std::string> env;
  Child xvfb, studio;
  std::string window_id;
  int shot_number = 0;
  fs::path xdotool;

  void SetUp() override {
    INBETWEEN_REQUIRE_DATA();
    auto xvfb_exe = find_program("Xvfb");
    auto xdotool_exe = find_program("xdotool");
    if (!xvfb_exe || !xdotool_exe) {
      if (inbetween::test::running_in_ci()) FAIL() << "CI=true but Xvfb or xdotool is missing (tools/quickstart installs them)";
      GTEST_SKIP() << "Xvfb or xdotool not installed";
    }
    xdotool = *xdotool_exe;
    work = fs::path(INBETWEEN_BINARY_DIR) / "tests" / "studio" / "gui";
    std::error_code ec;
    fs::remove_all(work, ec);
    ASSERT_FALSE(ec) << "cannot empty " << work << ": " << ec.message();
    home = work / "home";
    shots = work / "home" / "shots";
    fs::create_directories(home / ".config");
    fs::create_directories(work / "projects");
    report = work / "state.json";
    log = work / "studio.log";
    // The pictures folder as xdg-user-dirs names it: where F12 writes.
    std::ofstream(home / ".config" / "user-dirs.dirs") << "XDG_PICTURES_DIR=\"$HOME/shots\"\n";

    // Xvfb picks a free display and writes its number to the pipe (-displayfd). Another Xvfb
    // starting at the same moment (a parallel test) can take the same number first: try again.
    // -noreset: by default an X server resets when its last client disconnects, and a studio
    // connecting during that reset (right after an xdotool search left) cannot open the display
    // (7 of 13 starts failed so in a test that restarted Xvfb and the studio; none of 5 after).
    std::string number;
    for (int attempt = 0; attempt < 3 && number.empty(); ++attempt) {
      xvfb.stop();
      int fds[2];
      ASSERT_EQ(::pipe(fds), 0);
      xvfb.pid = spawn({xvfb_exe->string(), "-displayfd", std::to_string(fds[1]), "-screen", "0",
                        std::to_string(kScreenWidth) + "x" + std::to_string(kScreenHeight) + "x24", "-nolisten", "tcp", "-noreset"},
                       environment_with({}), work / "xvfb.log");
      ::close(fds[1]);
      ASSERT_GT(xvfb.pid, 0) << "cannot start Xvfb";
      char c = 0;
      fd_set set;
      FD_ZERO(&set);
      FD_SET(fds[0], &set);
      timeval tv{20, 0};
      if (select(fds[0] + 1, &set, nullptr, nullptr, &tv) > 0)
        while (::read(fds[0], &c, 1) == 1 && c != '\n') number += c;
      ::close(fds[0]);
    }
    ASSERT_FALSE(number.empty()) << "Xvfb did not report its display:\n" << read_text(work / "xvfb.log");
    display = ":" + number;
    env = environment_with({"DISPLAY=" + display, "HOME=" + home.string(), "XDG_CONFIG_HOME=" + (home / ".config").string()});
    env.erase(std::remove_if(env.begin(), env.end(), [](const std::string& e) { return e.rfind("XDG_PICTURES_DIR=", 0) == 0; }),
              env.end());

    // martial-30 named, not the default (the general model): the minute switches f = 30 → 60 → 30.
    studio.pid = spawn({INBETWEEN_STUDIO_EXE, "--width", std::to_string(kWindowWidth), "--height", std::to_string(kWindowHeight),
                        "--model", std::string(INBETWEEN_SOURCE_DIR) + "/assets/models/martial-30.safetensors",
                        "--report-state", report.string()},
                       env, log);
    ASSERT_GT(studio.pid, 0) << "cannot start " << INBETWEEN_STUDIO_EXE;
    // The studio's X window, by its title (searched until it maps, for at most kStepTimeoutS).
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(kStepTimeoutS);
    std::string out;
    while (run({xdotool.string(), "search", "--name", "^Inbetween Studio$"}, env, &out) != 0 || out.empty()) {
      ASSERT_TRUE(studio.running()) << "the studio exited before its window showed:\n"
                                    << studio_log() << "\nXvfb (" << display << "):\n" << read_text(work / "xvfb.log");
      ASSERT_LT(std::chrono::steady_clock::now(), until) << "no studio window after " << kStepTimeoutS << " s";
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    window_id = out.substr(0, out.find('\n'));
    wait_for("the first result is drawn", [](const Json& s) { return flag(member(s, "result"), "up_to_date"); });
  }

  void TearDown() override {
    studio.stop();
    xvfb.stop();
  }

  static std::string read_text(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::string studio_log() const { return read_text(log); }

  std::optional<Json> read_state() const {
    std::ifstream in(report);
    if (!in) return std::nullopt;
    std::stringstream s;
    s << in.rdbuf();
    auto j = parse_json(s.str());
    if (!j) return std::nullopt;
    return *j;
  }

  // The first report within `timeout_s` that satisfies `ok`, or nothing (`last` keeps the last
  // report read).
  std::optional<Json> poll_for(const std::string& what, const std::function<bool(const Json&)>& ok, double timeout_s,
                               std::optional<Json>& last) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < until) {
      if (!studio.running()) {
        ADD_FAILURE() << "the studio exited while waiting for: " << what << "\n" << studio_log();
        throw std::runtime_error("studio exited");
      }
      if (auto s = read_state()) {
        last = std::move(s);
        if (ok(*last)) return *last;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return std::nullopt;
  }
  [[noreturn]] void fail_waiting(const std::string& what, double timeout_s, const std::optional<Json>& last) {
    ADD_FAILURE() << "timed out after " << timeout_s << " s waiting for: " << what << "\nlast report:\n"
                  << (last ? write_json_pretty(*last).substr(0, 6000) : "(none)");
    throw std::runtime_error("timeout: " + what);
  }
  // Waits until the studio's report satisfies `ok`; fails the test (with the last report) on timeout.
  Json wait_for(const std::string& what, const std::function<bool(const Json&)>& ok, double timeout_s = kStepTimeoutS) {
    std::optional<Json> last;
    if (auto s = poll_for(what, ok, timeout_s, last)) return *s;
    fail_waiting(what, timeout_s, last);
  }
  Json state() { return wait_for("a state report", [](const Json&) { return true; }); }
  // Idle and up to date: nothing plays or generates, so the screen is what the user now sees.
  Json settled(const std::string& what, const std::function<bool(const Json&)>& ok = [](const Json&) { return true; }) {
    return wait_for(what, [&](const Json& s) { return flag(s, "idle") && flag(member(s, "result"), "up_to_date") && ok(s); });
  }

  Rect control(const Json& s, const std::string& name) {
    const Json* c = member(s, "controls").find(name);
    if (!c) {
      ADD_FAILURE() << "no control '" << name << "' on screen";
      throw std::runtime_error("no control " + name);
    }
    return rect_of(*c);
  }
  Rect wait_control(const std::string& name) {
    // Where it stays: a popup that just opened measures itself, then moves, over its first frames.
    // Idle, or the same place in two frames (while playing the studio never idles).
    std::optional<Rect> seen;
    double seen_frame = -1;
    const Json s = wait_for("control '" + name + "' on screen", [&](const Json& j) {
      const Json* c = member(j, "controls").find(name);
      if (!c) return false;
      const Rect r = rect_of(*c);
      const double frame = num(j, "frames_drawn");
      if (flag(j, "idle")) return true;
      const bool same = seen && seen->x == r.x && seen->y == r.y && seen->width == r.width && frame > seen_frame;
      if (!seen || frame > seen_frame) seen = r, seen_frame = frame;
      return same;
    });
    return control(s, name);
  }

  void xdo(const std::vector<std::string>& args) {
    std::vector<std::string> a{xdotool.string()};
    a.insert(a.end(), args.begin(), args.end());
    ASSERT_EQ(run(a, env), 0) << "xdotool failed";
  }
  void move(int x, int y) { xdo({"mousemove", "--window", window_id, std::to_string(x), std::to_string(y)}); }
  void click_at(int x, int y) {
    move(x, y);
    xdo({"sleep", "0.1", "mousedown", "1", "sleep", "0.1", "mouseup", "1", "sleep", "0.1"});
  }
  void click(const std::string& name) {
    const Rect r = wait_control(name);
    click_at(r.cx(), r.cy());
  }
  void key(const std::string& combo) {
    // "ctrl+shift+z" → hold each key, as fingers do.
    std::vector<std::string> keys;
    std::stringstream in(combo);
    for (std::string k; std::getline(in, k, '+');) keys.push_back(k);
    std::vector<std::string> a;
    for (const auto& k : keys) a.insert(a.end(), {"keydown", k});
    a.insert(a.end(), {"sleep", std::to_string(kKeyHoldS)});
    for (auto it = keys.rbegin(); it != keys.rend(); ++it) a.insert(a.end(), {"keyup", *it});
    xdo(a);
  }
  void type(const std::string& text) { xdo({"type", "--delay", "40", text}); }
  // Clicks a text field, selects what it holds (Ctrl+A), types `text` and presses Enter.
  void type_into(const std::string& field, const std::string& text) {
    click(field);
    key("ctrl+a");
    type(text);
    key("Return");
  }
  // type_into, then waits for `ok`; types again (up to three times in all) when it does not hold
  // within half a step's time. Under ASan with the other core busy, a path typed into the file
  // browser was once left unapplied (the folder stayed as it was for 120 s); a person would
  // look and type it again, and so does this.
  Json type_into_until(const std::string& field, const std::string& text, const std::string& what,
                       const std::function<bool(const Json&)>& ok) {
    std::optional<Json> last;
    for (int attempt = 0; attempt < 3; ++attempt) {
      type_into(field, text);
      if (auto s = poll_for(what, ok, kStepTimeoutS / 2, last)) return *s;
      std::printf("[  retry   ] %s: typed '%s' into %s again\n", what.c_str(), text.c_str(), field.c_str());
    }
    fail_waiting(what + " (typed three times)", 3 * kStepTimeoutS / 2, last);
  }

  // F12, then the PNG the studio wrote moves to <build>/tests/studio/gui/NN-name.png.
  Image screenshot(const std::string& name) {
    const std::string before = str(state(), "last_screenshot");
    key("F12");
    const Json s = wait_for("the F12 screenshot", [&](const Json& j) {
      return str(j, "last_screenshot") != before && !str(j, "last_screenshot").empty();
    });
    const fs::path written = str(s, "last_screenshot");
    EXPECT_EQ(written.parent_path(), shots) << "F12 wrote outside the pictures folder";
    char prefix[16];
    std::snprintf(prefix, sizeof prefix, "%02d-", ++shot_number);
    const fs::path kept = work / (prefix + name + ".png");
    fs::rename(written, kept);
    auto img = load_png(kept);
    if (!img) {
      ADD_FAILURE() << "cannot read " << kept;
      throw std::runtime_error("bad screenshot");
    }
    return *img;
  }

  // Every pane's current pose lies inside its pane (state) and each method's pane shows its
  // colour (pixels).
  void expect_bodies_inside_panes(const Json& s, const Image& img) {
    const auto& panes = member(s, "panes").as_array();
    ASSERT_GE(panes.size(), 4u);
    struct Colour {
      const char* title;
      int r, g, b;
    };
    const Colour colours[] = {{"INTER", 219, 43, 38}, {"HERMITE", 237, 158, 20}, {"ARTN", 41, 168, 56}, {"ARTN+", 38, 97, 224}};
    for (const Json& p : panes) {
      const Rect pane = rect_of(p);
      const std::string title = str(p, "title");
      ASSERT_NE(p.find("body"), nullptr) << "pane '" << title << "' draws no current pose";
      const Rect body = rect_of(*p.find("body"));
      EXPECT_GE(body.x, pane.x - kBodyMarginPx) << title;
      EXPECT_GE(body.y, pane.y - kBodyMarginPx) << title;
      EXPECT_LE(body.right(), pane.right() + kBodyMarginPx) << title;
      EXPECT_LE(body.bottom(), pane.bottom() + kBodyMarginPx) << title;
      for (const Colour& c : colours)
        if (title.rfind(c.title, 0) == 0 && (title.size() == std::strlen(c.title) || title[std::strlen(c.title)] == ' ')) {
          const int n = count_colour(img, static_cast<int>(pane.x), static_cast<int>(pane.y) + 40, static_cast<int>(pane.right()),
                                     static_cast<int>(pane.bottom()) - 30, c.r, c.g, c.b);
          EXPECT_GE(n, kMinBodyPixels) << "pane '" << title << "' shows " << n << " pixels of its colour";
        }
    }
  }

  Project document(const Json& s) {
    auto p = project_from_json(member(s, "document"), "state report");
    if (!p) {
      ADD_FAILURE() << p.message();
      throw std::runtime_error("bad document");
    }
    return *p;
  }
};

TEST_F(StudioGui, FirstMinute) {
  try {
    const fs::path martial = (inbetween::test::data_dir() / "martial").lexically_normal();
    // ---- pause, so the panes hold still ----
    click("timeline.play");
    Json s = settled("playback paused", [](const Json& j) {
      return !flag(member(member(j, "document"), "playback"), "playing");
    });

    // ---- 1. the menu bar is there and opens ----
    {
      const Rect menu = rect_of(member(member(s, "layout"), "menu_bar"));
      ASSERT_GT(menu.height, 0);
      for (const char* w : {"window.Inspector", "window.Timeline", "window.Errors"})
        EXPECT_GE(control(s, w).y, menu.bottom() - 0.5) << w << " covers the menu bar";
      click("menu.File");
      s = wait_for("the File menu opens", [](const Json& j) { return str(j, "open_menu") == "File"; });
      EXPECT_NE(member(s, "controls").find("menu.File.Open project..."), nullptr);
      screenshot("menu-file-open");
      const Rect inspector = control(s, "window.Inspector");  // a click beside the menu closes it
      click_at(inspector.cx(), static_cast<int>(inspector.bottom()) - 12);
      wait_for("the File menu closes", [](const Json& j) { return str(j, "open_menu").empty(); });
    }

    // ---- load a clip through the file browser (File > Load clip..., path field, Open) ----
    {
      click("menu.File");
      click("menu.File.Load clip...");
      s = wait_for("the file browser opens", [](const Json& j) { return flag(member(j, "browser"), "open"); });
      EXPECT_EQ(str(member(s, "browser"), "title"), "Load clip");
      type_into_until("browser.path", martial.string(), "the browser shows the martial folder", [&](const Json& j) {
        return fs::path(str(member(j, "browser"), "folder")).lexically_normal() == martial;
      });
      click("browser.entry.03.bvh");
      screenshot("browser-03-selected");
      click("browser.open");
      s = settled("03.bvh loaded and giving the keys", [](const Json& j) {
        return str(member(j, "keys"), "clip") == "03.bvh" && !flag(member(j, "browser"), "open");
      });
      EXPECT_EQ(num(member(s, "keys"), "frames"), 30);
      // The status bar along the window's foot says so, whatever the Inspector scrolls to.
      EXPECT_NE(str(s, "status").find("Loaded 03.bvh"), std::string::npos) << str(s, "status");
      const Rect bar = control(s, "window.StatusBar"), text = control(s, "status.text");
      EXPECT_NEAR(bar.bottom(), kWindowHeight, 1);
      EXPECT_NEAR(bar.width, kWindowWidth, 1);
      EXPECT_GE(text.y, bar.y - 0.5);
      EXPECT_LE(text.bottom(), kWindowHeight + 0.5);
      EXPECT_LE(control(s, "window.Inspector").bottom(), bar.y + 0.5) << "the Inspector covers the status bar";
      EXPECT_LE(control(s, "window.Errors").bottom(), bar.y + 0.5) << "the Errors panel covers the status bar";
      screenshot("loaded-03-status-bar");
    }

    // ---- load a clip by drag and drop (XDND from a file manager) ----
    {
      // XDND positions are screen coordinates: "Position: X,Y (screen: 0)".
      std::string out;
      ASSERT_EQ(run({xdotool.string(), "getwindowgeometry", window_id}, env, &out), 0);
      int wx = 0, wy = 0;
      const size_t at = out.find("Position: ");
      ASSERT_NE(at, std::string::npos) << out;
      ASSERT_EQ(std::sscanf(out.c_str() + at, "Position: %d,%d", &wx, &wy), 2) << out;
      const Rect panes = rect_of(member(member(state(), "layout"), "panes"));
      const std::string problem = studio::test::xdnd_drop(display, std::stoul(window_id), wx + panes.cx(), wy + panes.cy(),
                                            "file://" + (martial / "04.bvh").string() + "\r\n");
      ASSERT_TRUE(problem.empty()) << problem;
      s = settled("04.bvh dropped in", [](const Json& j) {
        for (const Json& c : member(j, "clips").as_array())
          if (c.is_string() && c.as_string() == "04.bvh") return true;
        return false;
      });
      // A loaded clip is the active one: its first frames are the keys.
      EXPECT_EQ(str(member(s, "keys"), "clip"), "04.bvh");
      EXPECT_EQ(num(member(s, "keys"), "start"), 0);
      EXPECT_NE(str(s, "status").find("Loaded 04.bvh"), std::string::npos) << str(s, "status");
      screenshot("dropped-04");

      // More clips than the table shows: its header row stays while the rows scroll.
      std::string uris;
      for (const char* name : {"05.bvh", "06.bvh", "07.bvh", "04.bvh"}) uris += "file://" + (martial / name).string() + "\r\n";
      const std::string more = studio::test::xdnd_drop(display, std::stoul(window_id), wx + panes.cx(), wy + panes.cy(), uris);
      ASSERT_TRUE(more.empty()) << more;
      s = settled("05, 06 and 07 dropped in, 04 active again", [](const Json& j) {
        return member(j, "clips").as_array().size() == 5 && str(member(j, "keys"), "clip") == "04.bvh";
      });
      const Rect table = control(s, "clips.table"), header = control(s, "clips.header");
      move(table.cx(), static_cast<int>(table.bottom()) - 10);
      for (int i = 0; i < 3; ++i) xdo({"click", "5", "sleep", "0.1"});  // the wheel, down
      s = settled("the clips table scrolled");
      const Rect header_after = control(s, "clips.header");
      EXPECT_NEAR(header_after.y, header.y, 1) << "the clips table's header scrolled away";
      screenshot("clips-table-scrolled");
    }

    // ---- 4. a new start frame: the camera follows, every body is inside its pane ----
    for (int start : {1200, 500}) {
      type_into("keys.start", std::to_string(start));
      s = settled("keys at start " + std::to_string(start) + ", framed", [&](const Json& j) {
        return num(member(j, "keys"), "start") == start && !flag(j, "reframe_pending");
      });
      EXPECT_EQ(num(member(s, "keys"), "end"), start + 29);
      expect_bodies_inside_panes(s, screenshot("start-" + std::to_string(start)));
    }
    // A wrong start frame is said, not applied.
    type_into("keys.start", "99999");
    s = settled("a wrong start frame is refused", [](const Json& j) { return flag(j, "status_is_warning"); });
    EXPECT_EQ(num(member(s, "keys"), "start"), 500);
    EXPECT_NE(str(s, "status").find("99999"), std::string::npos) << str(s, "status");

    // ---- 2 + 3. switch models with the Model drop-down: f = 30 → 60 → 30 ----
    type_into("keys.start", "1200");
    settled("keys at 1200", [](const Json& j) { return num(member(j, "keys"), "start") == 1200; });
    for (const auto& model : {std::pair{"martial-60.safetensors", 60}, {"martial-30.safetensors", 30}}) {
      // Named copies, not a structured binding: clang 14 (the asan build) cannot capture one.
      const std::string file = model.first;
      const int f = model.second;
      click("inspector.model");
      wait_for("the Model drop-down opens", [](const Json& j) { return str(j, "open_menu") == "model"; }, 10);
      click(std::string("model.") + file);
      s = settled(std::string("model ") + file + " with its f", [&](const Json& j) {
        return str(member(j, "model"), "file") == file && num(member(j, "result"), "frames") == f;
      });
      const Json& keys = member(s, "keys");
      EXPECT_EQ(num(keys, "frames"), f);
      EXPECT_EQ(num(keys, "end"), 1200 + f - 1) << "the end key did not follow start + f - 1";
      EXPECT_EQ(num(member(s, "result"), "artn_plus_index"), num(member(s, "model"), "artn_plus_index"))
          << "ARTN+ does not use the model's index";
      EXPECT_EQ(str(s, "length_warning"), "");
      expect_bodies_inside_panes(s, screenshot(std::string("model-") + file));
    }

    // ---- Help: every shortcut, and what the model is (each window closed by its X) ----
    {
      auto close_window = [&](const std::string& name) {
        const Rect w = control(state(), "window." + name);
        click_at(static_cast<int>(w.right()) - 12, static_cast<int>(w.y) + 9);
        settled(name + " closed", [&](const Json& j) { return member(j, "controls").find("window." + name) == nullptr; });
      };
      click("menu.Help");
      click("menu.Help.Keyboard shortcuts");
      s = settled("the shortcuts window", [](const Json& j) { return member(j, "controls").find("window.Shortcuts") != nullptr; });
      EXPECT_NE(member(s, "controls").find("shortcut.Ctrl+Shift+Z"), nullptr);
      screenshot("help-shortcuts");
      close_window("Shortcuts");
      click("menu.Help");
      click("menu.Help.About");
      settled("the About window", [](const Json& j) { return member(j, "controls").find("window.About") != nullptr; });
      screenshot("help-about");
      close_window("About");
    }

    // ---- 5. the layout follows the window: resize to the whole 1600x900 screen ----
    {
      xdo({"windowsize", window_id, std::to_string(kScreenWidth), std::to_string(kScreenHeight)});
      s = settled("the window is 1600x900", [](const Json& j) {
        return num(member(j, "display"), "width") == kScreenWidth && num(member(j, "display"), "height") == kScreenHeight;
      });
      const Rect inspector = control(s, "window.Inspector"), timeline = control(s, "window.Timeline"),
                 errors = control(s, "window.Errors");
      const Rect panes = rect_of(member(member(s, "layout"), "panes"));
      const Rect bar = rect_of(member(member(s, "layout"), "status_bar"));
      EXPECT_NEAR(bar.bottom(), kScreenHeight, 1);
      EXPECT_NEAR(bar.width, kScreenWidth, 1);
      EXPECT_NEAR(inspector.bottom(), bar.y, 1);
      EXPECT_NEAR(timeline.x, inspector.right(), 1);
      EXPECT_NEAR(timeline.right(), kScreenWidth, 1) << "the Timeline kept its old width";
      EXPECT_NEAR(errors.right(), kScreenWidth, 1) << "the Errors panel kept its old width";
      EXPECT_NEAR(errors.bottom(), bar.y, 1) << "the Errors panel kept its old place";
      EXPECT_NEAR(timeline.bottom(), errors.y, 1);
      EXPECT_NEAR(panes.bottom(), timeline.y, 1);
      EXPECT_NEAR(panes.right(), kScreenWidth, 1);
      for (const Json& p : member(s, "panes").as_array()) EXPECT_LE(rect_of(p).bottom(), timeline.y + 1);
      expect_bodies_inside_panes(s, screenshot("resized-1600x900"));
    }

    // ---- pick a joint (click it), rotate it with the gizmo ----
    const Project before_rotate = document(state());
    {
      const Rect elbow = control(state(), "joint.rForeArm");
      click_at(elbow.cx(), elbow.cy());
      s = settled("rForeArm selected", [](const Json& j) { return str(j, "selected_joint") == "rForeArm"; });
      const Rect ring = wait_control("ring.z");
      const Rect centre = control(s, "joint.rForeArm");
      screenshot("joint-picked");
      // Drag along the ring: a third of a turn about the joint, in small steps.
      move(ring.cx(), ring.cy());
      xdo({"sleep", "0.1", "mousedown", "1", "sleep", "0.1"});
      const double a0 = std::atan2(ring.y - centre.y, ring.x - centre.x), radius = std::hypot(ring.x - centre.x, ring.y - centre.y);
      for (int i = 1; i <= 12; ++i) {
        const double a = a0 + 0.1 * i;
        move(static_cast<int>(centre.x + radius * std::cos(a)), static_cast<int>(centre.y + radius * std::sin(a)));
        xdo({"sleep", "0.05"});
      }
      xdo({"mouseup", "1", "sleep", "0.1"});
      s = settled("the gizmo drag is one undo step", [](const Json& j) {
        return flag(member(j, "keys"), "edited") && str(member(j, "undo"), "label") == "rotate rForeArm";
      });
      screenshot("joint-rotated");
    }
    const Project rotated = document(s);
    // The click picks the nearer key's joint (here, with 04.bvh's keys, the start key's).
    EXPECT_FALSE(rotated.keys.first.isApprox(before_rotate.keys.first) && rotated.keys.last.isApprox(before_rotate.keys.last))
        << "the gizmo drag did not move a key";

    // ---- undo, redo ----
    key("ctrl+z");
    s = settled("undo", [](const Json& j) { return flag(member(j, "undo"), "can_redo"); });
    EXPECT_TRUE(document(s).keys == before_rotate.keys) << "undo did not restore the keys before the drag";
    screenshot("undone");
    key("ctrl+shift+z");
    s = settled("redo", [](const Json& j) { return !flag(member(j, "undo"), "can_redo"); });
    EXPECT_TRUE(document(s).keys == rotated.keys) << "redo did not bring the drag back";

    // ---- save the project, change the keys, reopen it ----
    const fs::path project = work / "projects" / "first-minute.json";
    {
      click("menu.File");
      click("menu.File.Save project as...");
      s = wait_for("the save browser opens", [](const Json& j) { return flag(member(j, "browser"), "open"); });
      // Saving starts in the documents folder (this HOME has none: HOME itself), not in the data.
      EXPECT_EQ(str(member(s, "browser"), "title"), "Save project as");
      EXPECT_EQ(fs::path(str(member(s, "browser"), "folder")), home);
      type_into_until("browser.path", (work / "projects").string(), "the projects folder",
                      [&](const Json& j) { return fs::path(str(member(j, "browser"), "folder")) == work / "projects"; });
      type_into("browser.file_name", "first-minute.json");
      s = settled("the project is saved", [&](const Json& j) { return str(j, "project_path") == project.string(); });
      auto saved = read_project(project);
      ASSERT_TRUE(saved.is_ok()) << saved.message();
      EXPECT_TRUE(saved->keys == rotated.keys);
      EXPECT_EQ(saved->model.filename(), "martial-30.safetensors");
      screenshot("project-saved");
    }
    type_into("keys.start", "300");
    settled("other keys", [](const Json& j) { return num(member(j, "keys"), "start") == 300; });
    {
      click("menu.File");
      click("menu.File.Open project...");
      wait_for("the open browser opens", [](const Json& j) { return flag(member(j, "browser"), "open"); });
      // The folder in the path field, then the keyboard: Down picks the only project, Enter opens it.
      type_into_until("browser.path", project.parent_path().string(), "the projects folder",
                      [&](const Json& j) { return fs::path(str(member(j, "browser"), "folder")) == work / "projects"; });
      wait_control("browser.entry.first-minute.json");
      key("Down");
      screenshot("browser-project-picked");
      key("Return");
      s = settled("the project is open again", [&](const Json& j) {
        return !flag(member(j, "browser"), "open") && num(member(j, "keys"), "start") == 1200;
      });
      EXPECT_TRUE(document(s).keys == rotated.keys) << "the reopened project's keys differ from the saved ones";
      EXPECT_FALSE(flag(member(s, "undo"), "can_undo")) << "undo would leave the opened project";
      screenshot("project-reopened");
    }

    // ---- 6. idle: paused, nothing dragged or generating, the studio sleeps ----
    {
      move(kScreenWidth - 5, kScreenHeight - 5);
      s = settled("idle");
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      const double frames_before = num(state(), "frames_drawn");
      std::this_thread::sleep_for(std::chrono::seconds(3));
      const double drawn = num(state(), "frames_drawn") - frames_before;
      EXPECT_LE(drawn, 3 * kIdleFramesPerSecondMax) << "the idle studio drew " << drawn << " frames in 3 s";
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "stopped at: " << e.what() << "\nstudio log:\n" << studio_log();
  }
}

}  // namespace
