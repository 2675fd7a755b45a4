#version 330 core
// Floor with an anti-aliased grid (minor lines every cell, major every 4th) that fades into the
// background with distance from the target (straight alpha).

in vec2 v_floor;

uniform vec3 u_centre;
uniform float u_fade_start;   // cm from u_centre
uniform float u_fade_end;     // cm: floor fully faded
uniform float u_cell;         // cm
uniform vec3 u_floor_colour;  // sRGB
uniform vec3 u_line_colour;   // sRGB

out vec4 o_colour;

// Coverage of lines `width_px` wide at the integers of c; w = fwidth(c).
float lines(vec2 c, vec2 w, float width_px) {
  vec2 d = abs(fract(c - 0.5) - 0.5) / max(w, vec2(1e-6));
  float line = 1.0 - clamp(min(d.x, d.y) - 0.5 * width_px + 0.5, 0.0, 1.0);
  return line * (1.0 - smoothstep(0.15, 0.5, max(w.x, w.y)));  // no moire where cells get tiny
}

void main() {
  vec2 c = v_floor / u_cell;
  vec2 w = fwidth(c);
  float grid = max(0.55 * lines(c, w, 1.0), lines(0.25 * c, 0.25 * w, 2.0));
  float fade = 1.0 - smoothstep(u_fade_start, u_fade_end, length(v_floor - u_centre.xz));
  o_colour = vec4(mix(u_floor_colour, u_line_colour, grid), fade);
}
