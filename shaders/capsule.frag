#version 330 core
// Ray-cast capsule (or sphere) surface in view space with an analytic anti-aliased edge: the
// coverage of a pixel is how far inside the outline its ray passes, in pixels. Writes the true
// depth, so joints and bones intersect correctly. Lighting (linear light): hemisphere ambient,
// key and fill lights, a little specular, a bright rim for highlighted key poses; out: sRGB,
// alpha = opacity x coverage.

in vec3 v_ray;
flat in vec3 v_a;
flat in vec3 v_b;
flat in float v_radius;
flat in vec4 v_colour;
flat in float v_highlight;

uniform mat4 u_projection;
uniform float u_pixel_scale;
uniform vec3 u_key_light;   // view space, unit, towards the light
uniform vec3 u_fill_light;  // view space, unit
uniform vec3 u_up;          // view space, world +Y

out vec4 o_colour;

void main() {
  vec3 rd = normalize(v_ray);
  vec3 ba = v_b - v_a;
  float baba = dot(ba, ba);
  // Closest approach of the ray t*rd and the axis a + s*ba (s clamped to the segment).
  float s = 0.0;
  float bard = dot(ba, rd);
  float den = baba - bard * bard;
  if (baba > 1e-8 && den > 1e-8 * baba) s = clamp((dot(v_a, rd) * bard - dot(ba, v_a)) / den, 0.0, 1.0);
  else if (baba > 1e-8) s = clamp(dot(-v_a, ba) / baba, 0.0, 1.0);
  vec3 q = v_a + s * ba;
  float t = dot(q, rd);
  float dist = length(t * rd - q);
  float pixel = max(t, 1.0) * u_pixel_scale;
  float coverage = clamp((v_radius - dist) / pixel + 0.5, 0.0, 1.0);
  if (coverage <= 0.0 || t <= 0.0) discard;

  // Entry point: on the cylinder when the closest approach is inside the segment, else on the
  // end sphere; outside the outline (the anti-aliased fringe) the closest point of the ray.
  float inside = max(v_radius * v_radius - dist * dist, 0.0);
  float entry = t - sqrt(inside);
  if (s > 0.0 && s < 1.0) {
    float sin2 = max(1.0 - bard * bard / baba, 1e-4);
    entry = t - sqrt(inside / sin2);
    float y = dot(entry * rd - v_a, ba) / baba;
    if (y < 0.0 || y > 1.0) {  // through a cap: intersect the end sphere instead
      vec3 c = y < 0.0 ? v_a : v_b;
      float tc = dot(c, rd);
      float dc2 = dot(c, c) - tc * tc;
      entry = tc - sqrt(max(v_radius * v_radius - dc2, 0.0));
    }
  }
  vec3 hit = entry * rd;
  float s_hit = baba > 1e-8 ? clamp(dot(hit - v_a, ba) / baba, 0.0, 1.0) : 0.0;
  vec3 n = normalize(hit - (v_a + s_hit * ba) + 1e-6 * -rd);
  vec4 clip = u_projection * vec4(hit, 1.0);
  gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);

  vec3 v = -rd;
  vec3 base = v_colour.rgb;
  float key = max(dot(n, u_key_light), 0.0);
  float fill = max(dot(n, u_fill_light), 0.0);
  float sky = 0.5 + 0.5 * dot(n, u_up);
  vec3 ambient = mix(vec3(0.30, 0.29, 0.28), vec3(0.55, 0.57, 0.62), sky);
  vec3 colour = base * (ambient + 0.95 * key + 0.30 * fill);
  float spec = max(dot(n, normalize(u_key_light + v)), 0.0);
  spec *= spec;  // spec^32 by squaring: pow() is slow in llvmpipe
  spec *= spec;
  spec *= spec;
  spec *= spec;
  spec *= spec;
  colour += vec3(0.22) * spec;
  float rim = 1.0 - max(dot(n, v), 0.0);
  colour += v_highlight * rim * rim * vec3(1.1, 1.05, 0.9);
  // sqrt ~ the sRGB curve (gamma 2 instead of 2.2), far cheaper than pow() in software.
  o_colour = vec4(sqrt(clamp(colour, 0.0, 1.0)), v_colour.a * coverage);
}
