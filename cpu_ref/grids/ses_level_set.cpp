#include "cpu_ref/grids/ses_level_set.h"
#include "common/base/timer.h"
#include "common/base/math.h"

#include <openvdb/tools/LevelSetFilter.h>
#include <openvdb/tools/LevelSetMeasure.h>
#include <openvdb/tools/LevelSetRebuild.h>
#include <openvdb/tools/ParticlesToLevelSet.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/base/error.h"

namespace ocular {

namespace {


// The particle list interface of ParticlesToLevelSet: positions relative to the grid's
// origin (the rasterization grid has no translation), radius = SAS radius.
struct SasParticles {
  using PosType = openvdb::Vec3R;
  const std::vector<Vec3d>* centers;
  const std::vector<double>* radii;
  Vec3d origin;
  double probe;
  size_t size() const { return centers->size(); }
  void getPos(size_t n, openvdb::Vec3R& p) const {
    const Vec3d c = (*centers)[n] - origin;
    p = openvdb::Vec3R(c.x, c.y, c.z);
  }
  void getPosRad(size_t n, openvdb::Vec3R& p, openvdb::Real& r) const {
    getPos(n, p);
    r = (*radii)[n] + probe;
  }
};

void check_input(const std::vector<Vec3d>& centers, const std::vector<double>& radii, double probe, double voxel,
                 int half_width) {
  if (centers.size() != radii.size())
    throw InputError("SES level set: " + std::to_string(centers.size()) + " centers but " +
                     std::to_string(radii.size()) + " radii");
  if (centers.empty()) throw InputError("SES level set: no atoms");
  for (size_t i = 0; i < centers.size(); ++i) {
    if (!is_finite(centers[i]))
      throw InputError("SES level set: atom " + std::to_string(i) + " has a non-finite center");
    if (!(radii[i] > 0) || !std::isfinite(radii[i]))
      throw InputError("SES level set: atom " + std::to_string(i) + " has a radius that is not a positive number");
  }
  if (!(probe >= 0) || !std::isfinite(probe))
    throw InputError("SES level set: the probe radius must be >= 0 and finite");
  if (!(voxel > 0) || !std::isfinite(voxel)) throw InputError("SES level set: the voxel size must be a "
                                                              "positive number");
  if (half_width < 3 || half_width > 64)
    throw InputError("SES level set: the narrow band half width must be 3 to 64 voxels, not " +
                     std::to_string(half_width));
}

}  // namespace

SesLevelSet ses_level_set(const std::vector<Vec3d>& centers, const std::vector<double>& vdw_radii, double probe_A,
                          double voxel_A, int half_width_voxels, const SesLevelSetOptions& options) {
  const int64_t max_band_voxels = options.max_voxels;
  const auto t0 = std::chrono::steady_clock::now();
  check_input(centers, vdw_radii, probe_A, voxel_A, half_width_voxels);
  const double h = voxel_A, w = half_width_voxels * h;

  Bounds3d box;
  double r_min = HUGE_VAL, r_max = 0;
  for (size_t i = 0; i < centers.size(); ++i) {
    box.add(centers[i]);
    r_min = std::min(r_min, vdw_radii[i] + probe_A);
    r_max = std::max(r_max, vdw_radii[i] + probe_A);
  }
  if (r_min < h) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "SES level set: a %g A voxel is larger than the smallest solvent-accessible radius (%g A): use a "
                  "smaller voxel",
                  h, r_min);
    throw InputError(buf);
  }
  // Size check before anything is allocated. ParticlesToLevelSet writes every voxel of each
  // sphere grown by the band (the interior as inactive values) before pruning: bound that by
  // the sum of the grown balls' volumes, capped by the bounding box of the whole band.
  const Vec3d ext = box.extent() + Vec3d{1, 1, 1} * (2 * (r_max + w) + 2 * h);
  const double box_voxels = std::ceil(ext.x / h) * std::ceil(ext.y / h) * std::ceil(ext.z / h);
  double ball_voxels = 0;
  for (size_t i = 0; i < centers.size(); ++i) {
    const double R = vdw_radii[i] + probe_A + w + h;
    ball_voxels += 4.0 / 3.0 * kPi * R * R * R / (h * h * h);
  }
  const double need = std::min(box_voxels, ball_voxels);
  const double max_index = std::max({ext.x, ext.y, ext.z}) / h;
  if (!(need <= double(max_band_voxels)) || !(max_index < double(1 << 30))) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "SES level set: %zu atoms at a %g A voxel (band %d voxels) would need about %.3g voxels (%.3g GiB "
                  "at 4 bytes a voxel); the limit is %.3g voxels (%.3g GiB): use a larger voxel",
                  centers.size(), h, half_width_voxels, need, need * 4 / 1073741824.0, double(max_band_voxels),
                  double(max_band_voxels) * 4 / 1073741824.0);
    throw InputError(buf);
  }

  openvdb::initialize();
  SesLevelSet out;
  out.origin_A = box.center();
  out.voxel_A = h;
  out.probe_A = probe_A;
  out.half_width_voxels = half_width_voxels;

  // 1. The SAS union, in a frame centered on the atoms (no translation while rasterizing).
  openvdb::FloatGrid::Ptr grid = openvdb::createLevelSet<openvdb::FloatGrid>(h, float(half_width_voxels));
  {
    SasParticles particles{&centers, &vdw_radii, out.origin_A, probe_A};
    openvdb::tools::ParticlesToLevelSet<openvdb::FloatGrid> raster(*grid);
    raster.setRmin(0);                      // every sphere counts (r_min >= 1 voxel is checked above)
    raster.setRmax(r_max / h + 1);          // the default (100 voxels) would drop large spheres
    raster.rasterizeSpheres(particles);
    raster.finalize(/*prune=*/true);
    if (raster.ignoredParticles()) throw DeviceError("SES level set: OpenVDB ignored some spheres");
  }
  out.sas_active_voxels = grid->activeVoxelCount();
  out.sas_bytes = grid->memUsage();
  out.rasterize_seconds = seconds_since(t0);

  // 2-3. Re-normalize, then erode by the probe radius (positive offset = inward).
  const auto t1 = std::chrono::steady_clock::now();
  if (probe_A > 0 && options.method == SesOffsetMethod::kFilter) {
    openvdb::tools::LevelSetFilter<openvdb::FloatGrid> filter(*grid);
    filter.normalize();
    filter.offset(float(probe_A));
  } else if (probe_A > 0) {
    const float in_band = float(std::ceil(probe_A / h) + half_width_voxels + 1);
    openvdb::FloatGrid::Ptr deep = openvdb::tools::levelSetRebuild(*grid, 0.0f, float(half_width_voxels), in_band);
    out.sas_bytes = std::max<uint64_t>(out.sas_bytes, deep->memUsage());
    grid.reset();
    grid = openvdb::tools::levelSetRebuild(*deep, float(-probe_A), float(half_width_voxels));
  }
  out.offset_seconds = seconds_since(t1);

  grid->setName("ses");
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  grid->insertMeta("probe_A", openvdb::DoubleMetadata(probe_A));
  grid->insertMeta("voxel_A", openvdb::DoubleMetadata(h));
  out.active_voxels = grid->activeVoxelCount();
  out.bytes = grid->memUsage();

  // 4. Measures (the voxel size is all they need of the transform).
  const auto t2 = std::chrono::steady_clock::now();
  out.area_A2 = openvdb::tools::levelSetArea(*grid, true);
  out.volume_A3 = openvdb::tools::levelSetVolume(*grid, true);
  out.measure_seconds = seconds_since(t2);

  if (options.mesh) {
    const auto t3 = std::chrono::steady_clock::now();
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> tris;
    std::vector<openvdb::Vec4I> quads;
    openvdb::tools::volumeToMesh(*grid, points, tris, quads, 0.0, 0.0);  // local frame: float points stay precise
    auto p = [&](uint32_t v) {
      return Vec3d{double(points[v].x()), double(points[v].y()), double(points[v].z())};
    };
    double area = 0, vol6 = 0;
    auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
      const Vec3d pa = p(a), pb = p(b), pc = p(c);
      const Vec3d n = cross(pb - pa, pc - pa);
      area += 0.5 * length(n);
      vol6 += dot(pa, cross(pb, pc));
    };
    for (const openvdb::Vec3I& t : tris) add(t[0], t[1], t[2]);
    for (const openvdb::Vec4I& q : quads) {
      add(q[0], q[1], q[2]);
      add(q[0], q[2], q[3]);
    }
    out.mesh_area_A2 = area;
    // For a level set grid, volumeToMesh winds its polygons clockwise seen from outside
    // (measured: the signed sum is negative for a sphere; the test checks the volume).
    out.mesh_volume_A3 = -vol6 / 6;
    out.mesh_triangles = tris.size() + 2 * quads.size();
    out.mesh_seconds = seconds_since(t3);
  }

  openvdb::math::Transform::Ptr xf = openvdb::math::Transform::createLinearTransform(h);
  xf->postTranslate(openvdb::Vec3d(out.origin_A.x, out.origin_A.y, out.origin_A.z));
  grid->setTransform(xf);
  out.grid = grid;
  out.seconds = seconds_since(t0);
  return out;
}

}  // namespace ocular
