#version 450 core
// SES glyphs (gpu/raster/rt_ses_pass.h): one screen-aligned quad per patch covering the
// projection of a sphere that bounds it (convex: the atom's van der Waals sphere; saddle:
// ses_saddle_glyph_sphere; concave: ses_concave_glyph_sphere, a cap of the probe sphere), built like
// sphere_glyph_vs.glsl: in front of the bounding sphere, so the fragment's true depth is
// never less than the rasterized one (depth_greater). Instanced, no vertex attributes;
// buried atoms are culled.
#include "view.glsl"
#include "ses_common.glsl"
#include "sphere_quad.glsl"

uniform int ses_kind;  // 0 convex (instance = atom), 1 saddle (torus), 2 concave (probe)

flat out int v_index;
flat out vec4 v_bound;
flat out vec4 v_saddle;  // saddle: xy z range, z largest axis distance (torus frame), w ses_torus_bound  // the glyph's bounding sphere (local, shifted): fragments whose ray misses it are discarded

void main() {
  v_index = gl_InstanceID;
  v_saddle = vec4(0.0);
  vec3 c;
  float r;
  if (ses_kind == 0) {
    SesAtomGpu a = ses_atoms[gl_InstanceID];
    if ((a.ids.w & 1) != 0) {
      gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
      return;
    }
    c = a.center_radius.xyz;
    r = a.center_radius.w;
  } else if (ses_kind == 1) {
    vec3 box;
    ses_saddle_glyph_sphere(ses_tori[gl_InstanceID], c, r, box);
    v_saddle = vec4(box, ses_torus_bound(ses_tori[gl_InstanceID]));
  } else {
    SesProbeGpu P = ses_probes[gl_InstanceID];
    vec3 q = P.center_p.xyz;
    vec3 d0 = normalize(ses_atoms[P.atoms.x].center_radius.xyz - q);
    vec3 d1 = normalize(ses_atoms[P.atoms.y].center_radius.xyz - q);
    vec3 d2 = normalize(ses_atoms[P.atoms.z].center_radius.xyz - q);
    ses_concave_glyph_sphere(q, P.center_p.w, d0, d1, d2, c, r);
  }
  c += ses_shift;
  v_bound = vec4(c, r);
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
  if (!(r > 0.0)) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  gl_Position = sphere_quad_position(c, r, corner);
}
