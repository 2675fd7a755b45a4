// Pose, film strip and side-by-side panel figures (see figures.hpp).
#include "render/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "render/font.hpp"

namespace inbetween::render {

namespace {

constexpr int kHeaderPx = kFigureHeaderPx;
constexpr int kGapPx = kFigureGapPx;
constexpr int kLabelScale = 2;   // built-in font magnification
constexpr float kFrameMarginCm = 12.0f;
constexpr float kDefaultYawDeg = 30.0f;
constexpr float kKeyGhostOpacity = 0.2f;
const glm::vec4 kLabelColour{0.15f, 0.15f, 0.17f, 1.0f};

const SkeletonDraw kStyle{};  // default radii

void append_points(const JointPositions& frames, int first_row, int rows, std::vector<glm::vec3>& out) {
  for (int t = first_row; t < first_row + rows; ++t)
    for (Eigen::Index c = 0; c + 2 < frames.cols(); c += 3) out.emplace_back(frames(t, c), frames(t, c + 1), frames(t, c + 2));
}

OrbitCamera base_camera(const FigureInput& input) {
  OrbitCamera camera;
  camera.yaw_deg = input.yaw_deg.value_or(kDefaultYawDeg);
  camera.pitch_deg = input.pitch_deg;
  return camera;
}

SkeletonDraw single_pose(const Track& track, const std::vector<int>& parents, int t, float opacity = 1.0f,
                         bool highlight = false) {
  SkeletonDraw d;
  d.poses = track.frames.row(t);
  d.parents = parents;
  d.colour = track.colour;
  d.colour.a = opacity;
  if (highlight) d.pose_highlight = {1};
  if (opacity < 1.0f) d.shadow = 0.0f;
  return d;
}

constexpr float kSameKeyCm = 1e-2f;  // a frame this close to x_f counts as reaching it

// (2, 3J): x_1 and x_f.
JointPositions key_poses(const FigureInput& input) {
  if (input.keys.rows() == 2) return input.keys;
  JointPositions keys(2, input.tracks.front().frames.cols());
  keys.row(0) = input.tracks.front().frames.row(0);
  keys.row(1) = input.tracks.front().frames.bottomRows(1);
  return keys;
}

// Frame t of a track is a key pose: x_1, or x_f when the track reaches it.
bool is_key(const FigureInput& input, const Track& track, int t) {
  const Eigen::Index last = track.frames.rows() - 1;
  if (t == 0) return true;
  if (t != last) return false;
  return (track.frames.row(last) - key_poses(input).row(1)).cwiseAbs().maxCoeff() < kSameKeyCm;
}

// The keys x_1 and x_f in a track's colour: opaque and highlighted, or faint ghosts.
SkeletonDraw keys_draw(const FigureInput& input, const Track& track, bool ghosts) {
  SkeletonDraw d;
  d.poses = key_poses(input);
  d.parents = input.parents;
  d.colour = track.colour;
  if (ghosts) {
    d.colour.a = kKeyGhostOpacity;
    d.shadow = 0.0f;
  } else {
    d.pose_highlight = {1, 1};
  }
  return d;
}

// The clip frame number shown for row t of `rows` (FigureInput::last_frame).
int clip_frame_at(const FigureInput& input, int t, int rows) {
  if (input.last_frame < 0 || rows < 2) return input.first_frame + t;
  return input.first_frame + static_cast<int>(std::lround(static_cast<double>(t) * (input.last_frame - input.first_frame) / (rows - 1)));
}

std::string frame_label(const FigureInput& input, int t, int frame_count) {
  char text[64];
  std::snprintf(text, sizeof text, "frame %d  t=%d/%d", clip_frame_at(input, t, frame_count), t + 1, frame_count);
  return text;
}

Scene empty_pane(const Viewport& vp, const OrbitCamera& camera, float floor_cm) {
  Scene s;
  s.viewport = vp;
  s.camera = camera;
  s.ground.height_cm = floor_cm;
  s.ghost_resolution = 1.0f;  // still pictures: full-resolution ghosts, depth-tested against the keys
  return s;
}

// The label scale that fits `text` into `width_px` (2, else 1: small panes get small text).
int fitting_scale(const std::string& text, int width_px) {
  return text_width_px(text, kLabelScale) + 16 <= width_px ? kLabelScale : 1;
}

// Label colour for a method: its colour, darkened so light colours read on white.
glm::vec4 text_colour(const glm::vec4& colour) { return {0.75f * glm::vec3(colour), 1.0f}; }

void add_pane_label(Scene& s, const std::string& text) {
  s.overlay.labels.push_back({text, {8.0f, 8.0f}, kLabelColour, fitting_scale(text, s.viewport.width), Anchor::kTopLeft});
}

int frame_count_of(const FigureInput& input) {
  return input.tracks.empty() ? 0 : static_cast<int>(input.tracks.front().frames.rows());
}

}  // namespace

std::vector<Viewport> grid_viewports(int width, int height, int rows, int cols, int gap_px, int header_px) {
  std::vector<Viewport> out;
  if (rows <= 0 || cols <= 0) return out;
  const int pane_w = (width - (cols - 1) * gap_px) / cols;
  const int pane_h = (height - header_px - (rows - 1) * gap_px) / rows;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      out.push_back({c * (pane_w + gap_px), header_px + r * (pane_h + gap_px), pane_w, pane_h});
  return out;
}

float floor_height_cm(const FigureInput& input) {
  float lowest = std::numeric_limits<float>::max();
  for (const Track& track : input.tracks)
    for (Eigen::Index c = 1; c < track.frames.cols(); c += 3) lowest = std::min(lowest, track.frames.col(c).minCoeff());
  return lowest == std::numeric_limits<float>::max() ? 0.0f : lowest - kStyle.joint_radius_cm;
}

OrbitCamera frame_tracks(const FigureInput& input, float aspect) {
  OrbitCamera camera = base_camera(input);
  std::vector<glm::vec3> points;
  for (const Track& track : input.tracks) append_points(track.frames, 0, static_cast<int>(track.frames.rows()), points);
  frame_points(camera, points, aspect, kFrameMarginCm);
  return camera;
}

Figure pose_figure(const FigureInput& input, int t, int width, int height) {
  Figure figure;
  figure.width = width;
  figure.height = height;
  const Viewport vp{0, 0, width, height};
  OrbitCamera camera = base_camera(input);
  std::vector<glm::vec3> points;
  for (const Track& track : input.tracks) append_points(track.frames, t, 1, points);
  frame_points(camera, points, vp.aspect(), kFrameMarginCm);
  Scene pane = empty_pane(vp, camera, floor_height_cm(input));
  for (const Track& track : input.tracks) pane.skeletons.push_back(single_pose(track, input.parents, t));
  add_pane_label(pane, frame_label(input, t, frame_count_of(input)));
  float y = 8.0f + static_cast<float>(text_height_px(kLabelScale) + 8);
  for (const Track& track : input.tracks) {  // legend: one line per track in its colour
    pane.overlay.labels.push_back({track.label, {8.0f, y}, text_colour(track.colour), kLabelScale, Anchor::kTopLeft});
    y += static_cast<float>(text_height_px(kLabelScale) + 6);
  }
  figure.panes.push_back(std::move(pane));
  return figure;
}

Figure strip_figure(const FigureInput& input, const std::vector<int>& frames, int columns, int tile_width,
                    int tile_height) {
  Figure figure;
  const int tracks = static_cast<int>(input.tracks.size());
  const int n = static_cast<int>(frames.size());
  columns = std::clamp(columns, 1, std::max(1, n));
  const int blocks = (n + columns - 1) / columns;
  columns = (n + blocks - 1) / blocks;  // balance the rows: 11 tiles at 10 a row become 6 + 5
  const int block_gap = 3 * kGapPx;
  figure.width = columns * tile_width + (columns - 1) * kGapPx;
  figure.height = blocks * (tracks * tile_height + (tracks - 1) * kGapPx) + (blocks - 1) * block_gap;
  if (n == 0 || tracks == 0) return figure;
  const float floor_cm = floor_height_cm(input);
  const float aspect = static_cast<float>(tile_width) / static_cast<float>(tile_height);

  // One distance for every tile (the largest any single pose needs), targets follow the body.
  std::vector<OrbitCamera> cameras;
  float distance = 0;
  for (int t : frames) {
    OrbitCamera camera = base_camera(input);
    std::vector<glm::vec3> points;
    for (const Track& track : input.tracks) append_points(track.frames, t, 1, points);
    frame_points(camera, points, aspect, kFrameMarginCm);
    distance = std::max(distance, camera.distance_cm);
    cameras.push_back(camera);
  }
  for (int i = 0; i < n; ++i) {
    const int block = i / columns, column = i % columns;
    OrbitCamera camera = cameras[static_cast<size_t>(i)];
    camera.distance_cm = distance;
    for (int k = 0; k < tracks; ++k) {
      const Viewport vp{column * (tile_width + kGapPx),
                        block * (tracks * tile_height + (tracks - 1) * kGapPx + block_gap) + k * (tile_height + kGapPx),
                        tile_width, tile_height};
      Scene pane = empty_pane(vp, camera, floor_cm);
      const int t = frames[static_cast<size_t>(i)];
      const Track& track = input.tracks[static_cast<size_t>(k)];
      pane.skeletons.push_back(single_pose(track, input.parents, t, 1.0f, is_key(input, track, t)));
      char text[32];
      std::snprintf(text, sizeof text, "%d", clip_frame_at(input, t, static_cast<int>(track.frames.rows())));
      pane.overlay.labels.push_back({text, {6.0f, 6.0f}, kLabelColour, fitting_scale(text, tile_width), Anchor::kTopLeft});
      if (column == 0 && tracks > 1)
        pane.overlay.labels.push_back({input.tracks[static_cast<size_t>(k)].label,
                                       {6.0f, static_cast<float>(tile_height - 6)},
                                       text_colour(input.tracks[static_cast<size_t>(k)].colour),
                                       fitting_scale(input.tracks[static_cast<size_t>(k)].label, tile_width),
                                       Anchor::kBottomLeft});
      figure.panes.push_back(std::move(pane));
    }
  }
  return figure;
}

Figure panel_figure(const FigureInput& input, const std::vector<int>& frames, const PanelOptions& options) {
  Figure figure;
  const int cols = static_cast<int>(input.tracks.size());
  const int rows = static_cast<int>(frames.size()) + (options.onion_row ? 1 : 0);
  figure.width = cols * options.pane_width + (cols - 1) * kGapPx;
  figure.height = kHeaderPx + rows * options.pane_height + (rows - 1) * kGapPx;
  if (cols == 0 || rows == 0) return figure;
  const std::vector<Viewport> viewports = grid_viewports(figure.width, figure.height, rows, cols, kGapPx, kHeaderPx);
  const float aspect = static_cast<float>(options.pane_width) / static_cast<float>(options.pane_height);
  const OrbitCamera camera = options.camera.value_or(frame_tracks(input, aspect));
  const float floor_cm = floor_height_cm(input);
  const int frame_count = frame_count_of(input);

  for (int c = 0; c < cols; ++c) {
    const Track& track = input.tracks[static_cast<size_t>(c)];
    const Viewport& top = viewports[static_cast<size_t>(c)];
    figure.overlay.labels.push_back({track.label,
                                     {static_cast<float>(top.x + top.width / 2), static_cast<float>(kHeaderPx / 2)},
                                     text_colour(track.colour), fitting_scale(track.label, top.width), Anchor::kCentre});
  }
  for (int r = 0; r < rows; ++r) {
    const bool onion = options.onion_row && r == 0;
    const int t = onion ? -1 : frames[static_cast<size_t>(r - (options.onion_row ? 1 : 0))];
    for (int c = 0; c < cols; ++c) {
      const Track& track = input.tracks[static_cast<size_t>(c)];
      Scene pane = empty_pane(viewports[static_cast<size_t>(r * cols + c)], camera, floor_cm);
      if (onion) {
        OnionSkinStyle style = options.onion;
        style.highlight_keys = false;  // the given keys are drawn instead, in every column
        SkeletonDraw ghosts = onion_skin(track.frames, input.parents, track.colour, style);
        if (options.onion.highlight_keys) {  // no ghost under a key it would only blur
          ghosts.pose_opacity.front() = 0.0f;
          if (is_key(input, track, frame_count - 1)) ghosts.pose_opacity.back() = 0.0f;
        }
        pane.skeletons.push_back(std::move(ghosts));
        if (options.onion.highlight_keys) pane.skeletons.push_back(keys_draw(input, track, false));
        char text[64];
        std::snprintf(text, sizeof text, "frames %d-%d, every %d", input.first_frame,
                      clip_frame_at(input, frame_count - 1, frame_count), std::max(1, options.onion.every));
        if (c == 0) add_pane_label(pane, text);
      } else {
        if (options.key_ghosts) pane.skeletons.push_back(keys_draw(input, track, true));
        pane.skeletons.push_back(single_pose(track, input.parents, t, 1.0f, is_key(input, track, t)));
        if (c == 0) add_pane_label(pane, frame_label(input, t, frame_count));
      }
      figure.panes.push_back(std::move(pane));
    }
  }
  return figure;
}

Status draw_figure(Renderer& renderer, const Figure& figure, GLuint target_framebuffer) {
  if (Status s = renderer.begin_frame(figure.width, figure.height, figure.clear, target_framebuffer); !s) return s;
  for (const Scene& pane : figure.panes) renderer.draw(pane);
  renderer.draw_overlay(figure.overlay);
  renderer.end_frame();
  return Status::ok();
}

}  // namespace inbetween::render
