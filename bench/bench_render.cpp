// Renderer speed in OSMesa (llvmpipe, software): four skeletons with 60-frame onion skins at
// 1280x720 (targets: >= 60 fps) and a 60-frame film strip written to PNG (target: <= 1 s).
// Onion skins are timed drawn in full every frame (with a still camera the renderer copies each
// pane's sky and floor from its backdrop image; every skeleton, ghost and shadow is drawn), the
// same with the camera orbiting (everything drawn), and with Scene::cache_static under a moving
// current pose both when the cache holds (scrubbing) and when the camera orbits every frame (the
// content changes every frame, so the panes are drawn in full). Prints ratios against a peer (4
// single poses) measured in the same run, in slices taken in turns with each case's: this host's
// speed drifts within seconds, and a peer timed once at the start says little about a case timed
// a minute later. Not a test.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/data/dataset.hpp"
#include "core/inter.hpp"
#include "render/figures.hpp"
#include "render/methods.hpp"
#include "render/offscreen/osmesa_context.hpp"
#include "bench/cpu_report.hpp"

namespace {

// The figures' order, left to right: ground truth, INTER, ARTN, ARTN+.
constexpr inbetween::Method kFigureMethods[] = {inbetween::Method::kGroundTruth, inbetween::Method::kInter,
                                                inbetween::Method::kArtn, inbetween::Method::kArtnPlus};

using namespace inbetween;
using namespace inbetween::render;
using Clock = std::chrono::steady_clock;

constexpr int kWidth = 1280, kHeight = 720;
constexpr int kTransitionFrames = 60;
constexpr double kTargetFps = 60.0;
constexpr double kTargetStripSeconds = 1.0;
constexpr int kSlices = 5;             // each case and the peer take turns this many times
constexpr double kSliceSeconds = 0.4;  // each turn runs at least this long

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Four method tracks of one 60-frame transition: real data when present, else a synthetic walk.
FigureInput make_input() {
  FigureInput input;
  input.parents = cmu_aclstm_22_names().parents;
  JointPositions gt;
  const auto file = std::filesystem::path(INBETWEEN_TEST_DATA_DIR) / "martial" / "03.bvh";
  if (auto clips = load_clips({file}, cmu_aclstm_22_names())) {
    gt = clips->front().positions.middleRows(840, kTransitionFrames);
    std::printf("data: %s frames 840..%d\n", file.c_str(), 840 + kTransitionFrames - 1);
  } else {
    gt.resize(kTransitionFrames, 66);
    for (int t = 0; t < kTransitionFrames; ++t)
      for (int j = 0; j < 22; ++j) {
        gt(t, 3 * j) = static_cast<float>(j % 5) * 8.0f + 3.0f * static_cast<float>(t);
        gt(t, 3 * j + 1) = 10.0f + 7.0f * static_cast<float>(j);
        gt(t, 3 * j + 2) = static_cast<float>(j % 3) * 6.0f;
      }
    std::printf("data: synthetic (real data not found at %s)\n", file.c_str());
  }
  const JointPositions inter = interpolate_linear(gt.row(0), gt.row(kTransitionFrames - 1), kTransitionFrames);
  // ARTN / ARTN+ stand-ins with the same amount of geometry (speed does not depend on the values).
  const JointPositions artn = 0.5f * (gt + inter), artn_plus = 0.25f * gt + 0.75f * inter;
  const JointPositions* motions[] = {&gt, &inter, &artn, &artn_plus};
  for (int m = 0; m < 4; ++m)
    input.tracks.push_back({std::string(method_name(kFigureMethods[m])), method_colour(kFigureMethods[m]), *motions[m]});
  return input;
}

struct Speed {
  int frames = 0;
  double seconds = 0;      // wall clock
  double cpu_seconds = 0;  // process CPU time (all llvmpipe threads)
  double fps() const { return frames / seconds; }
  double cpu_ms_per_frame() const { return 1000.0 * cpu_seconds / frames; }
  void add(const Speed& s) { frames += s.frames, seconds += s.seconds, cpu_seconds += s.cpu_seconds; }
};

// What changes between frames: frame i of the run shows this current pose / camera.
using Step = std::function<void(Figure&, int frame)>;

// One slice: `figure` drawn repeatedly for kSliceSeconds (glFinish each frame, no read-back),
// `step` applied before each frame with the running frame number `frame`. CPU time is kept too
// because the machine is shared: wall time alone also measures the neighbours.
Speed measure_slice(Renderer& renderer, Figure& figure, const Step& step, int& frame, FrameStats* out_stats) {
  for (int warm = 0; warm < 2; ++warm) step(figure, frame++), (void)draw_figure(renderer, figure);
  glFinish();
  Speed s;
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  do {
    step(figure, frame++);
    (void)draw_figure(renderer, figure);
    glFinish();
    ++s.frames;
  } while (seconds_since(t0) < kSliceSeconds);
  s.cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  s.seconds = seconds_since(t0);
  *out_stats = renderer.stats();
  return s;
}

// 2x2 panes sharing one camera (the studio's layout), one method each, or one pane with all four.
// With `current_pose`, each method's current pose is a live opaque skeleton (set by the Step).
Figure onion_figure(const FigureInput& input, int every, bool four_panes, bool current_pose, bool cache) {
  Figure figure;
  figure.width = kWidth;
  figure.height = kHeight;
  OnionSkinStyle style;
  style.every = every;
  const std::vector<Viewport> viewports = four_panes ? grid_viewports(kWidth, kHeight, 2, 2, 4, 0)
                                                     : std::vector<Viewport>{{0, 0, kWidth, kHeight}};
  const OrbitCamera camera = frame_tracks(input, viewports.front().aspect());
  const float floor = floor_height_cm(input);
  for (size_t m = 0; m < input.tracks.size(); ++m) {
    if (four_panes || m == 0) {
      figure.panes.emplace_back();
      figure.panes.back().viewport = viewports[four_panes ? m : 0];
      figure.panes.back().camera = camera;
      figure.panes.back().ground.height_cm = floor;
      figure.panes.back().cache_static = cache;
    }
    const Track& track = input.tracks[m];
    if (every > 0) {
      figure.panes.back().skeletons.push_back(onion_skin(track.frames, input.parents, track.colour, style));
      if (current_pose) {
        SkeletonDraw pose;
        pose.poses = track.frames.row(0);
        pose.parents = input.parents;
        pose.colour = track.colour;
        figure.panes.back().live.push_back(pose);
      }
    } else {  // the peer: one opaque pose per method
      SkeletonDraw pose;
      pose.poses = track.frames.row(kTransitionFrames / 2);
      pose.parents = input.parents;
      pose.colour = track.colour;
      figure.panes.back().skeletons.push_back(pose);
    }
  }
  return figure;
}

}  // namespace

int main(int argc, char** argv) {
  inbetween::bench::print_cpu_report();
  // Optional arguments: run only the cases whose name contains the first (the film strip runs
  // with none); write each case's last frame as PNG into the folder named by the second.
  const std::string only = argc > 1 ? argv[1] : "";
  const std::string png_folder = argc > 2 ? argv[2] : "";
  if (!png_folder.empty() && !std::filesystem::is_directory(png_folder)) {
    std::fprintf(stderr, "bench_render: %s: no such folder (for the PNGs)\n", png_folder.c_str());
    return 2;
  }
  auto context = OffscreenContext::create(kWidth, kHeight);
  if (!context) {
    std::fprintf(stderr, "bench_render: %s\n", context.message().c_str());
    return 1;
  }
  auto renderer = Renderer::create();
  auto peer_renderer = Renderer::create();  // its own, so the cases' images never evict the peer's
  if (!renderer || !peer_renderer) {
    std::fprintf(stderr, "bench_render: %s\n", (renderer ? peer_renderer : renderer).message().c_str());
    return 1;
  }
  std::printf("GL: %s | %s, MSAA %dx, %dx%d\n", reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
              reinterpret_cast<const char*>(glGetString(GL_VERSION)), renderer->msaa_samples(), kWidth, kHeight);
  const FigureInput input = make_input();

  struct Case {
    const char* name;
    int every;  // a ghost every k-th frame (onion_figure's 0 = single poses builds the peer)
    bool four_panes;
    bool current_pose = false;  // a live opaque pose per method, moving one frame per frame
    bool cache = false;         // Scene::cache_static
    bool orbit = false;         // the camera turns 1 degree every frame (no cache can hold)
  };
  const Case cases[] = {
      {"4 onion skins, every frame (60 ghosts each), 2x2 panes", 1, true},
      {"  same, camera orbits every frame (backdrop drawn too)", 1, true, false, false, true},
      {"4 onion skins, every frame, one pane", 1, false},
      {"  same, camera orbits every frame", 1, false, false, false, true},
      {"4 onion skins, every 5th frame (13 ghosts each), 2x2 panes", 5, true},
      {"4 onion skins + moving current pose, 2x2, no cache", 1, true, true, false, false},
      {"  same, cached, steady (scrubbing/playing)", 1, true, true, true, false},
      {"  same, cached, camera orbits every frame (drawn in full)", 1, true, true, true, true},
      {"  same, cached, one pane, steady", 1, false, true, true, false},
      {"  same, cached, one pane, orbiting (drawn in full)", 1, false, true, true, true}};
  Figure peer = onion_figure(input, 0, true, false, false);
  const Step still = [](Figure&, int) {};
  int peer_frame = 0;
  std::printf("peer: 4 single poses, 2x2 panes, timed in %d turns of %.1f s with each case's own\n", kSlices,
              kSliceSeconds);
  bool ok = true;
  for (const Case& c : cases) {
    if (!only.empty() && std::string(c.name).find(only) == std::string::npos) continue;
    FrameStats stats;
    Figure figure = onion_figure(input, c.every, c.four_panes, c.current_pose, c.cache);
    const float yaw0 = figure.panes.front().camera.yaw_deg;
    const Step step = [&](Figure& f, int frame) {
      for (size_t p = 0; p < f.panes.size(); ++p) {
        Scene& pane = f.panes[p];
        if (c.orbit) pane.camera.yaw_deg = yaw0 + static_cast<float>(frame);
        for (size_t k = 0; k < pane.live.size(); ++k)
          pane.live[k].poses = input.tracks[c.four_panes ? p : k].frames.row(frame % kTransitionFrames);
      }
    };
    Speed speed, peer_speed;
    FrameStats peer_stats;
    int frame = 0;
    for (int slice = 0; slice < kSlices; ++slice) {
      peer_speed.add(measure_slice(*peer_renderer, peer, still, peer_frame, &peer_stats));
      speed.add(measure_slice(*renderer, figure, step, frame, &stats));
    }
    if (!png_folder.empty()) {
      const std::string path = png_folder + "/case" + std::to_string(&c - cases) + ".png";
      if (Status s = write_png(context->read_pixels(), path); !s) return std::fprintf(stderr, "%s\n", s.message().c_str()), 1;
      std::printf("wrote %s\n", path.c_str());
    }
    const bool meets = speed.fps() >= kTargetFps;
    ok = ok && meets;
    char cache[64] = "";
    if (c.cache) std::snprintf(cache, sizeof cache, "  cache %d hit %d miss", stats.cache_hits, stats.cache_misses);
    else std::snprintf(cache, sizeof cache, "  backdrop %d of %d copied", stats.backdrop_hits, stats.panes);
    std::printf("%-60s %6.1f fps (%5.1f ms wall, %5.1f ms CPU)  %5ld impostors%s  peer %5.1f fps  x%.2f of peer%s\n",
                c.name, speed.fps(), 1000.0 / speed.fps(), speed.cpu_ms_per_frame(), stats.instances, cache,
                peer_speed.fps(), speed.fps() / peer_speed.fps(), meets ? "  [>= 60 fps met]" : "  [>= 60 fps MISSED]");
  }

  if (!only.empty()) return ok ? 0 : 1;

  // Film strip: 60 tiles (every frame), ground truth, 10 per row; build + draw + read + PNG.
  OnionSkinStyle every_frame;
  every_frame.every = 1;
  FigureInput strip_input = input;
  strip_input.tracks.resize(1);
  const std::string png = (std::filesystem::temp_directory_path() / "bench_render_strip.png").string();
  double best = 1e9, draw_s = 0, read_s = 0, write_s = 0;
  int width = 0, height = 0;
  for (int run = 0; run < 3; ++run) {
    const auto t0 = Clock::now();
    const Figure strip = strip_figure(strip_input, onion_skin_frames(kTransitionFrames, every_frame), 10, 180, 240);
    if (Status s = context->resize(strip.width, strip.height); !s) return std::fprintf(stderr, "%s\n", s.message().c_str()), 1;
    (void)draw_figure(*renderer, strip);
    glFinish();
    const double t_draw = seconds_since(t0);
    const Image image = context->read_pixels();
    const double t_read = seconds_since(t0);
    if (Status s = write_png(image, png); !s) return std::fprintf(stderr, "%s\n", s.message().c_str()), 1;
    const double total = seconds_since(t0);
    if (total < best) {
      best = total;
      draw_s = t_draw;
      read_s = t_read - t_draw;
      write_s = total - t_read;
      width = image.width;
      height = image.height;
    }
  }
  const bool strip_ok = best <= kTargetStripSeconds;
  ok = ok && strip_ok;
  std::printf("film strip, 60 tiles %dx%d: %.3f s (draw %.3f, read %.3f, PNG %.3f)  x%.2f of the 1 s target%s -> %s\n",
              width, height, best, draw_s, read_s, write_s, best / kTargetStripSeconds,
              strip_ok ? "  [met]" : "  [MISSED]", png.c_str());
  return ok ? 0 : 1;
}
