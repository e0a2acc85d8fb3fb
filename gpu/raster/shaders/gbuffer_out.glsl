// G-buffer outputs of the glyph passes (attachments: rt_gbuffer.h).
layout(location = 0) out vec4 out_normal_t;  // xyz world normal facing the viewer, w = t (A)
layout(location = 1) out vec4 out_albedo;    // rgb linear albedo, a = 1 (covered)
layout(location = 2) out ivec2 out_ids;      // x atom id, y primitive index
layout(location = 3) out float out_depth;    // view depth (A) of the hit
// Every proxy lies in front of its surface (sphere quads at the front tangent plane,
// cylinder boxes' front faces, near-plane quads), so the written depth is never less
// than the rasterized one: early depth rejection stays valid.
layout(depth_greater) out float gl_FragDepth;

void write_gbuffer(vec3 origin, vec3 dir, float t, vec3 normal, vec3 albedo, int atom_id, int prim) {
  if (dot(normal, dir) > 0.0) normal = -normal;  // face the viewer (inner walls, inside hits)
  vec3 p = origin + t * dir;
  float z = view_depth(p);
  gl_FragDepth = window_depth(z);
  out_depth = z;
  out_normal_t = vec4(normal, t);
  out_albedo = vec4(albedo, 1.0);
  out_ids = ivec2(atom_id, prim);
}
