// One surface representation measured by every method Ocular has for it: the one routine
// behind `ocular area` and the "areas" section of a validation report (both format its
// result in their own documented keys).
//   vdw (spacefill), sas: the exact union-of-spheres area (cpu_ref/exact/sphere_union_area.h),
//        and FreeSASA's Lee–Richards on the same atoms as the peer;
//   ses: the exact area and volume (Contour-Buildup, cpu_ref/exact/ses_area.h), the OpenVDB
//        level-set estimate (cpu_ref/grids/ses_level_set.h) at chosen voxel sizes, and
//        PyMOL's SES mesh as the peer;
//   gaussian: no exact area; the meshes of the reference's OpenVDB volumeToMesh and of
//        the real-time OpenCL marching cubes on the same grid.
// The atoms are the representation's: its selection, its radius set times radius_scale
// (common/scene/representation.h), its probe.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/base/triangle_mesh.h"
#include "common/scene/gaussian_surface.h"
#include "common/scene/scene.h"
#include "cpu_ref/exact/ses_area.h"

namespace ocular::validate {

enum class SurfaceKind { Vdw, Sas, Ses, Gaussian };
const char* to_string(SurfaceKind k);  // "vdw", "sas", "ses", "gaussian"
// The surface a representation type defines: spacefill the van der Waals surface, sas,
// ses, gaussian; sticks and ball-and-stick none.
std::optional<SurfaceKind> surface_of(ReprType t);

struct MeasureOptions {
  bool per_atom = false;           // per-atom exact areas (vdw, sas, ses)
  bool freesasa = false;           // vdw, sas: FreeSASA as the peer (when installed)
  int freesasa_slices = 100;       // Lee–Richards slices per atom (--resolution)
  bool rounded_radii_area = false; // vdw, sas: also the exact area of the radii FreeSASA sees (0.01 A)
  bool pymol = false;              // ses: PyMOL's SES mesh as the peer (when installed)
  std::vector<double> level_set_voxels_A;  // ses: level-set estimates (the second half the first: extrapolated)
  bool mesh_vdb = true;            // gaussian: OpenVDB volumeToMesh on the sparse density grid
  bool mesh_rt = false;            // gaussian: rt's OpenCL marching cubes (needs OCULAR_WITH_RT)
  bool rt_failure_is_note = true;  // an rt mesher without OpenCL becomes a note (else DeviceError)
};

struct MeshMeasure {
  std::string mesher;              // "vdb" or "rt"
  TriangleMesh mesh;
  double area_A2 = 0, density_s = 0, mesh_s = 0;
  uint64_t vdb_bytes = 0, dense_bytes = 0;
};

struct LevelSetMeasure {
  double voxel_A = 0, area_A2 = 0, volume_A3 = 0, seconds = 0;
};

struct SurfaceMeasure {
  SurfaceKind surface = SurfaceKind::Sas;
  std::vector<uint32_t> atoms;     // the representation's selected atoms (structure indices)
  std::vector<double> radii_A;     // their van der Waals radii times radius_scale
  size_t fallback_radii = 0;       // of them, radii from the element fallback
  size_t structure_atoms = 0;      // atoms of the structure
  double probe_A = 0;              // sas, ses (0 for vdw)

  // vdw, sas, ses: exact.
  double exact_A2 = 0, exact_s = 0;
  std::vector<double> per_atom_A2;             // with MeasureOptions::per_atom
  std::optional<double> exact_rounded_A2;      // vdw, sas (rounded_radii_area or FreeSASA): radii to 0.01 A
  SesArea ses;                                 // ses: volume and patch counts (per_atom_A2 moved out)
  std::vector<LevelSetMeasure> level_sets;     // ses
  std::optional<double> level_set_extrapolated_A2;

  // gaussian.
  GaussianSurfacePrim gaussian;                // the representation's surface (no atoms when it has none)
  std::vector<MeshMeasure> meshes;
  std::vector<std::string> notes;

  // The peer (FreeSASA for vdw/sas, PyMOL for ses), or null with peer_note saying why.
  nlohmann::json peer = nullptr;
  std::string peer_note;
};

// `scene`: structures loaded. InputError for a representation that defines no surface
// (sticks) or bad parameters; DeviceError from rt's mesher unless rt_failure_is_note.
SurfaceMeasure measure_surface(const Scene& scene, size_t representation, const MeasureOptions& options);
// The exact half alone (exact_surface_measure.cpp; no OpenVDB, no rt): vdw, sas and ses as
// measure_surface has them, without the SES level sets; a gaussian surface gets its atoms
// and radii but no mesh. For `ocular area`, whose module then loads no grid library.
SurfaceMeasure measure_exact_surface(const Scene& scene, size_t representation, const MeasureOptions& options);

}  // namespace ocular::validate
