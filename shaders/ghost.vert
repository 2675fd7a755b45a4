#version 330 core
// Onion-skin ghosts: each bone as a flat screen-space capsule (a quad around the projected
// segment, four vertices per instance from gl_VertexID). Cheaper than the ray-cast capsule,
// which matters when a pane shows hundreds of translucent poses in software rendering. The quad
// is as tight as the anti-aliased edge allows and carries its own segment-aligned pixel
// coordinates, so the fragment shader needs no projection onto the segment.

layout(location = 1) in vec4 i_end_a;   // xyz: end a (world cm); w: radius (cm)
layout(location = 2) in vec4 i_end_b;   // xyz: end b (world cm)
layout(location = 3) in vec4 i_colour;  // rgb: sRGB; a: opacity
layout(location = 4) in vec4 i_extra;   // unused here

uniform mat4 u_view_projection;
uniform vec4 u_viewport;     // x, y (GL, from the bottom), width, height in framebuffer pixels
uniform float u_focal_px;    // pixels per cm at view distance 1: height / (2 tan(fov_y / 2))

// Pixel position relative to the segment's middle: x along it, y across it (interpolated
// linearly in screen space, which is exact for a screen-space shape).
noperspective out vec2 v_local_px;
flat out float v_half_length_px;
flat out float v_radius_px;
flat out float v_inv_radius;  // 1 / max(radius, 0.5)
flat out vec4 v_colour;

vec3 to_window(vec4 clip) {
  clip.w = max(clip.w, 1e-3);  // behind the eye: keep it finite, it is culled by depth anyway
  vec3 ndc = clip.xyz / clip.w;
  return vec3(u_viewport.xy + (0.5 * ndc.xy + 0.5) * u_viewport.zw, ndc.z);
}

void main() {
  vec4 clip_a = u_view_projection * vec4(i_end_a.xyz, 1.0);
  vec4 clip_b = u_view_projection * vec4(i_end_b.xyz, 1.0);
  vec3 a = to_window(clip_a), b = to_window(clip_b);
  float radius_px = i_end_a.w * u_focal_px * 2.0 / max(clip_a.w + clip_b.w, 1e-3);
  vec2 d = b.xy - a.xy;
  float len = length(d);
  vec2 along = len > 1e-3 ? d / len : vec2(1.0, 0.0);
  vec2 side = vec2(-along.y, along.x);
  // Coverage reaches 0 half a pixel beyond the radius; a pixel centre on the quad's edge is
  // not rasterised, so a margin of 0.5 px loses nothing.
  float pad = radius_px + 0.5;
  bool at_b = (gl_VertexID & 1) != 0;
  float across = (gl_VertexID & 2) != 0 ? pad : -pad;
  vec3 end = at_b ? b : a;
  vec2 corner = end.xy + (at_b ? pad : -pad) * along + across * side;
  v_local_px = vec2((at_b ? 1.0 : -1.0) * (0.5 * len + pad), across);
  v_half_length_px = 0.5 * len;
  v_radius_px = radius_px;
  v_inv_radius = 1.0 / max(radius_px, 0.5);
  v_colour = i_colour;
  vec2 ndc = (corner - u_viewport.xy) / u_viewport.zw * 2.0 - 1.0;
  gl_Position = vec4(ndc, end.z, 1.0);
}
