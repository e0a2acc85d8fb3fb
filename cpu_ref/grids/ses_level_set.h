// The Solvent Excluded Surface as an OpenVDB narrow-band level set: an independent
// cross-check of the analytic SES area and volume, converging toward
// them as the voxel shrinks.
//
// Construction (all in OpenVDB, no SES geometry of our own):
//  1. The solvent-accessible spheres (radius r_i + probe) are rasterized by
//     openvdb::tools::ParticlesToLevelSet into a narrow-band signed distance field,
//     CSG-unioned (minimum of the sphere distances), half_width_voxels voxels on each side,
//     negative inside. Outside the union this is the exact Euclidean distance; inside, near
//     the creases where spheres meet, the minimum of the sphere distances is smaller in
//     magnitude than the true distance to the union's boundary.
//  2. The tracker (openvdb::tools::LevelSetTracker, HJWENO5, RK1) re-normalizes the band
//     (|grad phi| = 1 from the zero crossing outward), so that the interior values near
//     the creases become distances to the SAS surface.
//  3. openvdb::tools::LevelSetFilter::offset(+probe) erodes the level set by the probe
//     radius (it adds the offset to every active value, so a positive offset moves the
//     zero crossing inward), in steps of at most half a voxel, each followed by the
//     tracker's re-normalization and rebuild of the narrow band. The band therefore never
//     has to reach probe/voxel voxels deep: it moves with the front. The eroded SAS union
//     is the SES: the SES region is the set of points at distance >= probe from every
//     accessible probe center, i.e. from the complement of the SAS union, which is the
//     inward offset of the SAS surface by the probe radius (distance, so a crease of the
//     SAS becomes the toroidal tube of radius probe around it).
//     (SesOffsetMethod::kRebuild replaces steps 2-3 by two levelSetRebuild calls; see there.)
//  4. Area and volume by openvdb::tools::levelSetArea / levelSetVolume (smeared-Dirac
//     integrals over the band), and, as a second measure, the area and enclosed volume of
//     the openvdb::tools::volumeToMesh isosurface (phi = 0), summed in double precision.
//
// Frame: the grid's index space is centered on the atoms (origin_A = center of their
// bounds); atoms are rasterized relative to it, so a molecule 1e5 A from the world origin
// gives the same grid as at the origin. The grid's transform is linear with voxel size
// voxel_A, translated by origin_A (world space in A).
//
// Errors (measured): second order on smooth surfaces (one and two atoms, closed forms in
// tests/grids/ses_level_set_test.cpp); first order on proteins, whose SES has creases (cusps of
// the reentrant patches) that the voxels round off: 1CRN, probe 1.4, kFilter:
// levelSetArea 2216.7, 2269.8, 2295.3, 2307.6 A^2 at voxel 0.5, 0.25, 0.125, 0.0625 A
// (differences halve), so Richardson with order 1 applies.
#pragma once
#include <openvdb/openvdb.h>

#include <cstdint>
#include <vector>

#include "common/base/vec3.h"

namespace ocular {

struct SesLevelSet {
  openvdb::FloatGrid::Ptr grid;  // name "ses", GRID_LEVEL_SET, zero crossing = the SES
  Vec3d origin_A;                // world position of index (0, 0, 0)
  double voxel_A = 0, probe_A = 0;
  int half_width_voxels = 0;

  double area_A2 = 0;         // openvdb::tools::levelSetArea
  double volume_A3 = 0;       // openvdb::tools::levelSetVolume
  double mesh_area_A2 = 0;    // volumeToMesh isosurface, sum of triangle areas (0 if not meshed)
  double mesh_volume_A3 = 0;  // volume enclosed by that mesh (divergence theorem)
  uint64_t mesh_triangles = 0;

  uint64_t sas_active_voxels = 0, active_voxels = 0;
  uint64_t sas_bytes = 0;   // memUsage of the SAS level set (kRebuild: its deep-band rebuild, if larger)
  uint64_t bytes = 0;       // memUsage of the final SES level set
  double rasterize_seconds = 0, offset_seconds = 0, measure_seconds = 0, mesh_seconds = 0, seconds = 0;
};

// Default limit on the estimated number of voxels the rasterization touches (4 GiB of floats).
constexpr int64_t kMaxSesLevelSetVoxels = int64_t(1) << 30;

// How the SAS level set is moved inward by the probe radius.
enum class SesOffsetMethod {
  // LevelSetFilter::offset: half-voxel steps, each re-normalized by the tracker (the
  // band travels with the front; it is half_width voxels wide throughout).
  kFilter,
  // Rebuild the SDF instead of moving it: tools::levelSetRebuild of the SAS (its
  // volumeToMesh isosurface turned back into exact distances to that mesh by
  // meshToVolume) with an interior band of ceil(probe / voxel) + half_width + 1 voxels,
  // so that the values down to the SES are distances to the SAS mesh; then
  // levelSetRebuild again at isovalue -probe. No PDE; the error is that of the meshes.
  kRebuild,
};

struct SesLevelSetOptions {
  SesOffsetMethod method = SesOffsetMethod::kFilter;
  bool mesh = true;  // false skips the volumeToMesh measure
  int64_t max_voxels = kMaxSesLevelSetVoxels;
};

// centers[i], vdw_radii[i] (A) per atom; probe_A >= 0 (0: the SES is the van der Waals
// surface, no offset); voxel_A > 0; half_width_voxels in [3, 64] (narrow band on each
// side). Throws InputError, before allocating the grid, on arrays of different sizes, no
// atoms, a non-finite center, a radius <= 0 or non-finite, a bad probe, voxel or half
// width, a voxel larger than the smallest solvent-accessible radius, or when the
// rasterization would touch more than options.max_voxels voxels (the message gives the
// size it would need).
SesLevelSet ses_level_set(const std::vector<Vec3d>& centers, const std::vector<double>& vdw_radii, double probe_A,
                          double voxel_A, int half_width_voxels = 3, const SesLevelSetOptions& options = {});

}  // namespace ocular
