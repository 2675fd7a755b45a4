// Figures made of panes: a single pose, a film strip, the side-by-side method panel, and the
// grid layout the studio uses for panes sharing one camera. Builds Scenes (no GL) and draws
// them as one frame. Not for: loading motions (app/) or the drawing itself (renderer.hpp).
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/motion/kinematics.hpp"
#include "core/result.hpp"
#include "render/onion_skin.hpp"
#include "render/renderer.hpp"
#include "render/scene.hpp"

namespace inbetween::render {

inline constexpr int kFigureHeaderPx = 40;  // band above the panel's panes for column titles
inline constexpr int kFigureGapPx = 4;      // between panes

// One method's transition, drawn in its colour.
struct Track {
  std::string label;       // "Ground truth", "INTER", ...
  glm::vec4 colour;        // sRGB
  JointPositions frames;   // (F, 3J) cm; row 0 = x_1, row F-1 = x_f
};

struct FigureInput {
  std::vector<Track> tracks;  // all with the same F and J
  std::vector<int> parents;   // J entries
  // (2, 3J): the given keys x_1 and x_f, highlighted in every column (a method that misses x_f,
  // like ARTN, shows its own last frame as a ghost). Empty = the first track's first and last rows.
  JointPositions keys;
  int first_frame = 0;        // clip frame number of row 0, for labels
  // Clip frame number of row F − 1 when the rows are not the clip's frames (the model's f frames
  // over a span of a clip at another rate: row t labels the nearest clip frame); −1 = first_frame + F − 1.
  int last_frame = -1;
  std::optional<float> yaw_deg;  // camera yaw; unset = 30 degrees
  float pitch_deg = 12.0f;
};

// All panes of one image or window frame.
struct Figure {
  int width = 0, height = 0;
  std::vector<Scene> panes;
  Overlay overlay;  // over the whole frame (titles, separators), frame pixels
  glm::vec3 clear{1.0f, 1.0f, 1.0f};
};

struct PanelOptions {
  int pane_width = 360, pane_height = 420;
  bool onion_row = true;     // first row: every k-th frame as ghosts, keys highlighted
  OnionSkinStyle onion;      // for that row
  bool key_ghosts = true;    // frame rows also show x_1 and x_f faintly
  std::optional<OrbitCamera> camera;  // shared by every pane; unset = framed on all frames
};

// Viewports of a rows x cols grid below a `header_px` band, `gap_px` between panes.
std::vector<Viewport> grid_viewports(int width, int height, int rows, int cols, int gap_px, int header_px);

// A camera looking at every frame of every track from the input's yaw and pitch, for panes of
// `aspect`; its floor is the lowest joint. Same framing for all panes keeps them comparable.
OrbitCamera frame_tracks(const FigureInput& input, float aspect);
// Floor height: the lowest joint over all tracks and frames, minus the joint radius (cm).
float floor_height_cm(const FigureInput& input);

// Every track overlaid at transition frame t, one pane.
Figure pose_figure(const FigureInput& input, int t, int width, int height);
// One row per track, one tile per listed frame, wrapping after at most `columns` tiles (rows
// balanced). Each tile's
// camera follows the body; the floor grid shows the travel.
Figure strip_figure(const FigureInput& input, const std::vector<int>& frames, int columns, int tile_width,
                    int tile_height);
// Columns = tracks with their labels; rows = the onion row (optional) and one row per listed
// frame, all panes sharing one camera.
Figure panel_figure(const FigureInput& input, const std::vector<int>& frames, const PanelOptions& options);

// begin_frame, every pane, the overlay, end_frame into `target`.
Status draw_figure(Renderer& renderer, const Figure& figure, GLuint target_framebuffer = 0);

}  // namespace inbetween::render
