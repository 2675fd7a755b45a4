#version 330 core
// Darkens the floor under the bodies: the pane's square of the shadow atlas, blended as black
// with alpha.

in vec2 v_floor;

uniform sampler2D u_shadow_map;
uniform vec4 u_shadow_rect;  // xz of the map's corner (cm), 1 / its side (cm), its side in atlas coordinates
uniform vec2 u_slot_origin;  // the square's lower-left corner in atlas coordinates
uniform float u_strength;    // darkening under a fully opaque body

out vec4 o_colour;

void main() {
  vec2 uv = (v_floor - u_shadow_rect.xy) * u_shadow_rect.z;  // 0..1 over the square
  o_colour = vec4(0.0, 0.0, 0.0, u_strength * texture(u_shadow_map, u_slot_origin + uv * u_shadow_rect.w).r);
}
