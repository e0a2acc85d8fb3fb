// `ocular_ses_bench [--quick] [--structure PATH]... [--no-pymol] [--no-rt]`: the analytic
// Solvent Excluded Surface, measured. JSON lines on stdout:
//  - "meta": the machine;
//  - "ses": per structure (FreeSASA's atom set: no HETATM, no hydrogens; ProtOr radii;
//    probe 1.4 A): atoms, exact area and volume, the reference's Contour-Buildup time
//    (TBB, double; best of 3) with its stages (the last run's) and the area-from-patches
//    time, the real-time OpenCL
//    Contour-Buildup per stage (PoCL here; best of 3 after a warm-up), PyMOL's SES mesh
//    area and time at its default surface_quality 0 with the same radii, the speedup
//    pymol_time / ref_cb_time (target >= 30), the OpenVDB level-set area at 0.5 A (up to
//    20k atoms), and the targets (1AF6 <= 60 ms, 1AON <= 1 s, 165k atoms <= 3 s, ref);
//  - "ses_scaling": prefixes (1k .. all atoms) of the largest structure: Contour-Buildup
//    time of both backends against atom count (cost linear in atoms?);
//  - "ses_render": frame times at 640x480 of the reference (Embree, exact patches, 1
//    sample per pixel, no AO) and of rt (GLSL ray casting, no AO; second frame).
// Defaults: scenes/structures/{1crn.pdb, 1ubq.pdb, 1af6.pdb, 1aon.pdb.gz} and the 165k-atom
// ribosome ../shared/data/structures/mmcif_6zu5.cif.gz when present (skipped with a
// message otherwise). --quick: 1crn and 1af6 only, no scaling, PyMOL on 1crn only.
#include <algorithm>
#include <functional>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_util.h"
#include "common/render/camera.h"
#include "common/base/error.h"
#include "common/chem/protor_radii.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "common/chem/element_data.h"
#include "cpu_ref/exact/ses_area.h"
#include "cpu_ref/exact/ses_contour_buildup.h"
#include "common/chem/structure_io.h"
#include "cpu_ref/render/embree_scene.h"
#include "cpu_ref/render/reference_renderer.h"
#include "cpu_ref/grids/ses_level_set.h"
#include "gpu/compute/cl_context.h"
#include "gpu/rt_backend.h"
#include "gpu/compute/ses_contour_buildup_cl.h"
#include "validate/areas/pymol_peer.h"

using namespace ocular;
using namespace ocular::bench;

namespace {

struct Atoms {
  std::string name;
  std::vector<Vec3d> c;
  std::vector<double> r;
  std::vector<std::string> el;
  Atoms prefix(size_t n) const {
    Atoms a;
    a.name = name;
    a.c.assign(c.begin(), c.begin() + long(n));
    a.r.assign(r.begin(), r.begin() + long(n));
    a.el.assign(el.begin(), el.begin() + long(n));
    return a;
  }
};

Atoms load(const std::string& path) {
  Structure s = load_structure(path);
  ProtorAtoms pa = protor_atoms(s);
  Atoms a;
  a.name = path.substr(path.find_last_of('/') + 1);
  a.c = std::move(pa.centers);
  a.r = std::move(pa.radii_A);
  for (uint32_t i : pa.index) a.el.push_back(element_info(s.element[i]).symbol);
  return a;
}

SesSurfacePrim surface_of(const Atoms& a, double probe) {
  SesSurfacePrim s;
  s.probe_A = probe;
  for (size_t i = 0; i < a.c.size(); ++i) s.atoms.push_back({a.c[i], a.r[i], Rgb(0.8f, 0.8f, 0.8f), int32_t(i)});
  return s;
}

double best_of(int n, const std::function<void()>& f) {
  double best = kInf;
  for (int k = 0; k < n; ++k) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, seconds_since(t0));
  }
  return best;
}

// The real-time Contour-Buildup: best of 3 after a warm-up (kernels built, buffers sized).
json rt_build(rt::SesContourBuildupCl* cb, const SesSurfacePrim& s) {
  if (!cb) return nullptr;
  rt::SesBuildStats best;
  best.total_s = kInf;
  size_t tori = 0, probes = 0;
  for (int k = 0; k < 4; ++k) {
    rt::SesBuildStats st;
    const rt::SesPatchBuffers b = cb->build(s, s.bounds().center(), &st);
    tori = b.tori.size();
    probes = b.probes.size();
    if (k > 0 && st.total_s < best.total_s) best = st;
  }
  return {{"total_s", best.total_s}, {"grid_s", best.grid_s}, {"neighbors_s", best.neighbors_s},
          {"arcs_s", best.arcs_s}, {"compact_s", best.compact_s}, {"overlaps_s", best.overlaps_s},
          {"readback_s", best.readback_s}, {"tori", tori}, {"probes", probes}};
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> paths;
  bool quick = false, pymol = true, rt = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    else if (a == "--no-pymol") pymol = false;
    else if (a == "--no-rt") rt = false;
    else if (a == "--structure" && i + 1 < argc) paths.push_back(argv[++i]);
    else {
      std::fprintf(stderr, "usage: ocular_ses_bench [--quick] [--structure PATH]... [--no-pymol] [--no-rt]\n");
      return 2;
    }
  }
  const std::string ribosome = std::string(OCULAR_SOURCE_DIR) + "/../shared/data/structures/mmcif_6zu5.cif.gz";
  if (paths.empty()) {
    paths = {"scenes/structures/1crn.pdb", "scenes/structures/1af6.pdb"};
    if (!quick) {
      paths.insert(paths.begin() + 1, "scenes/structures/1ubq.pdb");
      paths.push_back("scenes/structures/1aon.pdb.gz");
      if (file_exists(ribosome)) paths.push_back(ribosome);
      else
        std::fprintf(stderr, "ocular_ses_bench: %s not found: the 165k-atom ribosome is skipped\n", ribosome.c_str());
    }
  }
  try {
    json meta = machine_meta();
    meta["probe_A"] = 1.4;
    meta["radii"] = "protor";
    std::unique_ptr<rt::ClContext> cl;
    std::unique_ptr<rt::SesContourBuildupCl> cb;
    if (rt) {
      std::string why;
      if (rt::ClContext::available(&why)) {
        cl = std::make_unique<rt::ClContext>();
        cb = std::make_unique<rt::SesContourBuildupCl>(*cl);
        meta["cl_device"] = cl->device_name();
      } else {
        meta["rt_note"] = "no OpenCL device: " + why;
      }
    }
    meta["pymol"] = pymol ? (validate::pymol_python().empty() ? "not installed" : validate::pymol_python()) : "off";
    emit(meta);
    Atoms largest;
    for (const std::string& p0 : paths) {
      const std::string p = resolve_source_path(p0, OCULAR_SOURCE_DIR);
      const Atoms a = load(p);
      if (a.c.size() > largest.c.size()) largest = a;
      const SesSurfacePrim surf = surface_of(a, 1.4);
      json j;
      j["bench"] = "ses";
      j["structure"] = a.name;
      j["atoms"] = a.c.size();
      SesPatches patches;
      const double cb_s = best_of(3, [&] { patches = ses_contour_buildup(a.c, a.r, 1.4); });
      SesArea area;
      const double area_s = best_of(3, [&] { area = ses_area_from_patches(patches, a.c, a.r); });
      j["area_A2"] = area.total_A2;
      j["volume_A3"] = area.volume_A3;
      j["saddles"] = area.saddle_patches;
      j["concave"] = area.concave_patches;
      j["ref_cb_s"] = cb_s;
      j["ref_cb_stages_s"] = {{"grid", patches.timings.grid_s}, {"atoms", patches.timings.atoms_s},
                              {"gather", patches.timings.gather_s}, {"overlaps_checks", patches.timings.overlaps_s}};
      j["ref_area_from_patches_s"] = area_s;
      j["rt_cb"] = rt_build(cb.get(), surf);
      const double target = a.c.size() >= 150000 ? 3.0 : a.c.size() >= 50000 ? 1.0 : a.c.size() >= 9000 ? 0.06 : kNaN;
      if (std::isfinite(target)) {
        j["target_ref_cb_s"] = target;
        j["meets_target"] = cb_s <= target;
      }
      if (pymol && (!quick || a.c.size() < 1000)) {
        const validate::PymolSesResult pm = validate::pymol_ses_area(a.c, a.r, a.el, 1.4, 0);
        if (pm.ok) {
          j["pymol"] = {{"area_A2", pm.mesh_area_A2}, {"time_s", pm.mesh_time_s}, {"triangles", pm.mesh_triangles},
                        {"quality", 0}, {"rel_diff", (pm.mesh_area_A2 - area.total_A2) / area.total_A2},
                        {"dots_vdw_area_A2", pm.dots_area_A2}};
          j["speedup_vs_pymol"] = pm.mesh_time_s / cb_s;
          j["meets_30x"] = pm.mesh_time_s / cb_s >= 30;
        } else {
          j["pymol"] = {{"note", pm.note}};
        }
      }
      if (a.c.size() <= (quick ? 400u : 20000u)) {
        SesLevelSetOptions lo;
        lo.mesh = false;
        const SesLevelSet ls = ses_level_set(a.c, a.r, 1.4, 0.5, 3, lo);
        j["level_set"] = {{"voxel_A", 0.5}, {"area_A2", ls.area_A2}, {"time_s", ls.seconds},
                          {"rel_diff", (ls.area_A2 - area.total_A2) / area.total_A2}};
      }
      emit(j);
    }
    if (!quick && !largest.c.empty()) {
      for (size_t n : {size_t(1000), size_t(2000), size_t(5000), size_t(10000), size_t(20000), size_t(50000),
                       size_t(100000), largest.c.size()}) {
        if (n > largest.c.size()) continue;
        const Atoms a = largest.prefix(n);
        SesPatches patches;
        json j = {{"bench", "ses_scaling"}, {"structure", a.name}, {"atoms", n}};
        j["ref_cb_s"] = best_of(n > 50000 ? 1 : 3, [&] { patches = ses_contour_buildup(a.c, a.r, 1.4); });
        j["ref_cb_stages_s"] = {{"grid", patches.timings.grid_s}, {"atoms", patches.timings.atoms_s},
                                {"gather", patches.timings.gather_s}, {"overlaps_checks", patches.timings.overlaps_s}};
        j["ref_us_per_atom"] = j["ref_cb_s"].get<double>() / double(n) * 1e6;
        j["rt_cb"] = rt_build(cb.get(), surface_of(a, 1.4));
        emit(j);
        if (n == largest.c.size()) break;
      }
    }
    // Frame times.
    for (const std::string& p0 :
         {std::string("scenes/structures/1crn.pdb"), std::string("scenes/structures/1af6.pdb")}) {
      const Atoms a = load(resolve_source_path(p0, OCULAR_SOURCE_DIR));
      SceneGeometry g;
      g.ses_surfaces.push_back(surface_of(a, 1.4));
      Scene sc;
      sc.image.width = 640;
      sc.image.height = 480;
      const Camera cam = make_camera(sc, g);
      json j = {{"bench", "ses_render"}, {"structure", a.name}, {"atoms", a.c.size()}, {"width", 640}, {"height", 480}};
      EmbreeDevice dev;
      const auto t0 = Clock::now();
      EmbreeScene es(dev, g);
      j["ref_build_s"] = seconds_since(t0);
      RenderSpec ro;
      ro.spp = 1;
      ro.min_spp = 1;
      ro.ao_rays_per_sample = 1;  // unused: AO off
      sc.ao.method = AoMethod::None;
      ReferenceStats rs;
      render_reference(es, cam, sc, ro, &rs);
      j["ref_frame_s"] = rs.render_seconds;
      if (rt && cb) {
        try {
          rt::Backend backend;
          rt::RtStats st;
          backend.render(g, cam, sc, sc.render, &st);
          backend.clear_kept();  // a frame that builds its SES, as every frame of a trajectory does
          backend.render(g, cam, sc, sc.render, &st);
          j["rt_frame_s"] = st.total_s;
          backend.render(g, cam, sc, sc.render, &st);  // the same atoms again: the SES is kept
          j["rt_kept_frame_s"] = st.total_s;
          j["rt_gl_renderer"] = st.gl_renderer;
        } catch (const std::exception& e) {
          j["rt_note"] = e.what();
        }
      }
      emit(j);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ocular_ses_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
