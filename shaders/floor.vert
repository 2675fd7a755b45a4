#version 330 core
// A square of the floor plane y = u_centre.y around u_centre (gl_VertexID 0..3, strip): the
// whole fading grid, or just the shadow map's square.

uniform mat4 u_view_projection;
uniform vec3 u_centre;      // cm
uniform float u_half_size;  // cm

out vec2 v_floor;  // world xz, cm

void main() {
  vec2 corner = vec2((gl_VertexID & 1) != 0 ? 1.0 : -1.0, (gl_VertexID & 2) != 0 ? 1.0 : -1.0);
  v_floor = u_centre.xz + corner * u_half_size;
  gl_Position = u_view_projection * vec4(v_floor.x, u_centre.y, v_floor.y, 1.0);
}
