// Building the studio's pane scenes (see panes.hpp).
#include "app/studio/view/panes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <utility>

#include "core/data/motion_quality.hpp"
#include "render/camera.hpp"
#include "render/methods.hpp"
#include "render/onion_skin.hpp"

namespace inbetween::studio {

namespace {

constexpr int kPaneGapPx = 4;
constexpr float kKeyGhostOpacity = 0.16f;
constexpr float kGlyphPx = 12.0f;           // overlay text at scale 2: a 6 px glyph cell, doubled
constexpr float kTitleBandOpacity = 0.8f;
constexpr float kContactMarkRadiusCm = 9.0f;  // the ring under a planted foot
constexpr int kContactMarkSegments = 16;

render::SkeletonDraw single_pose(const Eigen::RowVectorXf& pose, const std::vector<int>& parents, glm::vec4 colour) {
  render::SkeletonDraw d;
  d.poses = JointPositions(pose);
  d.parents = parents;
  d.colour = colour;
  return d;
}

glm::vec4 with_alpha(glm::vec4 c, float a) { return {c.r, c.g, c.b, a}; }

// The methods in pane order (names in core/method.hpp, colours in render/methods.hpp) and
// where a Transition keeps each.
struct PaneMethod {
  Method method;
  JointPositions Transition::*frames;
};
constexpr PaneMethod kPaneMethods[] = {{Method::kInter, &Transition::inter},
                                       {Method::kSlerp, &Transition::slerp},
                                       {Method::kHermite, &Transition::hermite},
                                       {Method::kArtn, &Transition::artn},
                                       {Method::kArtnPlus, &Transition::artn_plus}};
constexpr int kMethodCount = static_cast<int>(std::size(kPaneMethods));

// One pane: its title and colour, and the track it plays (nullptr: not generated yet, or no
// ground truth for a stale result).
struct PaneSlot {
  std::string title;
  glm::vec4 colour;
  const PaneTrack* track;
};

std::vector<PaneSlot> pane_slots(const ViewInput& in) {
  std::vector<PaneSlot> slots;
  const bool ground_truth_pane = in.has_ground_truth || in.ground_truth_note.empty();
  if (ground_truth_pane && !in.has_ground_truth) slots.push_back({method_name(Method::kGroundTruth), render::method_colour(Method::kGroundTruth), nullptr});
  for (const auto& t : in.tracks) slots.push_back({t.label, t.colour, &t});
  // Before the first result: the methods' titles over their keys.
  const int methods_given = static_cast<int>(in.tracks.size()) - (in.has_ground_truth ? 1 : 0);
  for (int m = std::max(0, methods_given); m < kMethodCount; ++m) {
    const Method method = kPaneMethods[m].method;
    slots.push_back({method_name(method), render::method_colour(method), nullptr});
  }
  return slots;
}

}  // namespace

std::vector<PaneTrack> method_tracks(const std::optional<JointPositions>& gt, const Transition& t) {
  std::vector<PaneTrack> out;
  if (gt) out.push_back({method_name(Method::kGroundTruth), render::method_colour(Method::kGroundTruth), *gt});
  for (const PaneMethod& m : kPaneMethods) out.push_back({method_name(m.method), render::method_colour(m.method), t.*m.frames});
  return out;
}

int pane_count(const ViewInput& in) {
  return in.layout == Layout::kOverlay ? 1 : static_cast<int>(pane_slots(in).size());
}

std::vector<render::Viewport> pane_viewports(const render::Viewport& a, Layout layout, int panes) {
  if (layout == Layout::kOverlay || panes <= 1) return {a};
  // Splits `length` px from `start` into n spans with kPaneGapPx between; the last takes the rest.
  auto split = [](int start, int length, int n) {
    std::vector<std::pair<int, int>> spans;  // (start, length) px
    const int each = (length - (n - 1) * kPaneGapPx) / n;
    for (int i = 0; i < n; ++i) {
      const int s = start + i * (each + kPaneGapPx);
      spans.push_back({s, i + 1 == n ? start + length - s : each});
    }
    return spans;
  };
  const int top = (panes + 1) / 2;
  const auto rows = split(a.y, a.height, 2);
  std::vector<render::Viewport> out;
  for (int r = 0; r < 2; ++r)
    for (const auto& [x, w] : split(a.x, a.width, r == 0 ? top : panes - top))
      out.push_back({x, rows[r].first, w, rows[r].second});
  return out;
}

render::OrbitCamera frame_camera(const ViewInput& in, const render::Viewport& pane, float yaw_deg, float pitch_deg) {
  render::FigureInput fig;
  fig.parents = in.parents;
  for (const auto& t : in.tracks) fig.tracks.push_back({t.label, t.colour, t.frames});
  JointPositions keys(2, in.first.size());
  keys.row(0) = in.first, keys.row(1) = in.last;
  fig.tracks.push_back({"keys", {0, 0, 0, 1}, keys});
  fig.yaw_deg = yaw_deg;
  fig.pitch_deg = pitch_deg;
  const float h = static_cast<float>(pane.height);
  const float room = h - kTitleRoomPx - kFrameLabelRoomPx;
  if (room < 0.5f * h) return render::frame_tracks(fig, pane.aspect());  // a tiny pane: all of it
  // Framed for the room between the labels (its aspect), then seen from further away by
  // h / room so that room is what the motion fills, and moved down by half the difference of the
  // two labels' heights so it sits in the middle of the room.
  render::OrbitCamera c = render::frame_tracks(fig, static_cast<float>(pane.width) / room);
  c.distance_cm *= h / room;
  c.pan(0, 0.5f * (kTitleRoomPx - kFrameLabelRoomPx), h);
  return c;
}

std::vector<render::Scene> build_panes(const ViewInput& in) {
  std::vector<render::Scene> panes;
  const std::vector<render::Viewport> viewports = pane_viewports(in.area, in.layout, pane_count(in));
  float floor_cm = 1e9f;
  auto lowest = [&](const Eigen::RowVectorXf& pose) {
    for (Eigen::Index j = 1; j < pose.size(); j += 3) floor_cm = std::min(floor_cm, pose[j]);
  };
  lowest(in.first), lowest(in.last);
  for (const auto& t : in.tracks)
    for (Eigen::Index r = 0; r < t.frames.rows(); ++r) lowest(t.frames.row(r));
  floor_cm -= 2.8f;  // joint radius: feet stand on the floor

  auto base_scene = [&](const render::Viewport& vp) {
    render::Scene s;
    s.viewport = vp;
    s.camera = in.camera;
    s.ground.height_cm = floor_cm;
    s.cache_static = true;
    return s;
  };
  // A ring on the floor under each foot of track `t` planted at frame `f` (row 0 has no speed:
  // the key's contacts are read at row 1 of the track).
  auto add_contact_marks = [&](render::Scene& s, const PaneTrack& t, int f) {
    if (in.feet.empty() || in.fps <= 0 || t.frames.rows() < 2) return;
    for (int j : in.feet)
      if (3 * j + 2 >= t.frames.cols()) return;
    const auto contacts = foot_contacts(t.frames, in.feet, in.fps);
    const int row = std::max(f, 1);
    for (size_t k = 0; k < in.feet.size(); ++k) {
      if (!contacts[row][k]) continue;
      const int j = in.feet[k];
      const glm::vec3 centre{t.frames(f, 3 * j), floor_cm + 0.5f, t.frames(f, 3 * j + 2)};
      render::Polyline2D ring;
      for (int a = 0; a <= kContactMarkSegments; ++a) {
        const float angle = 6.2831853f * static_cast<float>(a) / kContactMarkSegments;
        const glm::vec3 p = render::project_to_pixels(
            s.camera, s.viewport, centre + kContactMarkRadiusCm * glm::vec3(std::cos(angle), 0, std::sin(angle)));
        ring.points_px.push_back({p.x - static_cast<float>(s.viewport.x), p.y - static_cast<float>(s.viewport.y)});
      }
      ring.colour = glm::vec4(glm::vec3(t.colour) * 0.6f, 0.9f);
      ring.width_px = 2.5f;
      s.overlay.lines.push_back(std::move(ring));
    }
  };
  auto add_keys = [&](render::Scene& s, glm::vec4 colour, float opacity) {
    s.skeletons.push_back(single_pose(in.first, in.parents, with_alpha(colour, opacity)));
    s.skeletons.push_back(single_pose(in.last, in.parents, with_alpha(colour, opacity)));
    for (auto& k : s.skeletons) k.shadow = 0;
  };
  // The current pose is `live`; keys and the onion-skin trail are the pane's static layer, which
  // the renderer keeps in an image while only the frame changes (Scene::cache_static): playing
  // and scrubbing redraw one pose per pane. The trail fades in from x_1 to x_f.
  auto add_track = [&](render::Scene& s, const PaneTrack& t, int frame) {
    if (t.frames.rows() == 0) return;
    const int f = std::clamp(frame, 0, static_cast<int>(t.frames.rows()) - 1);
    if (in.onion_skin) {
      render::OnionSkinStyle style;
      style.every = std::max(1, static_cast<int>(t.frames.rows()) / 6);
      s.skeletons.push_back(render::onion_skin(t.frames, in.parents, t.colour, style));
    }
    render::SkeletonDraw d = single_pose(t.frames.row(f), in.parents, t.colour);
    if (f == 0 || f + 1 == t.frames.rows()) d.pose_highlight = {1};
    s.live.push_back(std::move(d));
    add_contact_marks(s, t, f);
  };
  auto frame_label = [&](render::Scene& s, int frames) {
    char text[64];
    std::snprintf(text, sizeof text, "frame %d / %d%s", in.frame + 1, frames, in.stale ? "  (updating)" : "");
    s.overlay.labels.push_back({text, {8.0f, static_cast<float>(s.viewport.height) - 8.0f}, {0.2f, 0.2f, 0.22f, 1.0f},
                                2, render::Anchor::kBottomLeft});
  };
  const int frames = in.tracks.empty() ? 0 : static_cast<int>(in.tracks.front().frames.rows());

  if (in.layout == Layout::kOverlay) {
    render::Scene s = base_scene(viewports[0]);
    add_keys(s, {0.2f, 0.2f, 0.2f, 1}, kKeyGhostOpacity);
    for (const auto& t : in.tracks) add_track(s, t, in.frame);
    float x = 10;
    for (const auto& t : in.tracks) {
      s.overlay.labels.push_back({t.label, {x, 10.0f}, t.colour, 2, render::Anchor::kTopLeft});
      x += 12.0f * static_cast<float>(t.label.size() + 2);
    }
    frame_label(s, frames);
    panes.push_back(std::move(s));
    return panes;
  }

  // One pane per slot: ground truth (when the keys have one), INTER, HERMITE, ARTN, ARTN+.
  const std::vector<PaneSlot> slots = pane_slots(in);
  for (size_t p = 0; p < slots.size(); ++p) {
    const PaneSlot& slot = slots[p];
    render::Scene s = base_scene(viewports[p]);
    add_keys(s, slot.colour, kKeyGhostOpacity);
    if (slot.track) add_track(s, *slot.track, in.frame);
    std::string title = slot.title;
    if (slot.track && slot.title == method_name(Method::kArtnPlus) && in.artn_plus_index > 0) {
      // The longest form that fits the pane (a narrow window has narrow panes).
      const float room = static_cast<float>(s.viewport.width) - 16;
      const std::string index = std::to_string(in.artn_plus_index);
      for (const std::string& t : {title + "  (index " + index + ")", title + " (" + index + ")", title})
        if (kGlyphPx * static_cast<float>(t.size()) <= room || t == title) {
          title = t;
          break;
        }
    }
    const float centre = static_cast<float>(s.viewport.width) / 2;
    s.overlay.labels.push_back({title, {centre, 10.0f}, slot.colour, 2, render::Anchor::kTopCentre});
    std::string note;
    if (!slot.track) note = in.tracks.empty() || in.stale ? "generating..." : "no ground truth for these keys";
    else if (slot.track->frames.rows() == 0) note = in.empty_track_note.empty() ? "not available" : in.empty_track_note;
    if (!note.empty()) s.overlay.labels.push_back({note, {centre, 34.0f}, {0.35f, 0.35f, 0.38f, 1}, 2, render::Anchor::kTopCentre});
    // A band of the sky's colour behind the titles: a body zoomed in or standing tall does not
    // run through them.
    const float text_w = kGlyphPx * static_cast<float>(std::max(title.size(), note.size()));
    const float band_bottom = note.empty() ? 32.0f : 56.0f;
    s.overlay.rects.push_back({{centre - text_w / 2 - 8, 4.0f}, {centre + text_w / 2 + 8, band_bottom},
                               {s.background_top.r, s.background_top.g, s.background_top.b, kTitleBandOpacity}});
    frame_label(s, frames);
    panes.push_back(std::move(s));
  }
  return panes;
}

}  // namespace inbetween::studio
