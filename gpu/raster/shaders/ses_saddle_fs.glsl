#version 450 core
// Saddle SES patch: one exposed arc of a probe ring (torus; gpu/layout/ses_patches_gpu.h). The
// ray is moved to its point nearest the ring center and scaled by the bounding radius
// (unit-scale frame: axis = z, e1 = x, e2 = y), the torus quartic
//   (|X|^2 + rho^2 - p^2)^2 = 4 rho^2 (X.x^2 + X.y^2)
// is solved by quartic.glsl, and the real roots are tried in increasing t: the first
// whose point has its azimuth in [phi0, phi1], its meridian angle in [theta_i, theta_j]
// and lies on the tube circle of its own azimuth (not beyond the axis of a spindle
// torus) is the hit. Normal toward the tube center (the probe): out of the molecule.
#include "view.glsl"
#include "ses_common.glsl"
#include "quartic.glsl"
#include "gbuffer_out.glsl"

flat in int v_index;
flat in vec4 v_bound;
flat in vec4 v_saddle;

const float PHI_EPS = 2e-4;    // rad: neighbouring arcs and concave patches overlap a hair
const float THETA_EPS = 2e-4;  // rad

void main() {
  SesTorusGpu T = ses_tori[v_index];
  vec3 C = T.center_rho.xyz + ses_shift;
  vec3 ax = T.axis_p.xyz, e1 = T.e1_phi0.xyz, e2 = T.e2_phi1.xyz;
  float Rb = v_saddle.w;
  vec3 o, d;
  camera_ray(gl_FragCoord.xy, o, d);
  // The glyph's (tighter) bounding sphere first: most of the quad misses the patch.
  vec3 ob = o - v_bound.xyz;
  float tb = -dot(ob, d);
  vec3 mb = ob + tb * d;
  if (dot(mb, mb) > v_bound.w * v_bound.w) discard;
  vec3 oc = o - C;
  float tc = -dot(oc, d);
  vec3 m = oc + tc * d;
  if (dot(m, m) > Rb * Rb) discard;
  float inv = 1.0 / Rb;
  vec3 lo = vec3(dot(m, e1), dot(m, e2), dot(m, ax)) * inv;
  vec3 ld = vec3(dot(d, e1), dot(d, e2), dot(d, ax));
  // The ray's part inside the patch's slab and cylinder: none, no hit; roots outside it are no hits.
  float xa = -1e30, xb = 1e30;
  float zlo = v_saddle.x * inv, zhi = v_saddle.y * inv, smax = v_saddle.z * inv;
  if (abs(ld.z) > 1e-7) {
    float z1 = (zlo - lo.z) / ld.z, z2 = (zhi - lo.z) / ld.z;
    xa = min(z1, z2);
    xb = max(z1, z2);
  } else if (lo.z < zlo || lo.z > zhi) {
    discard;
  }
  float ca = dot(ld.xy, ld.xy), cb = dot(lo.xy, ld.xy), cc = dot(lo.xy, lo.xy) - smax * smax;
  if (ca > 1e-12) {
    float disc = cb * cb - ca * cc;
    if (disc < 0.0) discard;
    float h = sqrt(disc);
    xa = max(xa, (-cb - h) / ca);
    xb = min(xb, (-cb + h) / ca);
  } else if (cc > 0.0) {
    discard;
  }
  if (xa > xb) discard;
  float R = T.center_rho.w * inv, P = T.axis_p.w * inv;
  float k = dot(lo, lo) + R * R - P * P;
  float bb = dot(lo, ld);
  float R2 = R * R;
  // |ld| = 1 up to rounding: the quartic in x with t = tc + Rb x.
  float c3 = 4.0 * bb;
  float c2 = 4.0 * bb * bb + 2.0 * k - 4.0 * R2 * (ld.x * ld.x + ld.y * ld.y);
  float c1 = 4.0 * bb * k - 8.0 * R2 * (lo.x * ld.x + lo.y * ld.y);
  float c0 = k * k - 4.0 * R2 * (lo.x * lo.x + lo.y * lo.y);
  float roots[4];
  int n = solve_quartic(c3, c2, c1, c0, roots);
  float phi0 = T.e1_phi0.w, span = T.e2_phi1.w - T.e1_phi0.w;
  float tmin = -tc * inv;
  for (int i = 0; i < n; ++i) {
    float x = roots[i];
    if (!(x > tmin) || x < xa - 1e-4 || x > xb + 1e-4) continue;
    vec3 X = lo + x * ld;
    float s = length(X.xy);
    float r1 = (s - R) * (s - R) + X.z * X.z - P * P;
    float r2 = (s + R) * (s + R) + X.z * X.z - P * P;
    if (abs(r1) > abs(r2)) continue;  // the tube circle of the opposite azimuth: beyond the axis
    float th = atan(X.z, R - s);
    if (th < T.theta.x - THETA_EPS || th > T.theta.y + THETA_EPS) continue;
    if (span < 2.0 * SES_PI - 1e-6) {
      float rel = atan(X.y, X.x) - phi0;
      rel -= 2.0 * SES_PI * floor(rel / (2.0 * SES_PI));
      if (rel > span + PHI_EPS && rel < 2.0 * SES_PI - PHI_EPS) continue;
    }
    vec2 q = s > 0.0 ? X.xy * (R / s) : vec2(0.0);
    vec3 nl = vec3(q, 0.0) - X;
    vec3 nw = normalize(nl.x * e1 + nl.y * e2 + nl.z * ax);
    int atom = th < 0.0 ? T.ids.x : T.ids.y;
    SesAtomGpu A = ses_atoms[atom];
    write_gbuffer(o, d, tc + Rb * x, nw, A.color.rgb, A.ids.x, prim_base + atom);
    return;
  }
  discard;
}
