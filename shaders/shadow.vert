#version 330 core
// Top-down shadow map: each joint/bone becomes a quad on the floor around its footprint (the
// segment a-b seen from above, widened), four vertices per instance (gl_VertexID, strip).

layout(location = 1) in vec4 i_end_a;  // xyz: end a (world cm); w: radius (cm)
layout(location = 2) in vec4 i_end_b;  // xyz: end b (world cm)
layout(location = 4) in vec4 i_extra;  // y: shadow weight

uniform mat4 u_map;        // world xz -> clip xy of the shadow map
uniform float u_widen_cm;  // footprint radius beyond the drawn radius
uniform float u_blur_cm;   // soft edge half-width

out vec2 v_floor;  // world xz of this map texel
flat out vec2 v_a;
flat out vec2 v_b;
flat out vec2 v_height;  // world y of a and b
flat out float v_radius;
flat out float v_weight;

void main() {
  vec2 a = i_end_a.xz, b = i_end_b.xz;
  vec2 d = b - a;
  float len = length(d);
  vec2 along = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  vec2 side = vec2(-along.y, along.x);
  float r = i_end_a.w + u_widen_cm;
  float pad = r + u_blur_cm;
  bool at_b = (gl_VertexID & 1) != 0;
  vec2 corner = (at_b ? b + pad * along : a - pad * along) + ((gl_VertexID & 2) != 0 ? pad : -pad) * side;
  v_floor = corner;
  v_a = a;
  v_b = b;
  v_height = vec2(i_end_a.y, i_end_b.y);
  v_radius = r;
  v_weight = i_extra.y;
  gl_Position = u_map * vec4(corner.x, 0.0, corner.y, 1.0);
}
