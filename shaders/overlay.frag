#version 330 core
// Solid colour, or colour times the font atlas coverage for glyphs.
in vec2 v_uv;
in vec4 v_colour;
uniform sampler2D u_font;
out vec4 o_colour;
void main() {
  float coverage = 1.0;
  if (v_uv.x >= 0.0) coverage = texelFetch(u_font, ivec2(v_uv), 0).r;
  o_colour = vec4(v_colour.rgb, v_colour.a * coverage);
}
