#version 330 core
// Darkens the floor under the bodies: the top-down shadow map, blended as black with alpha.

in vec2 v_floor;

uniform sampler2D u_shadow_map;
uniform vec4 u_shadow_rect;  // xz of the map's corner (cm), 1 / its side (cm), used fraction
uniform float u_strength;    // darkening under a fully opaque body

out vec4 o_colour;

void main() {
  vec2 uv = (v_floor - u_shadow_rect.xy) * u_shadow_rect.z;
  o_colour = vec4(0.0, 0.0, 0.0, u_strength * texture(u_shadow_map, uv * u_shadow_rect.w).r);
}
