// The studio's panes as render::Scenes: ground truth, INTER, ARTN and ARTN+ in a 2×2 grid
// sharing one camera, or one overlay view with the paper's colours; keys shown as faint ghosts,
// optional onion skin. Used by the window and by the offscreen fallback (same picture).
// Not for: GL calls (render/renderer.hpp) or input.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "app/studio/state/pose_edit.hpp"
#include "app/studio/state/studio_state.hpp"
#include "core/transition.hpp"
#include "render/figures.hpp"
#include "render/scene.hpp"

namespace inbetween::studio {

struct PaneTrack {
  std::string label;
  glm::vec4 colour;
  JointPositions frames;  // (f, 3J) cm
};

struct ViewInput {
  std::vector<int> parents;
  std::vector<PaneTrack> tracks;  // ground truth first when present, then INTER, ARTN, ARTN+
  bool has_ground_truth = false;
  std::string ground_truth_note;  // shown in the ground-truth pane when there is none
  KeyPose first, last;            // the keys (ghosts; drawn alone before any result)
  int frame = 0;                  // transition frame shown, 0-based
  int artn_plus_index = 0;        // 1-based, for the ARTN+ pane label
  Layout layout = Layout::kPanes;
  bool onion_skin = false;
  bool stale = false;             // the keys changed since these tracks were generated
  int selected_joint = -1;        // drawn larger in the edited key's ghost
  KeyId selected_key = KeyId::kLast;
  render::OrbitCamera camera;
  render::Viewport area;          // where the panes go, framebuffer pixels (top-left origin)
};

// Tracks of one result in the paper's colours: [ground truth], INTER, ARTN, ARTN+.
std::vector<PaneTrack> method_tracks(const std::optional<JointPositions>& ground_truth, const Transition& t);

// 2×2 (panes) or 1 (overlay) viewports inside `area`, with a small gap.
std::vector<render::Viewport> pane_viewports(const render::Viewport& area, Layout layout);

// A camera looking at every frame of every track (or the keys) from `yaw_deg`/`pitch_deg`.
render::OrbitCamera frame_camera(const ViewInput& input, float aspect, float yaw_deg, float pitch_deg);

// The scenes to draw, one per pane (each clipped to its viewport).
std::vector<render::Scene> build_panes(const ViewInput& input);

}  // namespace inbetween::studio
