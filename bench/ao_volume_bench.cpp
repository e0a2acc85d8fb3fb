// ocular_ao_volume_bench: the OpenCL AO density volume (gpu/compute/ao_volume_builder.h) on real
// structures and on tiled copies of 1AF6 up to ~1M atoms, to show its cost per atom.
//
// stdout: one JSON object per line; stderr: human notes. Lines:
//   {"bench":"ao_volume_setup", "device":..., "setup_s":...}   context + kernel compile
//   {"bench":"ao_volume", "structure":..., "repr":..., "atoms":..., "spheres":...,
//    "cylinders":..., "resolution":..., "voxels":..., "upload_s":..., "kernel_s":...,
//    "readback_s":..., "total_s":..., "first_s":..., "runs":..., "device":...}
// Steady state: a warm-up build first (first_s: that build, with its buffer allocations
// and the device's lazy kernel finalisation), then the median of `runs` builds of each
// field separately. total_s is the host wall time of AoVolumeBuilder::build() (bounds,
// layout, packing, transfers, kernels, readback); the phases are from event profiling.
// Builds reuse the output AoVolume, as a per-frame renderer does.
//
// Usage: ocular_ao_volume_bench [--runs N] [--resolutions 32,64,128] [--max-copies N] [--quick]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "bench/bench_util.h"
#include "common/scene/default_scene.h"
#include "common/base/error.h"
#include "common/scene/representation.h"
#include "common/chem/structure_io.h"
#include "gpu/compute/ao_volume_builder.h"
#include "gpu/compute/cl_context.h"

#ifndef OCULAR_SOURCE_DIR
#define OCULAR_SOURCE_DIR "."
#endif

using namespace ocular;
using namespace ocular::rt;
using namespace ocular::bench;
using json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  int runs = 15;
  std::vector<int> resolutions{32, 64, 128};
  int max_copies = 96;   // 96 x 1AF6 ~ 1M atoms
};

Options parse(int argc, char** argv) {
  Options o;
  for (ArgReader args(argc, argv); args.next();) {
    const std::string a = args.flag();
    auto next = [&] { return args.value(); };
    if (a == "--runs") {
      o.runs = std::max(1, std::atoi(next().c_str()));
    } else if (a == "--resolutions") {
      o.resolutions.clear();
      std::stringstream ss(next());
      for (std::string t; std::getline(ss, t, ',');) o.resolutions.push_back(std::atoi(t.c_str()));
    } else if (a == "--max-copies") {
      o.max_copies = std::max(1, std::atoi(next().c_str()));
    } else if (a == "--quick") {
      o.runs = 5;
      o.max_copies = 8;
    } else {
      throw InputError("unknown argument '" + a + "' (see the usage line in bench/ao_volume_bench.cpp)");
    }
  }
  return o;
}

std::string resolve_path(const std::string& p) { return bench::resolve_source_path(p, OCULAR_SOURCE_DIR); }

// The library path: load_structure -> scene_for_structure -> build_geometry.
SceneGeometry geometry_of(const std::string& path, ReprType repr, size_t* atoms) {
  const std::string resolved = resolve_path(path);
  Scene scene = scene_for_structure(resolved, repr);
  scene.structures[0].data = std::make_shared<const Structure>(load_structure(resolved));
  load_scene_structures(scene);  // nothing left to load; kept for the canonical sequence
  *atoms = scene.structures[0].data->atom_count();
  return build_geometry(scene);
}

// `copies` copies of g on a grid of cells with a 2 A gap, as close to a cube as fits.
SceneGeometry tiled(const SceneGeometry& g, int copies) {
  const Bounds3d b = g.bounds();
  const Vec3d cell = b.extent() + Vec3d{2, 2, 2};
  int n = 1;
  while (n * n * n < copies) ++n;
  SceneGeometry out;
  out.spheres.reserve(g.spheres.size() * size_t(copies));
  out.cylinders.reserve(g.cylinders.size() * size_t(copies));
  for (int k = 0; k < copies; ++k) {
    const Vec3d off{cell.x * (k % n), cell.y * ((k / n) % n), cell.z * (k / (n * n))};
    for (SpherePrim s : g.spheres) {
      s.center += off;
      out.spheres.push_back(s);
    }
    for (CylinderPrim c : g.cylinders) {
      c.p0 += off;
      c.p1 += off;
      out.cylinders.push_back(c);
    }
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void run_case(AoVolumeBuilder& builder, const std::string& device, const std::string& name, const char* repr,
              size_t atoms, const SceneGeometry& g, int resolution, int runs) {
  AoVolumeParams params;
  params.resolution = resolution;
  AoVolume v;
  AoVolumeTimings t;
  auto t0 = Clock::now();
  builder.build(g, params, &v, &t);  // warm-up: allocations, lazy kernel finalisation
  const double first_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::vector<double> up, ker, rb, tot;
  for (int r = 0; r < runs; ++r) {
    t0 = Clock::now();
    builder.build(g, params, &v, &t);
    tot.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    up.push_back(t.upload_s);
    ker.push_back(t.kernel_s);
    rb.push_back(t.readback_s);
  }
  json j;
  j["bench"] = "ao_volume";
  j["structure"] = name;
  j["repr"] = repr;
  j["atoms"] = atoms;
  j["spheres"] = g.spheres.size();
  j["cylinders"] = g.cylinders.size();
  j["resolution"] = resolution;
  j["voxels"] = v.voxel_count();
  j["dims"] = {v.nx, v.ny, v.nz};
  j["upload_s"] = median(up);
  j["kernel_s"] = median(ker);
  j["readback_s"] = median(rb);
  j["total_s"] = median(tot);
  j["first_s"] = first_s;
  j["runs"] = runs;
  j["device"] = device;
  std::cout << j.dump() << std::endl;
  std::fprintf(
      stderr,
      "%-12s %-5s %8zu atoms  res %3d  %4dx%4dx%4d  total %8.3f ms (upload %.3f, kernels %.3f, readback %.3f)\n",
      name.c_str(), repr, atoms, resolution, v.nx, v.ny, v.nz, median(tot) * 1e3, median(up) * 1e3, median(ker) * 1e3,
      median(rb) * 1e3);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    std::string why;
    if (!ClContext::available(&why)) {
      std::fprintf(stderr, "ocular_ao_volume_bench: no OpenCL device: %s\n", why.c_str());
      return 2;
    }
    auto t0 = Clock::now();
    ClContext cl;
    AoVolumeBuilder builder(cl);
    const double setup_s = std::chrono::duration<double>(Clock::now() - t0).count();
    const std::string device = cl.describe();
    std::cout << json{{"bench", "ao_volume_setup"}, {"device", device}, {"setup_s", setup_s}}.dump() << std::endl;
    std::fprintf(stderr, "device: %s\nsetup (context + kernel compile): %.3f s\n", device.c_str(), setup_s);

    size_t crn_atoms = 0, af6_atoms = 0, af6_bs_atoms = 0;
    const SceneGeometry crn = geometry_of("scenes/structures/1crn.pdb", ReprType::Spacefill, &crn_atoms);
    const SceneGeometry af6 = geometry_of("scenes/structures/1af6.pdb", ReprType::Spacefill, &af6_atoms);
    const SceneGeometry af6_bs = geometry_of("scenes/structures/1af6.pdb", ReprType::BallAndStick, &af6_bs_atoms);
    for (int res : o.resolutions) {
      run_case(builder, device, "1crn", "spacefill", crn_atoms, crn, res, o.runs);
      run_case(builder, device, "1af6", "spacefill", af6_atoms, af6, res, o.runs);
      run_case(builder, device, "1af6", "ball_and_stick", af6_bs_atoms, af6_bs, res, o.runs);
    }
    // Linear cost: tiled copies of 1AF6 (resolution fixed at the first one given).
    for (int copies : {1, 2, 4, 8, 16, 32, 64, 96}) {
      if (copies > o.max_copies) break;
      const SceneGeometry g = tiled(af6, copies);
      run_case(builder, device, "1af6x" + std::to_string(copies), "spacefill", af6_atoms * size_t(copies), g,
               o.resolutions.front(), std::max(3, o.runs / (copies >= 32 ? 3 : 1)));
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ocular_ao_volume_bench: %s\n", e.what());
    return 1;
  }
}
