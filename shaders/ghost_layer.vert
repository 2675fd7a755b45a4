#version 330 core
// One rectangle of the ghost layer's cover (render/ghost_cover.hpp) per instance, corners from
// gl_VertexID (triangle strip of 4). The pane's viewport is set, so layer pixels map to it.
layout(location = 0) in vec4 i_rect;  // x0, y0, x1, y1 in layer pixels (origin bottom-left)
uniform vec2 u_layer_px;              // layer width, height in pixels
void main() {
  vec2 corner = vec2((gl_VertexID & 1) != 0 ? i_rect.z : i_rect.x, (gl_VertexID & 2) != 0 ? i_rect.w : i_rect.y);
  gl_Position = vec4(corner / u_layer_px * 2.0 - 1.0, 0.0, 1.0);
}
