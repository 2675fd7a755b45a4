#version 330 core
// Vertical gradient behind the scene.
in float v_height;
uniform vec3 u_top;     // sRGB
uniform vec3 u_bottom;  // sRGB
out vec4 o_colour;
void main() { o_colour = vec4(mix(u_bottom, u_top, clamp(v_height, 0.0, 1.0)), 1.0); }
