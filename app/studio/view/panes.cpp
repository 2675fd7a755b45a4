// Building the studio's pane scenes (see panes.hpp).
#include "app/studio/view/panes.hpp"

#include <algorithm>
#include <cstdio>

#include "render/methods.hpp"
#include "render/onion_skin.hpp"

namespace inbetween::studio {

namespace {

constexpr int kPaneGapPx = 4;
constexpr float kKeyGhostOpacity = 0.16f;

render::SkeletonDraw single_pose(const Eigen::RowVectorXf& pose, const std::vector<int>& parents, glm::vec4 colour) {
  render::SkeletonDraw d;
  d.poses = JointPositions(pose);
  d.parents = parents;
  d.colour = colour;
  return d;
}

glm::vec4 with_alpha(glm::vec4 c, float a) { return {c.r, c.g, c.b, a}; }

}  // namespace

std::vector<PaneTrack> method_tracks(const std::optional<JointPositions>& gt, const Transition& t) {
  std::vector<PaneTrack> out;
  auto style = [](const char* id) { return *render::find_method_style(id); };
  if (gt) out.push_back({"Ground truth", style("gt").colour, *gt});
  out.push_back({"INTER", style("inter").colour, t.inter});
  out.push_back({"ARTN", style("artn").colour, t.artn});
  out.push_back({"ARTN+", style("artn+").colour, t.artn_plus});
  return out;
}

std::vector<render::Viewport> pane_viewports(const render::Viewport& a, Layout layout) {
  if (layout == Layout::kOverlay) return {a};
  const int w = (a.width - kPaneGapPx) / 2, h = (a.height - kPaneGapPx) / 2;
  return {{a.x, a.y, w, h},
          {a.x + w + kPaneGapPx, a.y, a.width - w - kPaneGapPx, h},
          {a.x, a.y + h + kPaneGapPx, w, a.height - h - kPaneGapPx},
          {a.x + w + kPaneGapPx, a.y + h + kPaneGapPx, a.width - w - kPaneGapPx, a.height - h - kPaneGapPx}};
}

render::OrbitCamera frame_camera(const ViewInput& in, float aspect, float yaw_deg, float pitch_deg) {
  render::FigureInput fig;
  fig.parents = in.parents;
  for (const auto& t : in.tracks) fig.tracks.push_back({t.label, t.colour, t.frames});
  JointPositions keys(2, in.first.size());
  keys.row(0) = in.first, keys.row(1) = in.last;
  fig.tracks.push_back({"keys", {0, 0, 0, 1}, keys});
  fig.yaw_deg = yaw_deg;
  fig.pitch_deg = pitch_deg;
  return render::frame_tracks(fig, aspect);
}

std::vector<render::Scene> build_panes(const ViewInput& in) {
  std::vector<render::Scene> panes;
  const std::vector<render::Viewport> viewports = pane_viewports(in.area, in.layout);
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

  // Four panes: ground truth (or a note why there is none), INTER, ARTN, ARTN+.
  std::vector<const PaneTrack*> order;
  if (!in.has_ground_truth) order.push_back(nullptr);
  for (const auto& t : in.tracks) order.push_back(&t);
  static const char* kTitles[] = {"Ground truth", "INTER", "ARTN", "ARTN+"};
  for (size_t p = 0; p < viewports.size(); ++p) {
    render::Scene s = base_scene(viewports[p]);
    const PaneTrack* t = p < order.size() ? order[p] : nullptr;
    const glm::vec4 colour = t ? t->colour : render::find_method_style("gt")->colour;
    add_keys(s, colour, kKeyGhostOpacity);
    if (t) add_track(s, *t, in.frame);
    std::string title = t ? t->label : kTitles[p];
    if (t && t->label == "ARTN+" && in.artn_plus_index > 0) title += "  (index " + std::to_string(in.artn_plus_index) + ")";
    s.overlay.labels.push_back({title, {static_cast<float>(s.viewport.width) / 2, 10.0f}, colour, 2,
                                render::Anchor::kTopCentre});
    if (!t) {
      const std::string note = p == 0 && !in.ground_truth_note.empty() ? "no ground truth (posed keys)" : "generating...";
      s.overlay.labels.push_back({note, {static_cast<float>(s.viewport.width) / 2, 34.0f}, {0.35f, 0.35f, 0.38f, 1}, 2,
                                  render::Anchor::kTopCentre});
    }
    frame_label(s, frames);
    panes.push_back(std::move(s));
  }
  return panes;
}

}  // namespace inbetween::studio
