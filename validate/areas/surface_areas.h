// The "areas" section of a validation report: for each representation of a scene that
// defines a surface of a union of spheres (spacefill: the van der Waals surface; sas: the
// solvent-accessible surface), its exact area (cpu_ref/exact/sphere_union_area.h) with the
// scene's own radii, and the same atoms and radii given to FreeSASA (Debian `freesasa`,
// Lee–Richards) as an external peer, with the relative difference. A gaussian
// representation has no exact area: its entry gives the mesh areas of the reference's
// OpenVDB mesher and of the real-time marching cubes on the same grid, and their relative
// difference. An ses representation gets its exact area and volume (Contour-Buildup,
// cpu_ref/exact/ses_area.h), the OpenVDB level-set estimate (cpu_ref/grids/ses_level_set.h) at two voxel
// sizes with the first-order extrapolation, and PyMOL's SES mesh area as the peer
// (validate/areas/pymol_peer.h). Sticks and ball-and-stick define no surface and are left out.
//
// FreeSASA reads the radii from the occupancy column of a PDB file written for it
// (--radius-from-occupancy), which holds two decimals: the peer is compared with the
// exact area of the radii rounded to 0.01 A (exact_rounded_A2), which is what it sees;
// exact_A2 is the area with the scene's radii as they are. FreeSASA 2.1.2 refuses a probe
// of exactly 0: for the van der Waals surface it runs with 1e-6 A (its "probe_A").
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/scene/scene.h"

namespace ocular::validate {

struct AreaOptions {
  bool peer = true;          // run FreeSASA when it is installed
  int peer_slices = 100;     // Lee–Richards slices per atom (FreeSASA --resolution)
  // ses: the OpenVDB level-set estimate at these voxel sizes (A; the second half the first
  // for the extrapolation); empty: none.
  std::vector<double> level_set_voxels_A = {0.5, 0.25};
};

// `scene`: structures loaded (common/scene/representation.h load_scene_structures). An array
// of {"representation", "type", "surface", "atoms", "probe_A", "exact_A2",
// "exact_rounded_A2", "exact_time_s", "peer"} with "peer" = {"name", "method", "slices",
// "probe_A", "area_A2", "rel_diff", "time_s"} or null (with "peer_note" saying why); for a
// gaussian representation {"representation", "type", "surface", "atoms", "isovalue",
// "spacing_A", "meshes": [{"mesher", "area_A2", "triangles", "time_s"}],
// "rel_diff_rt_vs_vdb"}; for ses {"representation", "type", "surface", "atoms", "probe_A",
// "exact_A2", "volume_A3", "exact_time_s", "level_set": [{"voxel_A", "area_A2", "volume_A3",
// "time_s", "rel_diff"}], "level_set_extrapolated_A2", "peer": {"name": "pymol", "method",
// "version", "area_A2", "triangles", "time_s", "dots_vdw_area_A2", "rel_diff"} or null with
// "peer_note"}.
nlohmann::json surface_areas(const Scene& scene, const AreaOptions& options = {});

}  // namespace ocular::validate
