#include "cpu_ref/render/embree_scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "common/base/error.h"
#include "cpu_ref/exact/gaussian_implicit.h"
#include "cpu_ref/render/ray_cylinder.h"
#include "cpu_ref/render/ray_sphere.h"
#include "cpu_ref/render/ray_triangle.h"
#include "cpu_ref/render/ses_patch_geometry.h"

namespace ocular {

namespace {

void embree_error(void*, RTCError code, const char* str) {
  throw DeviceError(std::string("Embree error ") + std::to_string(int(code)) + ": " + (str ? str : ""));
}

// An intersect context that also carries the ray in double precision (local frame), so
// user geometry intersects exactly what the caller asked, not its float rounding.
struct DoubleRayContext {
  RTCIntersectContext base;
  Vec3d org;  // local frame
  Vec3d dir;
  // The exact t and primitive of the last Gaussian-surface hit accepted (the winner when
  // the final geomID is the Gaussian geometry: every later accepted hit is nearer).
  double gaussian_t = 0;
  unsigned gaussian_prim = RTC_INVALID_GEOMETRY_ID;
  // The same for the SES patches: the exact hit of the last accepted patch.
  SesPatchHit ses_hit;
};

// Outward-rounded float box of a double box.
void set_float_bounds(RTCBounds* o, const Bounds3d& b) {
  auto down = [](double x) { return std::nextafter(float(x), -std::numeric_limits<float>::infinity()); };
  auto up = [](double x) { return std::nextafter(float(x), std::numeric_limits<float>::infinity()); };
  o->lower_x = down(b.lo.x); o->lower_y = down(b.lo.y); o->lower_z = down(b.lo.z);
  o->upper_x = up(b.hi.x); o->upper_y = up(b.hi.y); o->upper_z = up(b.hi.z);
}

void set_float_ray(RTCRay* r, const Vec3d& org, const Vec3d& dir, double tmin, double tmax) {
  r->org_x = float(org.x); r->org_y = float(org.y); r->org_z = float(org.z);
  r->dir_x = float(dir.x); r->dir_y = float(dir.y); r->dir_z = float(dir.z);
  r->tnear = float(std::max(0.0, tmin));
  r->tfar = std::isfinite(tmax) ? float(tmax) : std::numeric_limits<float>::infinity();
  r->time = 0;
  r->mask = 0xFFFFFFFFu;
  r->id = 0;
  r->flags = 0;
}

// A user geometry's accepted hit: the float t and normal Embree keeps, and the ids.
void record_hit(const RTCIntersectFunctionNArguments* args, double t, const Vec3d& n) {
  RTCRayHit* rh = reinterpret_cast<RTCRayHit*>(args->rayhit);  // N == 1: rtcIntersect1 only
  rh->ray.tfar = float(t);
  rh->hit.Ng_x = float(n.x); rh->hit.Ng_y = float(n.y); rh->hit.Ng_z = float(n.z);
  rh->hit.u = 0; rh->hit.v = 0;
  rh->hit.primID = args->primID;
  rh->hit.geomID = args->geomID;
  rh->hit.instID[0] = args->context->instID[0];
}

}  // namespace

EmbreeDevice::EmbreeDevice() {
  device_ = rtcNewDevice(nullptr);
  if (!device_)
    throw DeviceError("Embree: cannot create a device (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
  rtcSetDeviceErrorFunction(device_, embree_error, nullptr);
}

EmbreeDevice::~EmbreeDevice() {
  if (device_) rtcReleaseDevice(device_);
}

EmbreeScene::EmbreeScene(const EmbreeDevice& device, const SceneGeometry& geometry,
                         const std::vector<TriangleMesh>& meshes, SesPatchCache* ses_cache) {
  auto t0 = std::chrono::steady_clock::now();
  Bounds3d b = geometry.bounds();
  for (const TriangleMesh& m : meshes)
    for (size_t v = 0; v < m.vertex_count(); ++v) b.add(m.world_position(v));
  shift_ = b.empty() ? Vec3d{0, 0, 0} : b.center();
  if (!b.empty()) {
    Vec3d e = b.extent();
    extent_ = std::max({1.0, e.x, e.y, e.z});
  }
  scene_ = rtcNewScene(device.get());
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);

  if (!geometry.spheres.empty()) {
    const size_t n = geometry.spheres.size();
    spheres_.reserve(n); sphere_color_.reserve(n); sphere_id_.reserve(n);
    RTCGeometry g = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                          4 * sizeof(float), n));
    for (size_t i = 0; i < n; ++i) {
      const SpherePrim& s = geometry.spheres[i];
      LocalSphere ls{s.center - shift_, s.radius};
      spheres_.push_back(ls);
      sphere_color_.push_back(s.color);
      sphere_id_.push_back(s.atom_id);
      // Pad the float radius by a few ulps so float traversal never culls a hit that
      // the exact double-precision test would report.
      v[4 * i + 0] = float(ls.c.x);
      v[4 * i + 1] = float(ls.c.y);
      v[4 * i + 2] = float(ls.c.z);
      v[4 * i + 3] =
          float(ls.r * (1 + 1e-6) + 1e-6 * std::max({std::fabs(ls.c.x), std::fabs(ls.c.y), std::fabs(ls.c.z)}));
    }
    rtcCommitGeometry(g);
    sphere_geom_ = rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
  }
  if (!geometry.cylinders.empty()) {
    const size_t n = geometry.cylinders.size();
    cylinders_.reserve(n); cylinder_color_.reserve(n); cylinder_id_.reserve(n);
    for (const CylinderPrim& c : geometry.cylinders) {
      cylinders_.push_back({c.p0 - shift_, c.p1 - shift_, c.radius, c.cap0, c.cap1});
      cylinder_color_.push_back(c.color);
      cylinder_id_.push_back(c.atom_id);
    }
    RTCGeometry g = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, unsigned(n));
    rtcSetGeometryUserData(g, this);
    rtcSetGeometryBoundsFunction(g, cylinder_bounds_cb, this);
    rtcSetGeometryIntersectFunction(g, cylinder_intersect_cb);
    rtcSetGeometryOccludedFunction(g, cylinder_occluded_cb);
    rtcCommitGeometry(g);
    cylinder_geom_ = rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
  }
  for (const GaussianSurfacePrim& gs : geometry.gaussian_surfaces) {
    auto gi = std::make_unique<GaussianImplicit>(gs, shift_);
    if (!gi->empty()) gaussians_.push_back(std::move(gi));
  }
  if (!gaussians_.empty()) {
    RTCGeometry g = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, unsigned(gaussians_.size()));
    rtcSetGeometryUserData(g, this);
    rtcSetGeometryBoundsFunction(g, gaussian_bounds_cb, this);
    rtcSetGeometryIntersectFunction(g, gaussian_intersect_cb);
    rtcSetGeometryOccludedFunction(g, gaussian_occluded_cb);
    rtcCommitGeometry(g);
    gaussian_geom_ = rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
  }
  if (ses_cache) ses_cache->resize(geometry.ses_surfaces.size());
  for (size_t i = 0; i < geometry.ses_surfaces.size(); ++i) {
    const SesSurfacePrim& ss = geometry.ses_surfaces[i];
    auto build = [&] { return std::shared_ptr<const SesPatchGeometry>(std::make_shared<SesPatchGeometry>(ss, shift_)); };
    bool reused = false;
    std::shared_ptr<const SesPatchGeometry> sg = ses_cache ? (*ses_cache)[i].get({ss, shift_}, build, &reused) : build();
    ses_reused_ += reused;
    for (size_t k = 0; k < sg->primitive_count(); ++k) ses_prims_.push_back({uint32_t(ses_.size()), uint32_t(k)});
    ses_.push_back(std::move(sg));
  }
  if (!ses_prims_.empty()) {
    if (ses_prims_.size() > size_t(UINT32_MAX)) throw InputError("solvent excluded surface: too many patches");
    RTCGeometry g = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, unsigned(ses_prims_.size()));
    rtcSetGeometryUserData(g, this);
    rtcSetGeometryBoundsFunction(g, ses_bounds_cb, this);
    rtcSetGeometryIntersectFunction(g, ses_intersect_cb);
    rtcSetGeometryOccludedFunction(g, ses_occluded_cb);
    rtcCommitGeometry(g);
    ses_geom_ = rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
  }
  for (const TriangleMesh& tm : meshes) {
    if (tm.triangle_count() == 0) continue;
    for (uint32_t i : tm.indices)
      if (i >= tm.vertex_count()) throw InputError("triangle mesh: a vertex index is out of range");
    LocalMesh m;
    m.positions.reserve(tm.vertex_count());
    for (size_t v = 0; v < tm.vertex_count(); ++v) m.positions.push_back(tm.world_position(v) - shift_);
    m.normals = tm.normals;
    m.colors = tm.colors;
    m.atom_ids = tm.atom_ids;
    m.indices = tm.indices;
    RTCGeometry g = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                           3 * sizeof(float), m.positions.size()));
    for (size_t v = 0; v < m.positions.size(); ++v) {
      vb[3 * v] = float(m.positions[v].x);
      vb[3 * v + 1] = float(m.positions[v].y);
      vb[3 * v + 2] = float(m.positions[v].z);
    }
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                              3 * sizeof(unsigned), m.indices.size() / 3));
    for (size_t i = 0; i < m.indices.size(); ++i) ib[i] = m.indices[i];
    rtcCommitGeometry(g);
    m.geom = rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
    meshes_.push_back(std::move(m));
  }
  rtcCommitScene(scene_);
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

EmbreeScene::~EmbreeScene() {  // out of line: GaussianImplicit is complete here
  if (scene_) rtcReleaseScene(scene_);
}

double EmbreeScene::ray_epsilon(const Vec3d& p) const {
  Vec3d l = p - shift_;
  double m = std::max({std::fabs(l.x), std::fabs(l.y), std::fabs(l.z), 1.0});
  return 1e-5 * (1.0 + m);
}

void EmbreeScene::cylinder_bounds_cb(const RTCBoundsFunctionArguments* args) {
  const auto* self = static_cast<const EmbreeScene*>(args->geometryUserPtr);
  const LocalCylinder& c = self->cylinders_[args->primID];
  Bounds3d b = cylinder_bounds(c.p0, c.p1, c.r);
  // Round outwards so the float box contains the double one.
  auto down = [](double x) { return std::nextafter(float(x), -std::numeric_limits<float>::infinity()); };
  auto up = [](double x) { return std::nextafter(float(x), std::numeric_limits<float>::infinity()); };
  args->bounds_o->lower_x = down(b.lo.x);
  args->bounds_o->lower_y = down(b.lo.y);
  args->bounds_o->lower_z = down(b.lo.z);
  args->bounds_o->upper_x = up(b.hi.x); args->bounds_o->upper_y = up(b.hi.y); args->bounds_o->upper_z = up(b.hi.z);
}

void EmbreeScene::cylinder_intersect_cb(const RTCIntersectFunctionNArguments* args) {
  if (!args->valid[0]) return;
  const auto* self = static_cast<const EmbreeScene*>(args->geometryUserPtr);
  const auto* ctx = reinterpret_cast<const DoubleRayContext*>(args->context);
  RTCRayHit* rh = reinterpret_cast<RTCRayHit*>(args->rayhit);  // N == 1: rtcIntersect1 only
  const LocalCylinder& c = self->cylinders_[args->primID];
  CylinderHit h;
  if (!intersect_cylinder(ctx->org, ctx->dir, c.p0, c.p1, c.r, c.cap0, c.cap1, double(rh->ray.tnear),
                          double(rh->ray.tfar), &h))
    return;
  record_hit(args, h.t, h.normal);
}

void EmbreeScene::cylinder_occluded_cb(const RTCOccludedFunctionNArguments* args) {
  if (!args->valid[0]) return;
  const auto* self = static_cast<const EmbreeScene*>(args->geometryUserPtr);
  const auto* ctx = reinterpret_cast<const DoubleRayContext*>(args->context);
  RTCRay* r = reinterpret_cast<RTCRay*>(args->ray);
  const LocalCylinder& c = self->cylinders_[args->primID];
  CylinderHit h;
  if (intersect_cylinder(ctx->org, ctx->dir, c.p0, c.p1, c.r, c.cap0, c.cap1, double(r->tnear), double(r->tfar), &h))
    r->tfar = -std::numeric_limits<float>::infinity();
}

void EmbreeScene::gaussian_bounds_cb(const RTCBoundsFunctionArguments* args) {
  const auto* self = static_cast<const EmbreeScene*>(args->geometryUserPtr);
  Bounds3d b = self->gaussians_[args->primID]->local_bounds();
  const double pad = 1e-6 * (1.0 + std::max({std::fabs(b.lo.x), std::fabs(b.lo.y), std::fabs(b.lo.z),
                                             std::fabs(b.hi.x), std::fabs(b.hi.y), std::fabs(b.hi.z)}));
  b.lo -= Vec3d{pad, pad, pad};
  b.hi += Vec3d{pad, pad, pad};
  set_float_bounds(args->bounds_o, b);
}

void EmbreeScene::gaussian_intersect_cb(const RTCIntersectFunctionNArguments* args) {
  if (!args->valid[0]) return;
  const auto* self = static_cast<const EmbreeScene*>(args->geometryUserPtr);
  auto* ctx = reinterpret_cast<DoubleRayContext*>(args->context);
  RTCRayHit* rh = reinterpret_cast<RTCRayHit*>(args->rayhit);  // N == 1: rtcIntersect1 only
  double t;
  if (!self->gaussians_[args->primID]->intersect(ctx->org, ctx->dir, double(rh->ray.tnear), double(rh->ray.tfar), &t))
    return;
  ctx->gaussian_t = t;
  ctx->gaussian_prim = args->primID;
  record_hit(args, t, Vec3d{0, 0, 1});  // the normal is evaluated exactly afterwards
}

void EmbreeScene::gaussian_occluded_cb(const RTCOccludedFunctionNArguments* args) {
  if (!args->valid[0]) return;
  const auto* self = static_cast<const EmbreeScene*>(args->geometryUserPtr);
  const auto* ctx = reinterpret_cast<const DoubleRayContext*>(args->context);
  RTCRay* r = reinterpret_cast<RTCRay*>(args->ray);
  if (self->gaussians_[args->primID]->occluded(ctx->org, ctx->dir, double(r->tnear), double(r->tfar)))
    r->tfar = -std::numeric_limits<float>::infinity();
}

void EmbreeScene::ses_bounds_cb(const RTCBoundsFunctionArguments* args) {
  const auto* self = static_cast<const EmbreeScene*>(args->geometryUserPtr);
  const SesPrim& sp = self->ses_prims_[args->primID];
  Bounds3d b = self->ses_[sp.surface]->local_bounds(sp.prim);
  const double pad = 1e-6 * (1.0 + std::max({std::fabs(b.lo.x), std::fabs(b.lo.y), std::fabs(b.lo.z),
                                             std::fabs(b.hi.x), std::fabs(b.hi.y), std::fabs(b.hi.z)}));
  b.lo -= Vec3d{pad, pad, pad};
  b.hi += Vec3d{pad, pad, pad};
  set_float_bounds(args->bounds_o, b);
}

void EmbreeScene::ses_intersect_cb(const RTCIntersectFunctionNArguments* args) {
  if (!args->valid[0]) return;
  const auto* self = static_cast<const EmbreeScene*>(args->geometryUserPtr);
  auto* ctx = reinterpret_cast<DoubleRayContext*>(args->context);
  RTCRayHit* rh = reinterpret_cast<RTCRayHit*>(args->rayhit);  // N == 1: rtcIntersect1 only
  const SesPrim& sp = self->ses_prims_[args->primID];
  double tmax = double(rh->ray.tfar);
  if (rh->hit.geomID == args->geomID) tmax = std::min(tmax, ctx->ses_hit.t);  // the exact current winner
  SesPatchHit h;
  if (!self->ses_[sp.surface]->intersect(sp.prim, ctx->org, ctx->dir, double(rh->ray.tnear), tmax, &h)) return;
  ctx->ses_hit = h;
  record_hit(args, h.t, h.normal);
}

void EmbreeScene::ses_occluded_cb(const RTCOccludedFunctionNArguments* args) {
  if (!args->valid[0]) return;
  const auto* self = static_cast<const EmbreeScene*>(args->geometryUserPtr);
  const auto* ctx = reinterpret_cast<const DoubleRayContext*>(args->context);
  RTCRay* r = reinterpret_cast<RTCRay*>(args->ray);
  const SesPrim& sp = self->ses_prims_[args->primID];
  SesPatchHit h;
  if (self->ses_[sp.surface]->intersect(sp.prim, ctx->org, ctx->dir, double(r->tnear), double(r->tfar), &h))
    r->tfar = -std::numeric_limits<float>::infinity();
}

bool EmbreeScene::intersect(const Ray& ray, double tmin, double tmax, SurfaceHit* hit) const {
  DoubleRayContext ctx;
  rtcInitIntersectContext(&ctx.base);
  ctx.org = ray.origin - shift_;
  ctx.dir = ray.dir;
  RTCRayHit rh;
  set_float_ray(&rh.ray, ctx.org, ctx.dir, tmin, tmax);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &ctx.base, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;

  // Exact recomputation on the winning primitive, in double precision.
  const unsigned prim = rh.hit.primID;
  double t = double(rh.ray.tfar);
  Vec3d n;
  if (rh.hit.geomID == sphere_geom_) {
    const LocalSphere& s = spheres_[prim];
    double te;
    if (intersect_sphere(ctx.org, ctx.dir, s.c, s.r, tmin, tmax, &te)) t = te;
    n = normalize(ctx.org + ctx.dir * t - s.c);
    hit->albedo = sphere_color_[prim];
    hit->atom_id = sphere_id_[prim];
  } else if (rh.hit.geomID == gaussian_geom_) {
    const GaussianImplicit& gs = *gaussians_[ctx.gaussian_prim];
    t = ctx.gaussian_t;
    const GaussianSample smp = gs.sample(ctx.org + ctx.dir * t);
    n = smp.outward_normal(-ray.dir);
    hit->albedo = smp.color;
    hit->atom_id = smp.atom_id;
  } else if (rh.hit.geomID == ses_geom_) {
    t = ctx.ses_hit.t;
    n = ctx.ses_hit.normal;
    hit->albedo = ctx.ses_hit.color;
    hit->atom_id = ctx.ses_hit.atom_id;
  } else if (rh.hit.geomID != cylinder_geom_) {
    const LocalMesh* m = nullptr;
    for (const LocalMesh& lm : meshes_)
      if (lm.geom == rh.hit.geomID) m = &lm;
    if (!m) return false;
    hit_mesh(*m, prim, ctx.org, ctx.dir, tmin, tmax, rh.hit.u, rh.hit.v, &t, &n, hit);
  } else {
    const LocalCylinder& c = cylinders_[prim];
    CylinderHit h;
    if (intersect_cylinder(ctx.org, ctx.dir, c.p0, c.p1, c.r, c.cap0, c.cap1, tmin, tmax, &h)) {
      t = h.t;
      n = h.normal;
    } else {
      n = normalize(Vec3d{rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z});
    }
    hit->albedo = cylinder_color_[prim];
    hit->atom_id = cylinder_id_[prim];
  }
  if (dot(n, ray.dir) > 0) n = -n;  // face the viewer (hits from inside, inner walls)
  hit->t = t;
  hit->position = ray.origin + ray.dir * t;
  hit->normal = n;
  return true;
}

void EmbreeScene::hit_mesh(const LocalMesh& m, unsigned prim, const Vec3d& org, const Vec3d& dir, double tmin,
                           double tmax, float u_f, float v_f, double* t, Vec3d* n, SurfaceHit* hit) const {
  const uint32_t ia = m.indices[3 * prim], ib = m.indices[3 * prim + 1], ic = m.indices[3 * prim + 2];
  const Vec3d &a = m.positions[ia], &b = m.positions[ib], &c = m.positions[ic];
  TriangleHit th;
  double u = u_f, v = v_f;
  // Exact re-hit; Embree's float answer stands where the double test just misses (an
  // edge shared with the neighbour, within rounding).
  if (intersect_triangle(org, dir, a, b, c, tmin, tmax, &th)) {
    *t = th.t;
    u = th.u;
    v = th.v;
  }
  const double w = 1 - u - v;
  if (m.normals.size() == m.positions.size()) {
    const Vec3f &na = m.normals[ia], &nb = m.normals[ib], &nc = m.normals[ic];
    *n = Vec3d{na.x, na.y, na.z} * w + Vec3d{nb.x, nb.y, nb.z} * u + Vec3d{nc.x, nc.y, nc.z} * v;
  }
  if (!(length(*n) > 0)) *n = cross(b - a, c - a);
  *n = normalize(*n);
  if (m.colors.size() == m.positions.size()) {
    const Rgb &ca = m.colors[ia], &cb = m.colors[ib], &cc = m.colors[ic];
    hit->albedo = Rgb(float(ca.r * w + cb.r * u + cc.r * v), float(ca.g * w + cb.g * u + cc.g * v),
                      float(ca.b * w + cb.b * u + cc.b * v));
  } else {
    hit->albedo = Rgb(0.8f, 0.8f, 0.8f);
  }
  hit->atom_id = 0;
  if (m.atom_ids.size() == m.positions.size())
    hit->atom_id = w >= u && w >= v ? m.atom_ids[ia] : u >= v ? m.atom_ids[ib] : m.atom_ids[ic];
}

bool EmbreeScene::occluded(const Vec3d& origin, const Vec3d& dir, double tmin, double tmax) const {
  DoubleRayContext ctx;
  rtcInitIntersectContext(&ctx.base);
  ctx.org = origin - shift_;
  ctx.dir = dir;
  RTCRay r;
  set_float_ray(&r, ctx.org, ctx.dir, tmin, tmax);
  rtcOccluded1(scene_, &ctx.base, &r);
  return r.tfar < 0;
}

}  // namespace ocular
