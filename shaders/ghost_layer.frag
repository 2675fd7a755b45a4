#version 330 core
// Puts a pane's part of the ghost layer (premultiplied colour, drawn at a fraction of the pane's
// resolution) into the pane, bilinearly upsampled; blended with ONE, ONE_MINUS_SRC_ALPHA.
uniform sampler2D u_layer;
uniform vec4 u_pane;          // x, y (GL, from the bottom), width, height of the pane in framebuffer pixels
uniform vec2 u_layer_origin;  // where the pane's part starts in the layer, in texture coordinates
uniform vec2 u_extent;        // the size of the pane's part, in texture coordinates
out vec4 o_colour;
void main() {
  vec2 uv = u_layer_origin + (gl_FragCoord.xy - u_pane.xy) / u_pane.zw * u_extent;
  o_colour = texture(u_layer, uv);
}
