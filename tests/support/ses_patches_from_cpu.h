// Test-only: the rt SES patch buffers (gpu/layout/ses_patches_gpu.h) from the reference's
// double-precision decomposition (cpu_ref/exact/ses_contour_buildup.h), so the GLSL pass can be
// tested independently of the OpenCL Contour-Buildup. One SesTorusGpu per exposed arc,
// one SesProbeGpu per concave triangle (a fan for cocircular polygons), overlaps as the
// other probes' centers, caps recomputed per atom from the neighbors (d < R_k + R_j).
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "cpu_ref/exact/ses_contour_buildup.h"
#include "common/scene/ses_surface.h"
#include "gpu/layout/pack_float4.h"
#include "gpu/layout/ses_patches_gpu.h"

namespace ocular::test {

inline rt::SesPatchBuffers ses_patches_from_cpu(const SesSurfacePrim& surf, const Vec3d& local_origin,
                                                 SesPatches* cpu_out = nullptr) {
  const double p = surf.probe_A;
  std::vector<Vec3d> centers;
  std::vector<double> radii;
  for (const SesAtom& a : surf.atoms) {
    centers.push_back(a.center);
    radii.push_back(a.radius_A);
  }
  SesPatches P = ses_contour_buildup(centers, radii, p);
  rt::SesPatchBuffers b;
  b.probe_A = p;
  const size_t n = centers.size();
  for (size_t k = 0; k < n; ++k) {
    rt::SesAtomGpu g{};
    const double Rk = radii[k] + p;
    rt::pack_float4(g.center_radius, centers[k] - local_origin, radii[k]);
    g.color[0] = surf.atoms[k].color.r;
    g.color[1] = surf.atoms[k].color.g;
    g.color[2] = surf.atoms[k].color.b;
    g.color[3] = float(Rk);
    g.ids[0] = surf.atoms[k].atom_id;
    g.ids[1] = int32_t(b.caps.size());
    const bool buried = P.buried[k] != 0;
    if (!buried)
      for (size_t j = 0; j < n; ++j) {
        if (j == k) continue;
        const Vec3d D = centers[j] - centers[k];
        const double d = length(D), Rj = radii[j] + p;
        if (!(d < Rk + Rj) || d == 0) continue;
        const double a = (Rk * Rk + d * d - Rj * Rj) / (2 * Rk * d);
        if (a >= 1) continue;
        rt::SesCapGpu c{};
        rt::pack_float4(c.n_a, D / d, a);
        b.caps.push_back(c);
      }
    g.ids[2] = int32_t(b.caps.size()) - g.ids[1];
    g.ids[3] = buried ? 1 : 0;
    if (buried) g.ids[2] = 0;
    b.atoms.push_back(g);
  }
  for (const SesSaddle& s : P.saddles) {
    const double rho = s.ring_radius;
    const double cmin = std::min(std::cos(s.theta_i), std::cos(s.theta_j));
    const double bound = std::sqrt(std::max(rho * rho + p * p - 2 * rho * p * cmin, 0.0));
    for (const auto& arc : s.arcs) {
      rt::SesTorusGpu t{};
      rt::pack_float4(t.center_rho, s.ring_center - local_origin, rho);
      rt::pack_float4(t.axis_p, s.axis, p);
      rt::pack_float4(t.e1_phi0, s.e1, arc.first);
      rt::pack_float4(t.e2_phi1, s.e2, arc.second);
      t.theta[0] = float(s.theta_i);
      t.theta[1] = float(s.theta_j);
      t.theta[2] = float(bound * 1.001 + 1e-4);
      t.ids[0] = int32_t(s.i);
      t.ids[1] = int32_t(s.j);
      b.tori.push_back(t);
    }
  }
  for (size_t c = 0; c < P.concave.size(); ++c) {
    const SesConcave& cc = P.concave[c];
    const int32_t first = int32_t(b.probe_overlaps.size() / 4);
    int32_t count = 0;
    for (uint32_t o : cc.overlaps) {
      if (o == c) continue;
      const Vec3d q = P.concave[o].center - local_origin;
      b.probe_overlaps.insert(b.probe_overlaps.end(), {float(q.x), float(q.y), float(q.z), 0.0f});
      ++count;
    }
    for (size_t k = 1; k + 1 < cc.atoms.size(); ++k) {
      rt::SesProbeGpu g{};
      rt::pack_float4(g.center_p, cc.center - local_origin, p);
      g.atoms[0] = int32_t(cc.atoms[0]);
      g.atoms[1] = int32_t(cc.atoms[k]);
      g.atoms[2] = int32_t(cc.atoms[k + 1]);
      g.atoms[3] = first;
      g.counts[0] = count;
      b.probes.push_back(g);
    }
  }
  if (cpu_out) *cpu_out = std::move(P);
  return b;
}

}  // namespace ocular::test
