// SES patch buffers of the rt backend (layouts: gpu/layout/ses_patches_gpu.h, std430) and what
// the three SES glyph kinds share. Positions are local to the buffers' own origin;
// `ses_shift` (buffers' origin minus the view's local origin, formed in double on the
// host) moves them into the View block's frame (0 when the two agree).
#include "../../layout/ses_patch_layout.h"
layout(std430, binding = 3) readonly buffer SesAtoms { SesAtomGpu ses_atoms[]; };
layout(std430, binding = 4) readonly buffer SesCaps { SesCapGpu ses_caps[]; };
layout(std430, binding = 5) readonly buffer SesTori { SesTorusGpu ses_tori[]; };
layout(std430, binding = 6) readonly buffer SesProbes { SesProbeGpu ses_probes[]; };
layout(std430, binding = 7) readonly buffer SesOverlaps { vec4 ses_overlaps[]; };

uniform vec3 ses_shift;
uniform int prim_base;  // primitive index of atom 0's object-AO proxy

const float SES_PI = 3.14159265358979;

// Radius about the ring center of a sphere that holds the whole saddle patch (any phi):
// |x - center|^2 = rho^2 + p^2 - 2 rho p cos(theta), largest at the theta end with the
// smallest cosine; the spindle part beyond the axis is closer still. No larger than the
// builder's theta.z when that is set.
float ses_torus_bound(SesTorusGpu T) {
  float rho = T.center_rho.w, p = T.axis_p.w;
  float c = min(cos(T.theta.x), cos(T.theta.y));
  float r = sqrt(max(rho * rho + p * p - 2.0 * rho * p * c, 0.0)) * 1.0005 + 1e-4 * (rho + p);
  return T.theta.z > 0.0 ? min(r, T.theta.z * 1.0005) : r;
}

// A tighter sphere for the saddle's glyph quad: the patch lies in the annular sector
// s in [s_min, s_max] (distance to the axis; s = rho - p cos(theta), the part beyond the
// axis is not drawn), z in [p sin(theta_i), p sin(theta_j)], azimuth within half the arc
// (plus a little) of its middle; for arcs under pi the center moves out along the middle
// direction. Holds everything the fragment shader can accept. `box`: z range (x, y) and
// largest distance to the axis (z) of the patch, with a margin.
void ses_saddle_glyph_sphere(SesTorusGpu T, out vec3 center, out float radius, out vec3 box) {
  float rho = T.center_rho.w, p = T.axis_p.w;
  float ti = T.theta.x, tj = T.theta.y;
  float cmax = (ti <= 0.0 && tj >= 0.0) ? 1.0 : max(cos(ti), cos(tj));
  float cmin = min(cos(ti), cos(tj));
  float smin = max(rho - p * cmax, 0.0), smax = max(rho - p * cmin, 0.0);
  float zmin = p * sin(ti), zmax = p * sin(tj);
  float zc = 0.5 * (zmin + zmax), dz = 0.5 * abs(zmax - zmin);
  // The patch also lies in the slab z in [zmin, zmax] and the cylinder s <= smax (torus frame).
  float m = 2e-3 * p + 1e-5 * rho;
  box = vec3(min(zmin, zmax) - m, max(zmin, zmax) + m, smax + m);
  float span = T.e2_phi1.w - T.e1_phi0.w;
  center = T.center_rho.xyz + zc * T.axis_p.xyz;
  float r2;
  if (span >= SES_PI) {
    r2 = smax * smax + dz * dz;
  } else {
    float h = 0.5 * span + 2e-3;
    float phim = T.e1_phi0.w + 0.5 * span;
    vec3 wm = T.e1_phi0.xyz * cos(phim) + T.e2_phi1.xyz * sin(phim);
    float rc = 0.5 * (smin + smax) * cos(h);
    float ch = cos(h);
    r2 = max(smin * smin + rc * rc - 2.0 * smin * rc * ch, smax * smax + rc * rc - 2.0 * smax * rc * ch) + dz * dz;
    center += rc * wm;
  }
  radius = sqrt(max(r2, 0.0)) * 1.002 + 1e-3 * p;
  float whole = ses_torus_bound(T);
  if (radius > whole) {
    center = T.center_rho.xyz;
    radius = whole;
  }
}

// A tighter sphere for the concave glyph quad: the cap of the probe sphere about the
// mean contact direction m that holds the three contacts (angle alpha), when it is less
// than a hemisphere: center q + p cos(alpha) m, radius p sin(alpha); else the probe sphere.
void ses_concave_glyph_sphere(vec3 q, float p, vec3 d0, vec3 d1, vec3 d2, out vec3 center, out float radius) {
  vec3 m = d0 + d1 + d2;
  float len = length(m);
  center = q;
  radius = p;
  if (!(len > 1e-3)) return;
  m /= len;
  float ca = min(min(dot(m, d0), dot(m, d1)), dot(m, d2)) - 2e-3;
  if (!(ca > 0.05)) return;
  float sa = sqrt(max(1.0 - ca * ca, 0.0));
  center = q + m * (p * ca);
  radius = p * sa * 1.002 + 1e-3 * p;
}
