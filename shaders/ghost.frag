#version 330 core
// A ghost bone: coverage from the pixel's distance to the projected segment (anti-aliased
// edge), shaded like a lit tube (brighter along its middle), translucent.

noperspective in vec2 v_local_px;  // along, across the segment from its middle (px)
flat in float v_half_length_px;
flat in float v_radius_px;
flat in float v_inv_radius;
flat in vec4 v_colour;

out vec4 o_colour;

void main() {
  vec2 q = vec2(max(abs(v_local_px.x) - v_half_length_px, 0.0), v_local_px.y);
  float dist = length(q);
  float coverage = clamp(v_radius_px - dist + 0.5, 0.0, 1.0);
  float x = min(dist * v_inv_radius, 1.0);
  float tube = 0.78 + 0.32 * sqrt(1.0 - x * x);
  o_colour = vec4(min(v_colour.rgb * tube, vec3(1.0)), v_colour.a * coverage);
}
