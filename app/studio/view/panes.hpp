// The studio's panes as render::Scenes: ground truth, INTER, HERMITE, ARTN and ARTN+ sharing one
// camera (3 on top and 2 below; 2×2 when the keys have no ground truth), or one overlay view with
// the methods' colours; keys as faint ghosts, optional onion skin. Used by the window and by the
// offscreen fallback (same picture).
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
  std::vector<PaneTrack> tracks;  // ground truth first when present, then INTER, HERMITE, ARTN, ARTN+
  bool has_ground_truth = false;  // tracks[0] is the ground truth
  // Why the keys have no ground truth; empty when they have one. Empty keeps the ground-truth pane
  // in the layout even while its track is missing (a stale result), so the panes do not jump.
  std::string ground_truth_note;
  KeyPose first, last;            // the keys (ghosts; drawn alone before any result)
  int frame = 0;                  // transition frame shown, 0-based
  int artn_plus_index = 0;        // 1-based, for the ARTN+ pane label
  Layout layout = Layout::kPanes;
  bool onion_skin = false;
  bool stale = false;             // the keys changed since these tracks were generated
  std::string empty_track_note;   // shown on a pane whose track has no frames (a method that could not run)
  // Foot joints (indices into the tracks' joints) and the tracks' frame rate: a mark on the floor
  // under each foot planted at the shown frame (foot_contacts of core/data/motion_quality.hpp on
  // that track). Empty or fps 0: no marks.
  std::vector<int> feet;
  double fps = 0;
  int selected_joint = -1;        // drawn larger in the edited key's ghost
  KeyId selected_key = KeyId::kLast;
  render::OrbitCamera camera;
  render::Viewport area;          // where the panes go, framebuffer pixels (top-left origin)
};

// Tracks of one result in the methods' colours (render/methods.hpp): [ground truth], INTER,
// HERMITE, ARTN, ARTN+.
std::vector<PaneTrack> method_tracks(const std::optional<JointPositions>& ground_truth, const Transition& t);

// How many panes build_panes(in) draws: 1 overlaid; else the ground truth's (when the keys have
// one, see ground_truth_note) and one per method: 5, or 4 without ground truth.
int pane_count(const ViewInput& in);

// `panes` viewports inside `area` with a small gap, row by row from the top left: 1 overlaid;
// else two rows, the top one holding ⌈panes/2⌉ (5 → 3 on top and 2 below, 4 → 2×2). Every row
// spans the whole width; both rows have the same height, so a body has the same size in every pane.
std::vector<render::Viewport> pane_viewports(const render::Viewport& area, Layout layout, int panes);

// A camera looking at every frame of every track (or the keys) from `yaw_deg`/`pitch_deg`, in
// panes like `pane`: the motion fills the room between the pane's title band and its frame
// label (kTitleRoomPx above, kFrameLabelRoomPx below), so no title is drawn over a head.
inline constexpr float kTitleRoomPx = 40, kFrameLabelRoomPx = 26;
render::OrbitCamera frame_camera(const ViewInput& input, const render::Viewport& pane, float yaw_deg, float pitch_deg);

// The scenes to draw, one per pane (each clipped to its viewport).
std::vector<render::Scene> build_panes(const ViewInput& input);

}  // namespace inbetween::studio
