#version 330 core
// Impostor quads for every joint (a == b: a sphere) and bone (a != b: a capsule): four vertices
// per instance (gl_VertexID, triangle strip) facing the eye and enclosing the projected shape.
// capsule.frag ray-casts the exact surface, so no mesh and no MSAA are needed.

layout(location = 1) in vec4 i_end_a;   // xyz: end a (world cm); w: radius (cm)
layout(location = 2) in vec4 i_end_b;   // xyz: end b (world cm); w: unused
layout(location = 3) in vec4 i_colour;  // rgb: sRGB colour; a: opacity
layout(location = 4) in vec4 i_extra;   // x: highlight (0/1); y: shadow weight (unused here)

uniform mat4 u_view;
uniform mat4 u_projection;
uniform float u_pixel_scale;  // world size of one pixel at view distance 1 (2 tan(fov/2) / height)

out vec3 v_ray;  // view-space point on the quad: the ray from the eye (origin) through the pixel
flat out vec3 v_a;
flat out vec3 v_b;
flat out float v_radius;
flat out vec4 v_colour;  // rgb: linear (gamma 2.2 decoded here, once per vertex); a: opacity
flat out float v_highlight;

void main() {
  vec3 a = (u_view * vec4(i_end_a.xyz, 1.0)).xyz;
  vec3 b = (u_view * vec4(i_end_b.xyz, 1.0)).xyz;
  float r = i_end_a.w;
  vec3 view_dir = normalize(0.5 * (a + b));
  vec3 axis = b - a;
  vec3 across = axis - dot(axis, view_dir) * view_dir;  // the axis as seen on screen
  float len = length(across);
  vec3 along = len > 1e-3 * r ? across / len
                              : normalize(cross(view_dir, abs(view_dir.y) < 0.99 ? vec3(0, 1, 0) : vec3(1, 0, 0)));
  vec3 side = normalize(cross(view_dir, along));
  bool at_b = (gl_VertexID & 1) != 0;
  vec3 end = at_b ? b : a;
  // Perspective makes a sphere's outline a little larger than r / distance (by 1/cos of the
  // half-angle it subtends: < 1 % at our distances); 1.05 r covers it, plus one pixel for the
  // anti-aliased edge (coverage reaches 0 at r + half a pixel).
  float pad = 1.05 * r + max(-end.z, 1.0) * u_pixel_scale;
  vec3 corner = end + (at_b ? pad : -pad) * along + ((gl_VertexID & 2) != 0 ? pad : -pad) * side;
  v_ray = corner;
  v_a = a;
  v_b = b;
  v_radius = r;
  v_colour = vec4(pow(i_colour.rgb, vec3(2.2)), i_colour.a);
  v_highlight = i_extra.x;
  gl_Position = u_projection * vec4(corner, 1.0);
}
