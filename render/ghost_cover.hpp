// Which parts of a pane its onion-skin ghosts (and the floor shadow drawn with them) can touch: a coarse grid of cells marked from each
// ghost bone's projected bounding box, merged into horizontal runs. The renderer composites the
// ghost layer (Scene::ghost_resolution < 1) over these rectangles only, not over the whole pane:
// in llvmpipe a full-pane textured, blended pass costs as much as the ghosts themselves.
// Not for: drawing (renderer.cpp), exact coverage (the rectangles are conservative).
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace inbetween::render {

struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1) pixels, origin bottom-left (GL)
};

// Bones given as `count` instances of `stride` floats from `instances`: floats 0-2 end a (world
// cm), 3 radius (cm), 4-6 end b, as in capsule.vert / ghost.vert. The target is `width` x
// `height` pixels, `focal_px` pixels per cm at view distance 1 (as ghost.vert's u_focal_px).
// Every pixel a bone's anti-aliased tube can touch, plus `pad_px`, lies in a returned rectangle,
// and so does the projected bounding box of `area` (world cm points, e.g. the corners of the floor
// shadow's square; empty = none). A bone or area point behind the eye covers the whole target.
// The rectangles do not overlap.
std::vector<PixelRect> ghost_cover(const float* instances, int count, int stride, const glm::mat4& view_projection,
                                   int width, int height, float focal_px, const std::vector<glm::vec3>& area = {},
                                   int cell_px = 16, float pad_px = 1.5f);

}  // namespace inbetween::render
