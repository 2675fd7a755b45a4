// Level of detail for dense onion skins: a ghost bone that would land within a fraction of a
// pixel of an earlier drawn copy of the same bone is folded into that copy (its opacity added
// as one more layer over it) instead of being drawn. At 120 fps consecutive ghosts of a slow
// bone are a fraction of a layer pixel apart; llvmpipe pays per primitive, so this halves the
// ghost layer's cost while changing the picture by sub-pixel amounts (tests/render/test_ghost_merge.cpp).
// Not for: ghosts drawn straight into a pane (figures keep every ghost), drawing (renderer.cpp).
#pragma once

#include <glm/glm.hpp>

namespace inbetween::render {

// `count` ghost instances of `stride` floats at `instances`, far to near: floats 0-2 end a, 4-6
// end b (world cm), 11 opacity, as ghost.vert reads them. bone_ids[i] names instance i's bone
// (same skeleton and joint = same id, 0 <= id < id_count). The target is width x height pixels.
// Compacts the kept instances to the front, in order, and returns how many there are. An
// instance is folded into the last kept one of its bone when both its ends project within
// max_px of that one's ends; the kept opacity a becomes 1 - (1 - a)(1 - a_folded). max_px <= 0
// keeps everything. Bones reaching behind the eye are always kept and never folded into.
int merge_coincident_ghosts(float* instances, int count, int stride, const int* bone_ids, int id_count,
                            const glm::mat4& view_projection, int width, int height, float max_px);

}  // namespace inbetween::render
