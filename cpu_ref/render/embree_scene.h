// The reference backend's lowering of SceneGeometry into Embree 3: the one place where
// primitives become Embree geometry. Spheres use Embree's native sphere primitive for
// traversal; cylinders are user geometry with an exact double-precision intersector.
// Gaussian density surfaces are user geometry (one primitive per surface) whose callbacks
// run the exact root finder of cpu_ref/exact/gaussian_implicit.h (double precision, guaranteed
// first crossing); their hits carry the analytic normal, the density-weighted color and
// the dominant atom. Triangle meshes (given beside the geometry) are Embree triangles; their
// hits are recomputed in double precision, with the vertex normals, colors interpolated
// and the atom of the nearest vertex. Solvent excluded surfaces are user geometry with one
// primitive per patch (cpu_ref/render/ses_patch_geometry.h: exact double-precision patch tests). Every reported hit is
// recomputed in double precision on the winning primitive, so t, the position and the normal are exact (to double
// rounding), not Embree's float. Geometry is stored relative to the center of its bounds (camera-relative numerics): a
// molecule 1e5 A from the origin renders like one at the origin.
#pragma once
#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "common/base/last_built.h"
#include "common/render/camera.h"
#include "common/base/triangle_mesh.h"
#include "common/scene/geometry.h"

namespace ocular {

class GaussianImplicit;
class SesPatchGeometry;

// RAII Embree device; Embree errors become DeviceError.
class EmbreeDevice {
 public:
  EmbreeDevice();
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;
  RTCDevice get() const { return device_; }

 private:
  RTCDevice device_ = nullptr;
};

// Solvent excluded surfaces kept from one scene to the next (ref::Backend holds it; entry k
// for the scene's SES k): a surface whose atoms, probe and the scene's origin shift did not
// change is not built again (Contour-Buildup and the concave clip detection are most of
// what building an SES scene costs).
using SesPatchCache =
    std::vector<LastBuilt<std::pair<SesSurfacePrim, Vec3d>, std::shared_ptr<const SesPatchGeometry>>>;

struct SurfaceHit {
  double t = 0;            // distance along the (unit) ray direction
  Vec3d position;          // world space
  Vec3d normal;            // unit, world space, facing the ray origin (dot(normal, dir) <= 0)
  Rgb albedo;
  int32_t atom_id = -1;
};

class EmbreeScene {
 public:
  // `meshes`: explicit triangle meshes drawn with the geometry (ref::RenderOptions::meshes).
  // `ses_cache`: where the solvent excluded surfaces are looked up and kept (none: built).
  EmbreeScene(const EmbreeDevice& device, const SceneGeometry& geometry, const std::vector<TriangleMesh>& meshes = {},
              SesPatchCache* ses_cache = nullptr);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Nearest hit of the ray in (tmin, tmax); false when nothing is hit.
  bool intersect(const Ray& ray, double tmin, double tmax, SurfaceHit* hit) const;
  // True when anything lies on the segment origin + t*dir, t in (tmin, tmax).
  bool occluded(const Vec3d& origin, const Vec3d& dir, double tmin, double tmax) const;

  // Offset for secondary rays leaving a surface point at `p`: large enough to clear
  // float traversal error, tiny against atomic sizes (scaled to the local magnitude).
  double ray_epsilon(const Vec3d& p) const;

  double build_seconds() const { return build_seconds_; }
  size_t ses_reused() const { return ses_reused_; }  // surfaces taken from the cache
  const Vec3d& origin_shift() const { return shift_; }
  // Spheres, cylinders and Gaussian surfaces (one each).
  size_t primitive_count() const {
    size_t n = spheres_.size() + cylinders_.size() + gaussians_.size();
    for (const LocalMesh& m : meshes_) n += m.indices.size() / 3;
    return n + ses_prims_.size();
  }

 private:
  struct LocalSphere { Vec3d c; double r; };
  struct LocalCylinder { Vec3d p0, p1; double r; bool cap0, cap1; };
  struct LocalMesh {
    unsigned geom = RTC_INVALID_GEOMETRY_ID;
    std::vector<Vec3d> positions;  // local frame, exactly the mesh's vertices
    std::vector<Vec3f> normals;
    std::vector<Rgb> colors;
    std::vector<int32_t> atom_ids;
    std::vector<uint32_t> indices;
  };
  void hit_mesh(const LocalMesh& m, unsigned prim, const Vec3d& org, const Vec3d& dir, double tmin, double tmax,
                float u, float v, double* t, Vec3d* n, SurfaceHit* hit) const;
  static void cylinder_bounds_cb(const struct RTCBoundsFunctionArguments* args);
  static void cylinder_intersect_cb(const struct RTCIntersectFunctionNArguments* args);
  static void cylinder_occluded_cb(const struct RTCOccludedFunctionNArguments* args);
  static void gaussian_bounds_cb(const struct RTCBoundsFunctionArguments* args);
  static void gaussian_intersect_cb(const struct RTCIntersectFunctionNArguments* args);
  static void gaussian_occluded_cb(const struct RTCOccludedFunctionNArguments* args);
  static void ses_bounds_cb(const struct RTCBoundsFunctionArguments* args);
  static void ses_intersect_cb(const struct RTCIntersectFunctionNArguments* args);
  static void ses_occluded_cb(const struct RTCOccludedFunctionNArguments* args);

  RTCScene scene_ = nullptr;
  unsigned sphere_geom_ = RTC_INVALID_GEOMETRY_ID, cylinder_geom_ = RTC_INVALID_GEOMETRY_ID,
           gaussian_geom_ = RTC_INVALID_GEOMETRY_ID, ses_geom_ = RTC_INVALID_GEOMETRY_ID;
  Vec3d shift_;
  double extent_ = 1;
  std::vector<LocalSphere> spheres_;
  std::vector<LocalCylinder> cylinders_;
  std::vector<Rgb> sphere_color_, cylinder_color_;
  std::vector<int32_t> sphere_id_, cylinder_id_;
  std::vector<std::unique_ptr<GaussianImplicit>> gaussians_;  // non-empty surfaces, local frame
  std::vector<LocalMesh> meshes_;
  std::vector<std::shared_ptr<const SesPatchGeometry>> ses_;  // one per surface, local frame
  size_t ses_reused_ = 0;
  struct SesPrim { uint32_t surface, prim; };
  std::vector<SesPrim> ses_prims_;
  double build_seconds_ = 0;
};

}  // namespace ocular
