// The rt backend's SES patch buffers: what its OpenCL Contour-Buildup
// (gpu/compute/ses_contour_buildup_cl.h) writes and its GLSL ray casting pass (gpu/raster/rt_ses_pass.h)
// reads. Single precision, local coordinates (world minus the `local_origin` the builder
// was given, subtracted in double), std430/OpenCL layouts (all members 16-byte vectors).
// Atom k of an SES: center c_k, van der Waals radius r_k; probe p; SAS radius R_k = r_k + p.
//
//  - Convex patch of atom k: the points x of its van der Waals sphere whose direction
//    u = (x - c_k) / r_k satisfies dot(u, n) <= a for each of its caps (n, a): the caps
//    are those of the neighbors j whose SAS spheres cut k's, n = (c_j - c_k) / d,
//    a = (R_k^2 + d^2 - R_j^2) / (2 R_k d). A buried atom has cap_count 0 and flag bit 0.
//  - Saddle patch: one exposed arc of the probe ring of atoms (i, j): probe centers
//    x(phi) = center + rho (e1 cos phi + e2 sin phi), phi in [phi0, phi1] (phi1 - phi0 in
//    (0, 2 pi]; a full ring: phi0 = 0, phi1 = 2 pi). The surface point of meridian angle
//    theta is x(phi) + p (-cos(theta) r_hat + sin(theta) axis), r_hat the outward radial
//    unit vector at phi; theta = 0 points at the axis, positive toward atom j; the patch
//    spans [theta_i, theta_j]. Spindle (rho < p): the part beyond the axis
//    (rho - p cos theta < 0) is not part of the surface.
//  - Concave patch: a fixed probe touching three atoms; the surface is the part of its
//    sphere inside the spherical triangle of the contact directions (c_a - q) / |c_a - q|
//    and outside the balls (radius p) of the other fixed probes listed for it.
#pragma once
#include <cstdint>
#include <vector>

#include "gpu/layout/ses_patch_layout.h"  // the records, shared with OpenCL and GLSL

namespace ocular::rt {

static_assert(sizeof(SesAtomGpu) == 48 && sizeof(SesCapGpu) == 16 && sizeof(SesTorusGpu) == 96 &&
                  sizeof(SesProbeGpu) == 48,
              "SES patch records: 16-byte members only (gpu/layout/device_layout.h)");

struct SesPatchBuffers {
  double probe_A = 0;
  std::vector<SesAtomGpu> atoms;            // one per atom of the SES, in its order
  std::vector<SesCapGpu> caps;
  std::vector<SesTorusGpu> tori;            // one per exposed ring arc
  std::vector<SesProbeGpu> probes;          // one per fixed probe (spherical triangle)
  std::vector<float> probe_overlaps;        // 4 floats per entry: xyz local center of an overlapping fixed probe, w 0
};

}  // namespace ocular::rt
