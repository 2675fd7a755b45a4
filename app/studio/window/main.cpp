// inbetween-studio: the GLFW + Dear ImGui authoring window. Setup, then a loop of poll events →
// new frame → build UI → render (panes through inbetween::render, then ImGui) → swap, then
// teardown in reverse order. Without a display it hands over to the offscreen fallback.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <unistd.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/studio/state/project_file.hpp"
#include "app/studio/view/panes.hpp"
#include "app/studio/window/app.hpp"
#include "app/studio/window/bench_harness.hpp"
#include "app/studio/window/frame.hpp"
#include "app/studio/window/panels.hpp"
#include "app/studio/window/viewport.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"

namespace fs = std::filesystem;
using namespace inbetween;
using namespace inbetween::studio;

namespace {

void glfw_error(int code, const char* text) { std::fprintf(stderr, "inbetween-studio: GLFW error %d: %s\n", code, text); }

// When the studio has nothing to do it sleeps in glfwWaitEventsTimeout. Every input callback
// counts an event, so the loop knows whether it woke for input (draw a few frames: ImGui settles
// hover and click state over two or three) or for the timeout (no frame, only the autosave check;
// one frame while a text field blinks its cursor).
constexpr double kIdleWakeS = 1.0;       // nothing typed in: wake once a second
constexpr double kTextCursorWakeS = 0.5;  // a text field has the keyboard: its cursor blinks
constexpr int kSettleFrames = 3;
// A popup, menu or window that opens places itself over its first frames (measure, then move).
constexpr int kOpeningFrames = 4;

App& app_of(GLFWwindow* window) { return *static_cast<App*>(glfwGetWindowUserPointer(window)); }

void on_key(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
  ++app_of(window).input_events;
  if (action == GLFW_RELEASE) return;
  app_of(window).key_presses.push_back({key, mods});
}

void on_drop(GLFWwindow* window, int count, const char** paths) {
  App& app = app_of(window);
  ++app.input_events;
  for (int i = 0; i < count; ++i) app.dropped_paths.emplace_back(paths[i]);
}

void on_mouse_button(GLFWwindow* w, int, int, int) { ++app_of(w).input_events; }
void on_scroll(GLFWwindow* w, double, double) { ++app_of(w).input_events; }
void on_char(GLFWwindow* w, unsigned int) { ++app_of(w).input_events; }
void on_cursor_pos(GLFWwindow* w, double, double) { ++app_of(w).input_events; }
void on_cursor_enter(GLFWwindow* w, int) { ++app_of(w).input_events; }
void on_focus(GLFWwindow* w, int) { ++app_of(w).input_events; }
void on_size(GLFWwindow* w, int, int) { ++app_of(w).input_events; }
void on_refresh(GLFWwindow* w) { ++app_of(w).input_events; }

// No display: run inbetween-studio-offscreen (next to this binary, linked with OSMesa) with the
// same flags, so the side-by-side comparison is still written as a PNG.
int offscreen_fallback(int argc, char** argv, const StudioOptions& o) {
  std::fprintf(stderr, "inbetween-studio: no display (could not open a window); writing the side-by-side comparison "
                       "offscreen instead.\n");
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path helper = exe.parent_path() / "inbetween-studio-offscreen";
  if (ec || !fs::exists(helper)) {
    std::fprintf(stderr, "inbetween-studio: the offscreen renderer %s is missing\n", helper.string().c_str());
    return 1;
  }
  std::vector<std::string> args{helper.string()};
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  if (o.screenshot.empty()) args.insert(args.end(), {"--screenshot", default_picture_path("inbetween-studio.png").string()});
  std::vector<char*> c_args;
  for (auto& a : args) c_args.push_back(a.data());
  c_args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    execv(c_args[0], c_args.data());
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0) return 1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  auto parsed = parse_studio_options(args);
  if (!parsed) {
    std::fprintf(stderr, "inbetween-studio: %s\n", parsed.message().c_str());
    return 2;
  }
  if (parsed->help) {
    std::fputs(studio_help().c_str(), stdout);
    return 0;
  }
  const StudioOptions options = *parsed;

  // ---- setup ----
  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) return offscreen_fallback(argc, argv, options);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(options.width, options.height, "Inbetween Studio", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    return offscreen_fallback(argc, argv, options);
  }
  glfwMakeContextCurrent(window);
  const bool timed = options.bench || options.exit_after_frames > 0;
  glfwSwapInterval(timed ? 0 : 1);

  auto app = std::make_unique<App>();
  app->options = options;
  if (Status s = start_session(*app); !s) {
    std::fprintf(stderr, "inbetween-studio: %s\n", s.message().c_str());
    glfwDestroyWindow(window);
    glfwTerminate();
    return 1;
  }
  if (!options.screenshot.empty()) {
    app->state.playback.playing = false;
    app->state.playback.frame = app->state.keys().frames / 2;
  }
  glfwSetWindowUserPointer(window, app.get());
  // Installed before ImGui's backend, which chains to the ones it replaces (key, mouse button,
  // scroll, char, focus, cursor enter) and leaves the others alone.
  glfwSetDropCallback(window, on_drop);
  glfwSetKeyCallback(window, on_key);
  glfwSetMouseButtonCallback(window, on_mouse_button);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetCharCallback(window, on_char);
  glfwSetCursorPosCallback(window, on_cursor_pos);
  glfwSetCursorEnterCallback(window, on_cursor_enter);
  glfwSetWindowFocusCallback(window, on_focus);
  glfwSetFramebufferSizeCallback(window, on_size);
  glfwSetWindowRefreshCallback(window, on_refresh);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = app->imgui_ini_path.empty() ? nullptr : app->imgui_ini_path.c_str();
  ImGui::StyleColorsLight();
  ImGui::GetStyle().WindowRounding = 0;
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  auto renderer = render::Renderer::create();
  if (!renderer) {
    std::fprintf(stderr, "inbetween-studio: %s\n", renderer.message().c_str());
    ImGui_ImplOpenGL3_Shutdown(), ImGui_ImplGlfw_Shutdown(), ImGui::DestroyContext();
    glfwDestroyWindow(window), glfwTerminate();
    return 1;
  }
  // A finished generation wakes the idle wait, so the exact result after a drag is drawn at once.
  app->worker.set_on_finished([] { glfwPostEmptyEvent(); });

  // ---- loop ----
  int frame_number = 0, exit_code = 0;
  bool running = true;
  BenchHarness bench;
  auto last = std::chrono::steady_clock::now();
  const auto started = last;
  bool busy = true;  // the last frame left something to do (see the end of the loop)
  int settle_frames = kSettleFrames;
  std::string last_report, last_opened;
  while (running && !glfwWindowShouldClose(window)) {
    if (timed || busy || settle_frames > 0) {
      glfwPollEvents();
      settle_frames = std::max(0, settle_frames - 1);
    } else {
      // Idle: nothing plays, is dragged or is being generated. Sleep until input or the timeout.
      const std::uint64_t before = app->input_events;
      glfwWaitEventsTimeout(io.WantTextInput ? kTextCursorWakeS : kIdleWakeS);
      if (app->input_events == before && !io.WantTextInput) {
        // Woken by the timeout alone: nothing on screen changes, only the autosave may be due.
        autosave(*app, false);
        continue;
      }
      settle_frames = app->input_events != before ? kSettleFrames : 0;
    }
    const auto frame_started = std::chrono::steady_clock::now();
    for (const std::string& p : app->dropped_paths) open_path(*app, p);
    app->dropped_paths.clear();

    const auto now = frame_started;
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    app->state.playback.advance(dt, app->state.model()->info.fps, app->state.keys().frames);
    update_generation(*app);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    app->controls.clear();
    running = draw_menu_bar(*app);
    app->layout = dock_layout(io.DisplaySize.x, io.DisplaySize.y, app->layout.menu_bar.height, app->dock, ImGui::GetFrameHeight());
    const float fb_scale = io.DisplayFramebufferScale.x;
    const PanelRect& area = app->layout.panes;
    app->pane_area = {static_cast<int>(area.x * fb_scale), static_cast<int>(area.y * fb_scale),
                      static_cast<int>(area.width * fb_scale), static_cast<int>(area.height * fb_scale)};
    draw_inspector(*app);
    draw_timeline(*app);
    draw_error_panel(*app);
    draw_file_browser(*app);
    draw_settings(*app);
    draw_export_window(*app);
    draw_messages(*app);
    draw_status_bar(*app);
    draw_help_windows(*app);
    handle_shortcuts(*app);
    handle_viewport_input(*app);
    app->key_presses.clear();
    follow_keys(*app);
    const ViewInput view = view_input(*app);
    draw_viewport_gizmos(*app);
    ImGui::Render();

    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    std::vector<render::Scene> panes;
    if (fb_w > 0 && fb_h > 0) {
      if (Status s = renderer->begin_frame(fb_w, fb_h, {0.93f, 0.93f, 0.92f}); !s) {
        app->status = s.message();
      } else {
        panes = build_panes(view);
        for (const auto& pane : panes) renderer->draw(pane);
        renderer->end_frame();
        if (!options.screenshot.empty() && frame_number + 1 >= options.exit_after_frames && !view.stale) {
          std::vector<std::string> titles;
          for (const auto& p : panes) titles.push_back(p.overlay.labels.empty() ? "" : p.overlay.labels.front().text);
          const float sc = io.DisplayFramebufferScale.x;
          const render::Viewport plot{static_cast<int>(app->error_plot.x * sc), static_cast<int>(app->error_plot.y * sc),
                                      static_cast<int>(app->error_plot.width * sc), static_cast<int>(app->error_plot.height * sc)};
          if (Status s = write_layout(options.screenshot + ".layout.json", panes, titles, plot); !s)
            std::fprintf(stderr, "inbetween-studio: %s\n", s.message().c_str());
        }
      }
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }

    // Screenshot: the menu / F12 any time; the flag once the keys' result is drawn.
    const bool flag_shot = !options.screenshot.empty() && frame_number + 1 >= options.exit_after_frames && !view.stale;
    if (app->want_screenshot || flag_shot) {
      auto path = flag_shot ? Result<fs::path>(fs::path(options.screenshot)) : next_screenshot_path(*app);
      Status written = path ? render::write_png(render::read_framebuffer(0, fb_w, fb_h), path->string()) : path.status();
      if (!written) {
        app->status = "Screenshot failed: " + written.message(), app->status_is_warning = true;
        if (flag_shot) exit_code = 1;
      } else {
        app->status = "Screenshot saved to " + path->string(), app->status_is_warning = false;
        app->last_screenshot = path->string();
        std::printf("%s\n", path->c_str());
        std::fflush(stdout);
      }
      app->want_screenshot = false;
      if (flag_shot) running = false;
    }
    glfwSwapBuffers(window);
    autosave(*app, false);
    ++frame_number;
    ++app->frames_drawn;
    const double work_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_started).count();
    app->frame_ms = app->frame_ms == 0 ? work_ms : 0.9 * app->frame_ms + 0.1 * work_ms;

    // What opened or closed this frame: give it the frames it takes to settle on screen.
    const std::string opened = app->open_menu + "|" + std::to_string(static_cast<int>(app->browser.purpose)) + "|" +
                               std::to_string(app->show_settings) + "|" + std::to_string(app->show_shortcuts) + "|" +
                               std::to_string(app->show_about) + "|" + std::to_string(app->error_popup.empty());
    if (opened != last_opened) settle_frames = std::max(settle_frames, kOpeningFrames), last_opened = opened;

    // What the next iteration must not sleep through.
    const bool stale = !app->result || app->result->revision != app->state.revision() || app->worker.busy() ||
                       (app->requested_preview && !app->state.dragging());
    busy = app->state.playback.playing || app->drag.kind != ViewportDrag::Kind::kNone || stale || app->reframe ||
           app->want_screenshot || !app->dropped_paths.empty() || (ImGui::IsAnyItemActive() && !io.WantTextInput);

    if (!options.report_state.empty()) {
      Json report = state_report(*app, panes, io.DisplaySize.x, io.DisplaySize.y, io.DisplayFramebufferScale.x);
      report.set("idle", !timed && !busy && settle_frames == 0);  // the next iteration sleeps
      std::string text = write_json_pretty(report) + "\n";
      if (text != last_report) {
        if (Status s = write_text_file_atomic(options.report_state, text); !s)
          std::fprintf(stderr, "inbetween-studio: --report-state: %s\n", s.message().c_str());
        last_report = std::move(text);
      }
    }

    if (options.bench) {
      const double now_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
      running = bench.after_frame(*app, dt, now_ms, view.stale, fb_w, fb_h, pane_count(view));
    } else if (options.exit_after_frames > 0 && options.screenshot.empty() && frame_number >= options.exit_after_frames) {
      running = false;
    } else if (!options.screenshot.empty() && frame_number > options.exit_after_frames + 3000) {
      std::fprintf(stderr, "inbetween-studio: the result never arrived; no screenshot\n");
      exit_code = 1, running = false;
    }
  }

  // ---- teardown (reverse order) ----
  if (!options.bench && options.screenshot.empty()) autosave(*app, true);
  app->worker.set_on_finished({});  // no empty event posted after glfwTerminate
  renderer = Error{"released"};
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return exit_code;
}
