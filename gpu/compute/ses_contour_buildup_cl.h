// The rt backend's Contour-Buildup of the SES in OpenCL (Totrov & Abagyan 1996, as
// parallelized on the GPU by Lindow et al. 2010 and Krone et al. 2011), single precision:
// neighbors from a uniform grid, one work-item per small circle (atom, neighbor) finding
// its exposed arcs, prefix sums (gpu/compute/exclusive_scan.h) compacting saddles and fixed
// probes into the patch buffers of gpu/layout/ses_patches_gpu.h, read back to the host for the
// GLSL pass. Independent of the reference's double-precision CPU Contour-Buildup
// (cpu_ref/exact/ses_contour_buildup.h), which it is validated against.
//
// Output conventions (gpu/compute/kernels/ses_contour_buildup.cl has the details):
//  - Order: tori by (i, j) then phi; fixed probes by their atom triple (a, b, c), a < b < c.
//  - Buried (flag bit 0, cap_count 0): a cap with a <= -1, a coincident atom (centers
//    within 1e-4 A) that is larger or equal and earlier, or caps whose union covers the
//    whole sphere (no exposed arc on any of its circles).
//  - Probe 0: caps from R = r (the van der Waals surface); no tori and no fixed probes
//    are emitted (their patches have zero width).
//  - Cocircular atoms (more than three touching one probe position, to ~2e-6 on the unit
//    SAS sphere): one fixed probe per triple of the touching atoms (the triangles cover
//    the reference's polygon, some parts twice); the reference emits one polygon.
//  - Probe-probe overlaps are found on the device too (through the atom grid: each probe
//    is listed under its smallest atom); only the final buffers are read back.
#pragma once
#include <memory>

#include "common/scene/ses_surface.h"
#include "common/base/vec3.h"
#include "gpu/compute/cl_context.h"
#include "gpu/layout/ses_patches_gpu.h"

namespace ocular::rt {

struct SesBuildStats {
  double grid_s = 0;       // neighbor grid
  double neighbors_s = 0;  // neighbor lists + caps
  double arcs_s = 0;       // exposed arcs of every small circle
  double compact_s = 0;    // prefix sums + patch writes
  double overlaps_s = 0;   // probe-probe overlaps
  double readback_s = 0;
  double total_s = 0;
  size_t max_neighbors = 0;  // the largest neighbor count of an atom
};

class SesContourBuildupCl {
 public:
  explicit SesContourBuildupCl(const ClContext& cl);  // builds the kernels once; `cl` must outlive it
  ~SesContourBuildupCl();
  // The patches of `surf` in coordinates relative to `local_origin` (A, world).
  // InputError for inputs the real-time path refuses (names the reason).
  SesPatchBuffers build(const SesSurfacePrim& surf, const Vec3d& local_origin, SesBuildStats* stats = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ocular::rt
