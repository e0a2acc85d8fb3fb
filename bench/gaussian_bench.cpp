// ocular_gaussian_bench: the Gaussian density surface's speed/accuracy trade.
// stdout: one JSON object per line; stderr: human notes. Lines:
//   {"bench":"meta", date, cpu, hardware_threads, cl_device, gl, mode, row_budget_s, ...}
//   {"bench":"gaussian_area", structure, atoms, preset, H, dims, vdb_density_s, vdb_mesh_s,
//    vdb_area_A2, vdb_triangles, vdb_bytes, dense_bytes, rt_density_s, rt_mc_s, rt_area_A2,
//    rt_triangles, [sas_like: exact_sas_A2, vdb_rel_err, rt_rel_err]}
//   {"bench":"gaussian_image", structure, preset, H, width, height, coverage_iou, depth_mae_A,
//    depth_p99_A, normal_mean_deg, rt_frame_s, rt_density_s, rt_mc_s, rt_triangles, ref_s}
//   {"bench":"gaussian_scaling", copies, atoms, H, rt_density_s, rt_mc_s, rt_total_s,
//    rt_triangles, vdb_density_s, vdb_mesh_s, vdb_total_s, target_s, target_met}
//   {"bench":..., "skipped":"why", ...}   a row or a whole part left out, and why
//
// Atoms: every non-water, non-hydrogen atom. Presets (isovalue I = 0.5 for both):
//   quicksurf  alpha_i = vdW radius r_i
//   sas_like   alpha_i = (r_i + 1.4) / sqrt(2 ln 2): one atom's isosurface is its SAS sphere
// (radius alpha sqrt(-2 ln I) = r_i + 1.4); the exact SAS of the same atoms (Bondi radii +
// 1.4 A, cpu_ref/exact/sphere_union_area.h) is the area it is compared with.
// Spacings run from coarse to fine (2, 1, 0.5, 0.25 A); a finer row is skipped when the
// previous one's time x 8 (cost ~ H^-3) exceeds the row budget (--row-budget, 20 s; 6 s
// with --quick).
//
// Usage: ocular_gaussian_bench [--quick] [--only area|image|scaling] [--row-budget S]
//                              [--ribosome PATH]
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bench_util.h"
#include "common/scene/default_scene.h"
#include "common/base/error.h"
#include "common/scene/gaussian_surface.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "cpu_ref/exact/sphere_union_area.h"
#include "common/chem/structure_io.h"
#include "common/base/triangle_mesh.h"
#include "cpu_ref/render/embree_scene.h"
#include "cpu_ref/render/reference_renderer.h"
#include "cpu_ref/grids/vdb_density.h"
#include "gpu/compute/cl_context.h"
#include "gpu/raster/egl_context.h"
#include "gpu/compute/gaussian_surface_mesher.h"
#include "gpu/rt_backend.h"
#include "validate/metrics/image_metrics.h"
#include "validate/report/metrics_json.h"

#ifndef OCULAR_SOURCE_DIR
#define OCULAR_SOURCE_DIR "."
#endif

using namespace ocular;
using namespace ocular::bench;

namespace {

constexpr double kProbeA = 1.4;
constexpr double kIsovalue = 0.5;
const std::vector<double> kSpacings{2.0, 1.0, 0.5, 0.25};  // coarse to fine
constexpr double kScalingTargetS = 2.0;                     // target: 1M atoms, H = 1, PoCL

struct Options {
  bool quick = false;
  std::string only;  // "", area, image, scaling
  double row_budget_s = 20;
  bool budget_set = false;
  std::string ribosome;
};

Options parse(int argc, char** argv) {
  Options o;
  for (ArgReader args(argc, argv); args.next();) {
    const std::string a = args.flag();
    auto next = [&] { return args.value(); };
    if (a == "--quick") o.quick = true;
    else if (a == "--only") {
      o.only = next();
      if (o.only != "area" && o.only != "image" && o.only != "scaling")
        throw InputError("--only takes area, image or scaling, not '" + o.only + "'");
    } else if (a == "--row-budget") {
      o.row_budget_s = std::atof(next().c_str());
      o.budget_set = true;
    } else if (a == "--ribosome") o.ribosome = next();
    else
      throw InputError("unknown argument '" + a + "' (usage: ocular_gaussian_bench [--quick] "
                       "[--only area|image|scaling] [--row-budget S] [--ribosome PATH])");
  }
  if (o.quick && !o.budget_set) o.row_budget_s = 6;
  return o;
}

std::string resolve_path(const std::string& p) { return resolve_source_path(p, OCULAR_SOURCE_DIR); }

std::string name_of(const std::string& path) {
  size_t s = path.find_last_of('/');
  std::string n = s == std::string::npos ? path : path.substr(s + 1);
  return n.substr(0, n.find('.'));
}

// The 165k-atom ribosome (6ZU5) of ../shared/data (see its README).
std::string find_ribosome(const Options& o) {
  if (!o.ribosome.empty()) return file_exists(o.ribosome) ? o.ribosome : "";
  for (const std::string& p : {std::string(OCULAR_SOURCE_DIR) + "/../shared/data/structures/mmcif_6zu5.cif.gz",
                               std::string("../shared/data/structures/mmcif_6zu5.cif.gz"),
                               std::string("/work/shared/data/structures/mmcif_6zu5.cif.gz")})
    if (file_exists(p)) return p;
  return "";
}

// Heavy atoms without water: centers and van der Waals (Bondi) radii.
struct AtomSet {
  std::vector<Vec3d> centers;
  std::vector<double> vdw;
};

AtomSet heavy_atoms(const Structure& s) {
  AtomSet a;
  for (size_t i = 0; i < s.atom_count(); ++i) {
    if (s.flags[i] & (ATOM_WATER | ATOM_HYDROGEN)) continue;
    a.centers.push_back(s.position[i]);
    a.vdw.push_back(double(s.vdw_radius_A[i]));
  }
  return a;
}

double preset_alpha(const std::string& preset, double vdw) {
  return preset == "sas_like" ? (vdw + kProbeA) / std::sqrt(2.0 * std::log(2.0)) : vdw;
}

GaussianSurfacePrim make_prim(const AtomSet& a, const std::string& preset, double H) {
  GaussianSurfacePrim p;
  p.isovalue = kIsovalue;
  p.grid_spacing_A = H;
  p.atoms.reserve(a.centers.size());
  for (size_t i = 0; i < a.centers.size(); ++i)
    p.atoms.push_back({a.centers[i], preset_alpha(preset, a.vdw[i]), Rgb{0.8f, 0.8f, 0.8f}, int32_t(i)});
  return p;
}

double exact_sas(const AtomSet& a) {
  std::vector<double> r(a.vdw.size());
  for (size_t i = 0; i < r.size(); ++i) r[i] = a.vdw[i] + kProbeA;
  return sphere_union_area(a.centers, r).total_A2;
}

json dims_of(const DensityGridLayout& L) { return json::array({L.nx, L.ny, L.nz}); }

struct VdbRow {
  double density_s = kNaN, mesh_s = kNaN, area = kNaN;
  size_t triangles = 0;
  uint64_t vdb_bytes = 0, dense_bytes = 0;
  std::string error;
  void put(json& j, bool with_area) const {
    j["vdb_density_s"] = r6(density_s);
    j["vdb_mesh_s"] = r6(mesh_s);
    j["vdb_total_s"] = r6(density_s + mesh_s);
    if (with_area) j["vdb_area_A2"] = area;
    j["vdb_triangles"] = triangles;
    j["vdb_bytes"] = vdb_bytes;
    j["dense_bytes"] = dense_bytes;
    if (!error.empty()) j["vdb_error"] = error;
  }
};

VdbRow run_vdb(const GaussianSurfacePrim& p) {
  VdbRow r;
  try {
    VdbMeshStats st;
    TriangleMesh m = gaussian_mesh_vdb(p, &st);
    r.density_s = st.density_seconds;
    r.mesh_s = st.mesh_seconds;
    r.area = mesh_area_A2(m);
    r.triangles = m.triangle_count();
    r.vdb_bytes = st.vdb_bytes;
    r.dense_bytes = st.dense_bytes;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

struct RtRow {
  double density_s = kNaN, mc_s = kNaN, area = kNaN;
  size_t triangles = 0;
  std::string error;
  void put(json& j, bool with_area) const {
    j["rt_density_s"] = r6(density_s);
    j["rt_mc_s"] = r6(mc_s);
    j["rt_total_s"] = r6(density_s + mc_s);
    if (with_area) j["rt_area_A2"] = area;
    j["rt_triangles"] = triangles;
    if (!error.empty()) j["rt_error"] = error;
  }
};

RtRow run_rt(rt::GaussianSurfaceMesher* mesher, const GaussianSurfacePrim& p) {
  RtRow r;
  if (!mesher) {
    r.error = "no OpenCL device";
    return r;
  }
  try {
    rt::GaussianMeshOptions mo;
    mo.attributes = false;  // area and timing only
    rt::GaussianSurfaceMesh m = mesher->build(p, mo);
    r.density_s = m.stats.density_s;
    r.mc_s = m.stats.mc_s;
    r.area = mesh_area_A2(m.mesh);
    r.triangles = m.mesh.triangle_count();
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

double finite_or0(double x) { return std::isfinite(x) ? x : 0.0; }

// ---------------------------------------------------------------------------------------
// 1. gaussian_area

void bench_area(const Options& o, rt::GaussianSurfaceMesher* mesher) {
  std::vector<std::string> paths{resolve_path("scenes/structures/1crn.pdb"), resolve_path("scenes/structures/1af6.pdb"),
                                 resolve_path("scenes/structures/1aon.pdb.gz")};
  const std::string ribo = find_ribosome(o);
  if (ribo.empty())
    emit(json{{"bench", "gaussian_area"}, {"structure", "6zu5"},
              {"skipped", "the 165k-atom ribosome (../shared/data/structures/mmcif_6zu5.cif.gz) was not found"}});
  else
    paths.push_back(ribo);

  for (const std::string& path : paths) {
    const auto t_load = Clock::now();
    const Structure s = load_structure(path);
    const AtomSet a = heavy_atoms(s);
    const std::string name = name_of(path);
    std::fprintf(stderr, "%s: %zu heavy non-water atoms (of %zu), loaded in %.2f s\n", name.c_str(), a.centers.size(),
                 s.atom_count(), seconds_since(t_load));
    const auto t_sas = Clock::now();
    const double sas = exact_sas(a);
    const double sas_s = seconds_since(t_sas);
    std::fprintf(stderr, "  exact SAS %.1f A^2 in %.3f s\n", sas, sas_s);

    for (const std::string preset : {"quicksurf", "sas_like"}) {
      double last_total = 0;  // the previous (coarser) row's time
      for (double H : kSpacings) {
        const GaussianSurfacePrim p = make_prim(a, preset, H);
        const DensityGridLayout L = density_grid_layout(p, std::numeric_limits<int64_t>::max());
        json j;
        j["bench"] = "gaussian_area";
        j["structure"] = name;
        j["atoms"] = a.centers.size();
        j["preset"] = preset;
        j["H"] = H;
        j["isovalue"] = kIsovalue;
        j["cutoff_sigmas"] = p.cutoff_sigmas;
        j["dims"] = dims_of(L);
        const double predicted = 8.0 * last_total;
        if (last_total > 0 && predicted > o.row_budget_s) {
          j["predicted_s"] = r6(predicted);
          j["skipped"] = "predicted row time " + std::to_string(int(std::lround(predicted))) +
                         " s (8 x the H = " + std::to_string(2 * H).substr(0, 4) + " row) exceeds the row budget of " +
                         std::to_string(int(std::lround(o.row_budget_s))) + " s";
          emit(j);
          std::fprintf(stderr, "  %-9s H %.2f: skipped (predicted %.0f s)\n", preset.c_str(), H, predicted);
          continue;  // finer rows are skipped too (predicted from the last measured one)
        }
        const VdbRow v = run_vdb(p);
        const RtRow r = run_rt(mesher, p);
        v.put(j, true);
        r.put(j, true);
        if (std::string(preset) == "sas_like") {
          j["exact_sas_A2"] = sas;
          j["exact_sas_s"] = r6(sas_s);
          j["vdb_rel_err"] = (v.area - sas) / sas;
          j["rt_rel_err"] = (r.area - sas) / sas;
        }
        j["loadavg_1m"] = loadavg_1m();
        emit(j);
        std::fprintf(stderr, "  %-9s H %.2f: %5lldx%5lldx%5lld  vdb %.3f+%.3f s area %.1f | rt %.3f+%.3f s area %.1f\n",
                     preset.c_str(), H, (long long)L.nx, (long long)L.ny, (long long)L.nz, v.density_s, v.mesh_s,
                     v.area, r.density_s, r.mc_s, r.area);
        last_total = finite_or0(v.density_s + v.mesh_s) + finite_or0(r.density_s + r.mc_s);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------
// 2. gaussian_image

void bench_image(const Options& o, bool have_cl) {
  (void)o;
  std::string why;
  if (!have_cl || !rt::EglContext::available(&why)) {
    emit(json{{"bench", "gaussian_image"},
              {"skipped", have_cl ? "no EGL/OpenGL 4.5: " + why : std::string("no OpenCL device")}});
    return;
  }
  const std::string path = resolve_path("scenes/structures/1crn.pdb");
  const int W = 320, Hpx = 240;
  EmbreeDevice edev;
  std::unique_ptr<rt::Backend> backend;
  try {
    backend = std::make_unique<rt::Backend>();
  } catch (const DeviceError& e) {
    emit(json{{"bench", "gaussian_image"}, {"skipped", std::string("rt backend: ") + e.what()}});
    return;
  }
  for (const std::string preset : {"quicksurf", "sas_like"}) {
    Scene scene = scene_for_structure(path, ReprType::Gaussian);
    scene.image.width = W;
    scene.image.height = Hpx;
    scene.ao.method = AoMethod::None;
    scene.representations[0].selection = "not water and not hydrogen";
    scene.representations[0].isovalue = kIsovalue;
    scene.representations[0].radius_scale = 1.0;
    load_scene_structures(scene);
    SceneGeometry g = build_geometry(scene);
    if (g.gaussian_surfaces.empty()) throw InputError("1crn: no Gaussian surface built");
    // alpha = radius_scale * vdW = vdW here; sas_like: (vdW + 1.4) / sqrt(2 ln 2).
    for (GaussianAtom& at : g.gaussian_surfaces[0].atoms) at.alpha_A = preset_alpha(preset, at.alpha_A);
    const Camera cam = make_camera(scene, g);

    // The exact implicit surface (no grid; H does not matter), once per preset.
    RenderSpec ro;
    ro.spp = 4;
    ro.min_spp = 4;
    ro.ao_rays_per_sample = 1;
    ReferenceStats rs;
    const auto t_ref = Clock::now();
    EmbreeScene es(edev, g);
    const Frame ref = render_reference(es, cam, scene, ro, &rs);
    const double ref_s = seconds_since(t_ref);
    std::fprintf(stderr, "1crn %s: reference (exact implicit surface) %dx%d spp 4 in %.2f s\n", preset.c_str(), W, Hpx,
                 ref_s);

    for (double H : kSpacings) {
      g.gaussian_surfaces[0].grid_spacing_A = H;
      json j;
      j["bench"] = "gaussian_image";
      j["structure"] = "1crn";
      j["atoms"] = g.gaussian_surfaces[0].atoms.size();
      j["preset"] = preset;
      j["H"] = H;
      j["width"] = W;
      j["height"] = Hpx;
      try {
        rt::RtStats warm, st;
        Scene flat = scene;
        flat.ao.method = AoMethod::None;
        backend->render(g, cam, flat, flat.render, &warm);
        backend->clear_kept();  // the measured frame builds its mesh
        const auto t0 = Clock::now();
        const Frame test = backend->render(g, cam, flat, flat.render, &st);
        const double wall = seconds_since(t0);
        const validate::ImageMetrics m = validate::compare_frames(ref, test);
        const json mj = validate::metrics_to_json(m);
        for (const char* key : {"coverage_iou", "depth_mae_A", "depth_p99_A", "normal_mean_deg"}) j[key] = mj[key];
        j["rt_frame_s"] = r6(st.total_s);
        j["rt_frame_wall_s"] = r6(wall);
        j["rt_density_s"] = r6(st.density_s);
        j["rt_mc_s"] = r6(st.mc_s);
        j["rt_triangles"] = st.mesh_triangles;
        j["rt_first_frame_s"] = r6(warm.total_s);
        j["ref_s"] = r6(ref_s);
        j["ref_spp"] = ro.spp;
        j["gl_renderer"] = st.gl_renderer;
        std::fprintf(stderr, "  H %.2f: IoU %.4f depth MAE %.3f A p99 %.3f A normal %.2f deg, rt frame %.3f s\n", H,
                     m.coverage_iou.value_or(kNaN), m.depth_mae_A.value_or(kNaN), m.depth_p99_A.value_or(kNaN),
                     m.normal_mean_deg.value_or(kNaN), st.total_s);
      } catch (const DeviceError& e) {
        j["skipped"] = std::string("rt: ") + e.what();
      } catch (const InputError& e) {
        j["skipped"] = std::string("rt: ") + e.what();
      }
      j["loadavg_1m"] = loadavg_1m();
      emit(j);
    }
  }
}

// ---------------------------------------------------------------------------------------
// 3. gaussian_scaling

void bench_scaling(const Options& o, rt::GaussianSurfaceMesher* mesher) {
  const std::string path = resolve_path("scenes/structures/1af6.pdb");
  const AtomSet base = heavy_atoms(load_structure(path));
  const double offset = 120.0;
  for (int copies : {1, 10, 100}) {
    json j;
    j["bench"] = "gaussian_scaling";
    j["structure"] = "1af6";
    j["copies"] = copies;
    j["atoms"] = base.centers.size() * size_t(copies);
    j["H"] = 1.0;
    j["preset"] = "quicksurf";
    j["lattice_offset_A"] = offset;
    j["target_s"] = kScalingTargetS;
    j["target"] = "density + marching cubes at H = 1 A for 1M atoms <= 2 s on PoCL";
    if (o.quick && copies > 10) {
      j["skipped"] = "--quick stops at ~100k atoms";
      emit(j);
      continue;
    }
    int n = 1;
    while (n * n * n < copies) ++n;
    AtomSet a;
    a.centers.reserve(base.centers.size() * size_t(copies));
    a.vdw.reserve(a.centers.capacity());
    for (int k = 0; k < copies; ++k) {
      const Vec3d off{offset * (k % n), offset * ((k / n) % n), offset * (k / (n * n))};
      for (size_t i = 0; i < base.centers.size(); ++i) {
        a.centers.push_back(base.centers[i] + off);
        a.vdw.push_back(base.vdw[i]);
      }
    }
    const GaussianSurfacePrim p = make_prim(a, "quicksurf", 1.0);
    const DensityGridLayout L = density_grid_layout(p, std::numeric_limits<int64_t>::max());
    j["dims"] = dims_of(L);
    j["lattice"] = n;
    const RtRow r = run_rt(mesher, p);
    r.put(j, false);
    const VdbRow v = run_vdb(p);
    v.put(j, false);
    if (a.centers.size() >= 900000 && r.error.empty()) j["target_met"] = (r.density_s + r.mc_s) <= kScalingTargetS;
    j["loadavg_1m"] = loadavg_1m();
    emit(j);
    std::fprintf(stderr, "scaling x%-3d %8zu atoms: rt %.3f + %.3f s (%zu tris) | vdb %.3f + %.3f s\n", copies,
                 a.centers.size(), r.density_s, r.mc_s, r.triangles, v.density_s, v.mesh_s);
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    std::unique_ptr<rt::ClContext> cl;
    std::unique_ptr<rt::GaussianSurfaceMesher> mesher;
    std::string cl_why, cl_device;
    double setup_s = kNaN;
    try {
      if (rt::ClContext::available(&cl_why)) {
        const auto t0 = Clock::now();
        cl = std::make_unique<rt::ClContext>();
        mesher = std::make_unique<rt::GaussianSurfaceMesher>(*cl);
        // Warm-up: kernel builds and first allocations stay out of the rows.
        GaussianSurfacePrim w;
        w.atoms.push_back({Vec3d{0, 0, 0}, 1.5, Rgb{1, 1, 1}, 0});
        w.atoms.push_back({Vec3d{1.5, 0, 0}, 1.5, Rgb{1, 1, 1}, 1});
        rt::GaussianMeshOptions mo;
        mo.attributes = false;  // the options run_rt uses (each variant builds its own kernels)
        mesher->build(w, mo);
        mesher->build(w);        // and the renderer's (attributes on)
        setup_s = seconds_since(t0);
        cl_device = cl->describe();
      }
    } catch (const DeviceError& e) {
      cl_why = e.what();
      mesher.reset();
      cl.reset();
    }

    json m = machine_meta();
    m["mode"] = o.quick ? "quick" : "full";
    m["only"] = o.only.empty() ? json(nullptr) : json(o.only);
    m["row_budget_s"] = o.row_budget_s;
    m["isovalue"] = kIsovalue;
    m["probe_A"] = kProbeA;
    m["presets"] = {{"quicksurf", "alpha = vdW radius"}, {"sas_like", "alpha = (vdW + 1.4) / sqrt(2 ln 2)"}};
    m["atoms_selected"] = "not water and not hydrogen";
    m["cl_device"] = cl ? json(cl_device) : json(nullptr);
    m["cl_setup_s"] = r6(setup_s);
    m["loadavg_1m"] = loadavg_1m();
    emit(m);
    if (!cl) {
      std::fprintf(stderr, "note: no OpenCL device (%s): rt columns and rows are skipped\n", cl_why.c_str());
      emit(json{{"bench", "rt"}, {"skipped", "no OpenCL device: " + cl_why}});
    } else {
      std::fprintf(stderr, "OpenCL: %s (setup + kernel builds %.2f s)\n", cl_device.c_str(), setup_s);
    }

    if (o.only.empty() || o.only == "area") bench_area(o, mesher.get());
    if (o.only.empty() || o.only == "image") bench_image(o, cl != nullptr);
    if (o.only.empty() || o.only == "scaling") bench_scaling(o, mesher.get());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ocular_gaussian_bench: %s\n", e.what());
    return 1;
  }
}
