#include "validate/areas/surface_areas.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/chem/element_data.h"
#include "common/scene/representation.h"
#include "common/base/triangle_mesh.h"
#include "cpu_ref/grids/vdb_density.h"
#include "gpu/compute/gaussian_surface_mesher.h"
#include "common/base/error.h"
#include "common/chem/selection.h"
#include "cpu_ref/exact/sphere_union_area.h"
#include "cpu_ref/exact/ses_area.h"
#include "cpu_ref/grids/ses_level_set.h"
#include "validate/areas/pymol_peer.h"

namespace ocular::validate {

namespace {

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

bool have_freesasa() { return std::system("command -v freesasa >/dev/null 2>&1") == 0; }

// The atoms as a PDB file FreeSASA reads with --radius-from-occupancy.
void write_peer_pdb(const std::string& path, const std::vector<Vec3d>& c, const std::vector<double>& r,
                    const std::vector<std::string>& element) {
  std::ofstream out(path);
  for (size_t i = 0; i < c.size(); ++i) {
    char line[96];
    std::snprintf(line, sizeof line, "ATOM  %5d  X   UNK A%4d    %8.3f%8.3f%8.3f%6.2f%6.2f          %2s\n",
                  int(i % 100000), int(i % 10000), c[i].x, c[i].y, c[i].z, r[i], 0.0, element[i].c_str());
    out << line;
  }
  out << "END\n";
  if (!out) throw InputError(path + ": cannot write the FreeSASA input");
}

Json run_peer(const std::vector<Vec3d>& c, const std::vector<double>& r_rounded, const std::vector<std::string>& el,
              double probe, int slices, std::string* note) {
  if (!have_freesasa()) {
    *note = "freesasa is not installed (Debian package freesasa)";
    return nullptr;
  }
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("ocular-freesasa-" + std::to_string(getpid()))).string();
  std::filesystem::create_directories(dir);
  const std::string pdb = dir + "/atoms.pdb", json = dir + "/out.json";
  write_peer_pdb(pdb, c, r_rounded, el);
  // FreeSASA 2.1.2 refuses --probe-radius=0 ("probe radius must be 0 or larger"): the
  // van der Waals surface gets a probe of 1e-6 A, which changes its area by ~1e-6 relative.
  probe = std::max(probe, 1e-6);
  char cmd[1024];
  std::snprintf(cmd, sizeof cmd,
                "freesasa --lee-richards --resolution=%d --probe-radius=%.6f --radius-from-occupancy --hetatm "
                "--hydrogen --format=json --depth=structure --output='%s' '%s' >/dev/null 2>&1",
                slices, probe, json.c_str(), pdb.c_str());
  const auto t0 = Clock::now();
  const int rc = std::system(cmd);
  const double t = std::chrono::duration<double>(Clock::now() - t0).count();
  Json out = nullptr;
  if (rc == 0) {
    try {
      std::ifstream in(json);
      const Json j = Json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
      out = {{"name", "freesasa"}, {"method", "lee-richards"}, {"slices", slices},
             {"area_A2", j.at("results").at(0).at("structure").at(0).at("area").at("total").get<double>()},
             {"probe_A", probe}, {"time_s", t}};
    } catch (const std::exception& e) {
      *note = std::string("cannot read FreeSASA's output: ") + e.what();
    }
  } else {
    *note = "freesasa failed (exit " + std::to_string(rc) + ")";
  }
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return out;
}

// A Gaussian surface has no exact area: the two meshers (the reference's OpenVDB
// volumeToMesh, the real-time OpenCL marching cubes) on the same grid, side by side.
Json gaussian_areas(const Scene& scene, size_t k) {
  Scene one = scene;
  one.representations = {scene.representations[k]};
  const SceneGeometry g = build_geometry(one);
  Json e = {{"representation", k}, {"type", "gaussian"}, {"surface", "gaussian"}};
  if (g.gaussian_surfaces.empty()) {
    e["atoms"] = 0;
    e["meshes"] = Json::array();
    e["note"] = "empty surface";
    return e;
  }
  const GaussianSurfacePrim& surf = g.gaussian_surfaces[0];
  e["atoms"] = surf.atoms.size();
  e["isovalue"] = surf.isovalue;
  e["spacing_A"] = surf.grid_spacing_A;
  Json meshes = Json::array();
  VdbMeshStats vs;
  const TriangleMesh vdb = gaussian_mesh_vdb(surf, &vs);
  const double a_vdb = mesh_area_A2(vdb);
  meshes.push_back({{"mesher", "vdb"}, {"area_A2", a_vdb}, {"triangles", vdb.triangle_count()},
                    {"time_s", vs.density_seconds + vs.mesh_seconds}});
  try {
    gpu::GaussianMeshStats rs;
    const TriangleMesh rt = gpu::gaussian_surface_mesh(surf, &rs);
    const double a_rt = mesh_area_A2(rt);
    meshes.push_back({{"mesher", "rt"}, {"area_A2", a_rt}, {"triangles", rt.triangle_count()},
                      {"time_s", rs.density_s + rs.mc_s}});
    if (a_vdb > 0) e["rel_diff_rt_vs_vdb"] = (a_rt - a_vdb) / a_vdb;
  } catch (const DeviceError& err) {
    e["note"] = std::string("rt mesher unavailable: ") + err.what();
  }
  e["meshes"] = meshes;
  return e;
}

// The SES: the exact area and volume (Contour-Buildup), the OpenVDB level-set estimate at
// two voxel sizes with its first-order Richardson extrapolation, and PyMOL's SES mesh.
Json ses_areas(const Scene& scene, size_t k, const std::vector<std::string>& elements_all, const AreaOptions& opt) {
  Scene one = scene;
  one.representations = {scene.representations[k]};
  const SceneGeometry g = build_geometry(one);
  Json e = {{"representation", k}, {"type", "ses"}, {"surface", "ses"}};
  if (g.ses_surfaces.empty()) {
    e["atoms"] = 0;
    e["note"] = "empty surface";
    return e;
  }
  const SesSurfacePrim& surf = g.ses_surfaces[0];
  std::vector<Vec3d> c;
  std::vector<double> r;
  std::vector<std::string> el;
  for (const SesAtom& a : surf.atoms) {
    c.push_back(a.center);
    r.push_back(a.radius_A);
    el.push_back(size_t(a.atom_id) < elements_all.size() ? elements_all[size_t(a.atom_id)] : "C");
  }
  e["atoms"] = c.size();
  e["probe_A"] = surf.probe_A;
  const auto t0 = Clock::now();
  const SesArea exact = ses_area(c, r, surf.probe_A);
  e["exact_time_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
  e["exact_A2"] = exact.total_A2;
  e["volume_A3"] = exact.volume_A3;
  Json ls = Json::array();
  double prev = 0;
  for (double voxel : opt.level_set_voxels_A) {
    SesLevelSetOptions lo;
    lo.mesh = false;
    const SesLevelSet s = ses_level_set(c, r, surf.probe_A, voxel, 3, lo);
    Json x = {{"voxel_A", voxel}, {"area_A2", s.area_A2}, {"volume_A3", s.volume_A3}, {"time_s", s.seconds}};
    if (exact.total_A2 > 0) x["rel_diff"] = (s.area_A2 - exact.total_A2) / exact.total_A2;
    ls.push_back(x);
    if (ls.size() == 2) e["level_set_extrapolated_A2"] = 2 * s.area_A2 - prev;  // first order, voxel halved
    prev = s.area_A2;
  }
  e["level_set"] = ls;
  Json peer = nullptr;
  std::string note = "not asked for";
  if (opt.peer) {
    const PymolSesResult pm = pymol_ses_area(c, r, el, surf.probe_A, 0);
    if (pm.ok) {
      peer = {{"name", "pymol"}, {"method", "SES mesh (surface_solvent 0, surface_quality 0)"},
              {"version", pm.version}, {"area_A2", pm.mesh_area_A2}, {"triangles", pm.mesh_triangles},
              {"time_s", pm.mesh_time_s}, {"dots_vdw_area_A2", pm.dots_area_A2}};
      if (exact.total_A2 > 0) peer["rel_diff"] = (pm.mesh_area_A2 - exact.total_A2) / exact.total_A2;
    } else {
      note = pm.note;
    }
  }
  e["peer"] = peer;
  if (peer.is_null()) e["peer_note"] = note;
  return e;
}

}  // namespace

Json surface_areas(const Scene& scene, const AreaOptions& opt) {
  Json out = Json::array();
  for (size_t k = 0; k < scene.representations.size(); ++k) {
    const Representation& rep = scene.representations[k];
    if (rep.type == ReprType::Gaussian) {
      out.push_back(gaussian_areas(scene, k));
      continue;
    }
    if (rep.type == ReprType::Ses) {
      std::vector<std::string> elements;  // by global atom id
      for (const StructureSource& src : scene.structures)
        if (src.data)
          for (size_t i = 0; i < src.data->atom_count(); ++i) elements.push_back(element_info(src.data->element[i]).symbol);
      out.push_back(ses_areas(scene, k, elements, opt));
      continue;
    }
    if (rep.type != ReprType::Spacefill && rep.type != ReprType::Sas) continue;
    const StructureSource& src = scene.structures.at(size_t(rep.structure));
    if (!src.data) throw InputError("surface areas: structure not loaded: " + src.path);
    const Structure& s = *src.data;
    const std::vector<uint8_t> mask = evaluate_selection(s, rep.selection);
    const double probe = rep.type == ReprType::Sas ? rep.probe_radius_A : 0.0;
    std::vector<Vec3d> c;
    std::vector<double> r, r_rounded, r_rounded_expanded;
    std::vector<std::string> el;
    for (size_t i = 0; i < s.atom_count(); ++i) {
      if (!mask[i]) continue;
      c.push_back(s.position[i]);
      const double radius = rep.radius_scale * double(s.vdw_radius_A[i]);
      r.push_back(radius + probe);
      const double rounded = std::round(radius * 100) / 100;
      r_rounded.push_back(rounded);
      r_rounded_expanded.push_back(rounded + probe);
      el.push_back(element_info(s.element[i]).symbol);
    }
    Json e = {{"representation", k},
              {"type", to_string(rep.type)},
              {"surface", rep.type == ReprType::Sas ? "sas" : "vdw"},
              {"atoms", c.size()},
              {"probe_A", probe}};
    const auto t0 = Clock::now();
    const double exact = sphere_union_area(c, r).total_A2;
    e["exact_time_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
    e["exact_A2"] = exact;
    const double exact_rounded = sphere_union_area(c, r_rounded_expanded).total_A2;
    e["exact_rounded_A2"] = exact_rounded;
    std::string note = opt.peer ? "" : "not asked for";
    Json peer = opt.peer && !c.empty() ? run_peer(c, r_rounded, el, probe, opt.peer_slices, &note) : Json(nullptr);
    if (c.empty()) note = "no atoms";
    if (!peer.is_null() && exact_rounded > 0) peer["rel_diff"] = (peer["area_A2"].get<double>() - exact_rounded) / exact_rounded;
    e["peer"] = peer;
    if (peer.is_null()) e["peer_note"] = note;
    out.push_back(e);
  }
  return out;
}

}  // namespace ocular::validate
