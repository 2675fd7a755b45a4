#version 330 core
// How much a body part darkens the floor under it: a soft-edged footprint, fading with the
// part's height above the floor. Blended with MAX, so overlapping parts do not stack up.

in vec2 v_floor;
flat in vec2 v_a;
flat in vec2 v_b;
flat in vec2 v_height;
flat in float v_radius;
flat in float v_weight;

uniform float u_ground_height;  // cm
uniform float u_falloff_cm;     // a part this high above the floor casts no shadow
uniform float u_blur_cm;

out vec4 o_shadow;

void main() {
  vec2 ba = v_b - v_a;
  float baba = dot(ba, ba);
  float s = baba > 1e-8 ? clamp(dot(v_floor - v_a, ba) / baba, 0.0, 1.0) : 0.0;
  float dist = length(v_floor - (v_a + s * ba));
  float height = max(mix(v_height.x, v_height.y, s) - u_ground_height, 0.0);
  float edge = 1.0 - smoothstep(v_radius - u_blur_cm, v_radius + u_blur_cm, dist);
  o_shadow = vec4(v_weight * edge * (1.0 - smoothstep(0.0, u_falloff_cm, height)), 0.0, 0.0, 1.0);
}
