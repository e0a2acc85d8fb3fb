#version 450 core
// Concave SES patch of one fixed probe: the part of the probe sphere inside the spherical
// triangle of its three contact directions and outside the balls of the overlapping fixed
// probes. Both ray hits are tried, near first; the normal points toward the probe center
// (out of the molecule); color and atom id of the touching atom whose contact direction
// is nearest (common/scene/ses_surface.h).
#include "view.glsl"
#include "ses_common.glsl"
#include "gbuffer_out.glsl"

flat in int v_index;
flat in vec4 v_bound;

const float EDGE_EPS = 1e-4;

vec3 contact_dir(int atom, vec3 q) {
  return normalize(ses_atoms[atom].center_radius.xyz + ses_shift - q);
}

void main() {
  SesProbeGpu P = ses_probes[v_index];
  vec3 q = P.center_p.xyz + ses_shift;
  float p = P.center_p.w;
  vec3 o, d;
  camera_ray(gl_FragCoord.xy, o, d);
  vec3 ob = o - v_bound.xyz;
  vec3 mb = ob - dot(ob, d) * d;
  if (dot(mb, mb) > v_bound.w * v_bound.w) discard;  // misses the cap's bounding sphere
  vec3 oc = o - q;
  float b = dot(oc, d);
  vec3 qc = oc - b * d;
  float disc = p * p - dot(qc, qc);
  if (disc < 0.0) discard;
  float h = sqrt(disc);
  float cc = dot(oc, oc) - p * p;
  float qq = -b - (b >= 0.0 ? h : -h);
  float t0 = qq != 0.0 ? cc / qq : 0.0, t1 = qq;
  if (t0 > t1) {
    float s = t0;
    t0 = t1;
    t1 = s;
  }
  vec3 d0 = contact_dir(P.atoms.x, q), d1 = contact_dir(P.atoms.y, q), d2 = contact_dir(P.atoms.z, q);
  float orient = dot(d0, cross(d1, d2)) >= 0.0 ? 1.0 : -1.0;
  vec3 m01 = orient * cross(d0, d1), m12 = orient * cross(d1, d2), m20 = orient * cross(d2, d0);
  int first = P.atoms.w, count = P.counts.x;
  for (int k = 0; k < 2; ++k) {
    float t = k == 0 ? t0 : t1;
    if (!(t > 0.0)) continue;
    vec3 x = o + t * d;
    vec3 u = (x - q) / p;
    if (dot(u, m01) < -EDGE_EPS || dot(u, m12) < -EDGE_EPS || dot(u, m20) < -EDGE_EPS) continue;
    bool cut = false;
    for (int l = 0; l < count && !cut; ++l) {
      vec3 w = x - (ses_overlaps[first + l].xyz + ses_shift);
      cut = dot(w, w) < p * p * (1.0 - 2.0 * EDGE_EPS);
    }
    if (cut) continue;
    float a0 = dot(u, d0), a1 = dot(u, d1), a2 = dot(u, d2);
    int atom = a0 >= a1 && a0 >= a2 ? P.atoms.x : (a1 >= a2 ? P.atoms.y : P.atoms.z);
    SesAtomGpu A = ses_atoms[atom];
    write_gbuffer(o, d, t, -u, A.color.rgb, A.ids.x, prim_base + atom);
    return;
  }
  discard;
}
