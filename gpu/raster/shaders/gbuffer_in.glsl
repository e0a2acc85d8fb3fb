// G-buffer access for the full-screen passes (texture units: rt_gbuffer.h).
layout(binding = 0) uniform sampler2D g_normal_t;  // xyz normal (world, facing the viewer), w = t (0: background)
layout(binding = 1) uniform sampler2D g_albedo;    // rgb albedo, a = coverage
layout(binding = 2) uniform isampler2D g_ids;      // x atom id, y primitive index (-1: background)
layout(binding = 5) uniform sampler2D g_depth;     // view depth (A), -1: background

struct Surface {
  bool covered;
  float t;        // along the ray (A)
  vec3 normal;    // unit, world, facing the viewer
  vec3 position;  // local (view.glsl)
  vec3 dir;       // the pixel's ray direction
  float depth;    // view depth (A)
};

// The surface seen through pixel `px` (window coordinates, origin bottom-left).
Surface surface_at(ivec2 px) {
  Surface s;
  vec4 nt = texelFetch(g_normal_t, px, 0);
  s.covered = nt.w > 0.0;
  s.t = nt.w;
  s.normal = nt.xyz;
  vec3 o;
  camera_ray(vec2(px) + 0.5, o, s.dir);
  s.position = o + s.t * s.dir;
  s.depth = texelFetch(g_depth, px, 0).r;
  return s;
}

// View depth of pixel `px` (clamped to the image), `background` where nothing is hit.
float depth_at(ivec2 px, float background) {
  px = clamp(px, ivec2(0), ivec2(view.image.xy) - 1);
  float z = texelFetch(g_depth, px, 0).r;
  return z < 0.0 ? background : z;
}
