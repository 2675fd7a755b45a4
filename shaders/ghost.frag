#version 330 core
// A ghost bone: coverage from the pixel's distance to the projected segment (anti-aliased
// edge), shaded like a lit tube (brighter along its middle), translucent.

flat in vec2 v_a_px;
flat in vec2 v_b_px;
flat in float v_radius_px;
flat in vec4 v_colour;

out vec4 o_colour;

void main() {
  vec2 p = gl_FragCoord.xy - v_a_px, ba = v_b_px - v_a_px;
  float s = clamp(dot(p, ba) / max(dot(ba, ba), 1e-6), 0.0, 1.0);
  float dist = length(p - s * ba);
  float coverage = clamp(v_radius_px - dist + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float x = min(dist / max(v_radius_px, 0.5), 1.0);
  float tube = 0.78 + 0.32 * sqrt(1.0 - x * x);
  o_colour = vec4(min(v_colour.rgb * tube, vec3(1.0)), v_colour.a * coverage);
}
