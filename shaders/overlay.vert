#version 330 core
// 2D overlay in viewport pixels (origin top-left): rectangles, polylines and text quads.
layout(location = 0) in vec2 a_position_px;
layout(location = 1) in vec2 a_uv;      // font-atlas texel coordinates; x < 0 = solid colour
layout(location = 2) in vec4 a_colour;  // sRGB, straight alpha
uniform vec2 u_viewport_px;
out vec2 v_uv;
out vec4 v_colour;
void main() {
  vec2 ndc = vec2(a_position_px.x / u_viewport_px.x * 2.0 - 1.0, 1.0 - a_position_px.y / u_viewport_px.y * 2.0);
  v_uv = a_uv;
  v_colour = a_colour;
  gl_Position = vec4(ndc, 0.0, 1.0);
}
