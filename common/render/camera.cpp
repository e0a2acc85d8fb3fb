#include "common/render/camera.h"
#include "common/base/math.h"

#include <algorithm>
#include <cmath>

#include "common/base/error.h"

namespace ocular {

namespace {
}

Camera::Camera(Projection projection, const Vec3d& eye, const Vec3d& target, const Vec3d& up,
               double fov_deg, double ortho_height_A, int width, int height)
    : projection_(projection), eye_(eye), fov_deg_(fov_deg), ortho_height_A_(ortho_height_A),
      width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw InputError("camera: image size must be positive");
  Vec3d f = target - eye;
  double fl = length(f);
  if (!is_finite(eye) || !is_finite(target) || !std::isfinite(fl))
    throw InputError("camera: the eye or the target is not a finite point (an auto-framed view of a huge extent, "
                     "fov_deg or margin?)");
  if (!(fl > 0)) throw InputError("camera: eye and target coincide");
  forward_ = f / fl;
  Vec3d r = cross(forward_, up);
  double rl = length(r);
  if (!(rl > 1e-9 * length(up))) throw InputError("camera: up vector is parallel to the view direction");
  right_ = r / rl;
  up_ = cross(right_, forward_);
  if (projection == Projection::Perspective) {
    if (!(fov_deg > 0 && fov_deg < 180)) throw InputError("camera: fov_deg must be in (0, 180)");
    tan_half_fov_ = std::tan(0.5 * fov_deg * kPi / 180.0);
  } else if (!(ortho_height_A > 0)) {
    throw InputError("camera: ortho_height_A must be positive");
  }
}

Ray Camera::generate_ray(double px, double py) const {
  double aspect = double(width_) / double(height_);
  double sx = (2.0 * px / width_ - 1.0) * aspect;  // [-aspect, aspect]
  double sy = 1.0 - 2.0 * py / height_;            // [-1, 1], +1 at the top
  Ray ray;
  if (projection_ == Projection::Perspective) {
    ray.origin = eye_;
    ray.dir = normalize(forward_ + right_ * (sx * tan_half_fov_) + up_ * (sy * tan_half_fov_));
  } else {
    double h = 0.5 * ortho_height_A_;
    ray.origin = eye_ + right_ * (sx * h) + up_ * (sy * h);
    ray.dir = forward_;
  }
  return ray;
}

std::array<double, 16> Camera::world_to_camera_exr() const {
  const Vec3d& r = right_;
  const Vec3d& u = up_;
  const Vec3d& f = forward_;
  return {r.x, u.x, f.x, 0,  //
          r.y, u.y, f.y, 0,  //
          r.z, u.z, f.z, 0,  //
          -dot(eye_, r), -dot(eye_, u), -dot(eye_, f), 1};
}

std::array<double, 16> Camera::world_to_ndc_exr() const {
  // Camera space to NDC, the inverse of generate_ray's mapping of pixel positions.
  const double aspect = double(width_) / double(height_);
  std::array<double, 16> p{};
  if (projection_ == Projection::Perspective) {
    p[0] = 0.5 / (tan_half_fov_ * aspect);
    p[5] = -0.5 / tan_half_fov_;
    p[8] = 0.5, p[9] = 0.5, p[10] = 1, p[11] = 1;  // w = z: the divide by depth
  } else {
    const double h = 0.5 * ortho_height_A_;
    p[0] = 0.5 / (h * aspect);
    p[5] = -0.5 / h;
    p[10] = 1;
    p[12] = 0.5, p[13] = 0.5, p[15] = 1;
  }
  const std::array<double, 16> c = world_to_camera_exr();
  std::array<double, 16> m{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) m[size_t(4 * i + j)] += c[size_t(4 * i + k)] * p[size_t(4 * k + j)];
  return m;
}

namespace {

// View basis for auto-framing: unit forward, right, up.
void view_basis(const CameraSpec& spec, Vec3d* f, Vec3d* r, Vec3d* u) {
  Vec3d dir = spec.view_direction;
  if (!(length(dir) > 0) || !is_finite(dir)) throw InputError("camera: view_direction must be non-zero");
  *f = normalize(dir);
  Vec3d up = spec.up;
  if (!(length(cross(*f, up)) > 1e-9 * length(up))) up = std::fabs(f->y) < 0.9 ? Vec3d{0, 1, 0} : Vec3d{0, 0, 1};
  *r = normalize(cross(*f, up));
  *u = cross(*r, *f);
}

}  // namespace

Camera frame_spheres(const std::vector<BoundingSphere>& spheres, const CameraSpec& spec, int width, int height) {
  if (spheres.empty()) return frame_sphere(Vec3d{0, 0, 0}, 10.0, spec, width, height);
  Bounds3d b;
  for (const BoundingSphere& s : spheres) b.add_sphere(s.center, s.radius);
  const Vec3d c = b.center();
  Vec3d f, r, u;
  view_basis(spec, &f, &r, &u);
  const double aspect = double(width) / double(height);
  const double margin = std::max(spec.margin, 1e-3);
  double near_extent = 0;  // how far in front of c the nearest sphere reaches
  for (const BoundingSphere& s : spheres) near_extent = std::max(near_extent, s.radius - dot(s.center - c, f));
  if (spec.projection == Projection::Perspective) {
    const double tan_v = std::tan(0.5 * spec.fov_deg * kPi / 180.0) / margin;
    const double tan_h = tan_v * aspect;
    const double sec_v = std::sqrt(1 + tan_v * tan_v), sec_h = std::sqrt(1 + tan_h * tan_h);
    // A sphere at lateral offset x and depth z (along f, from c) is inside the half-angle
    // a when |x| + r sec(a) <= (d + z) tan(a), d the eye's distance behind c.
    double d = 0;
    for (const BoundingSphere& s : spheres) {
      Vec3d q = s.center - c;
      double z = dot(q, f);
      d = std::max(d, (std::fabs(dot(q, r)) + s.radius * sec_h) / tan_h - z);
      d = std::max(d, (std::fabs(dot(q, u)) + s.radius * sec_v) / tan_v - z);
    }
    d = std::max(d, near_extent * 1.001 + 1e-3);  // the eye stays outside everything
    return Camera(Projection::Perspective, c - f * d, c, u, spec.fov_deg, spec.ortho_height_A, width, height);
  }
  double half_h = 0, half_w = 0;
  for (const BoundingSphere& s : spheres) {
    Vec3d q = s.center - c;
    half_h = std::max(half_h, std::fabs(dot(q, u)) + s.radius);
    half_w = std::max(half_w, std::fabs(dot(q, r)) + s.radius);
  }
  double height_A = 2.0 * margin * std::max(half_h, half_w / aspect);
  return Camera(Projection::Orthographic, c - f * (near_extent + 1.0), c, u, spec.fov_deg, std::max(height_A, 1e-3),
                width, height);
}

Camera frame_sphere(const Vec3d& center, double radius, const CameraSpec& spec, int width, int height) {
  double r = std::max(radius, 1e-3) * std::max(spec.margin, 1e-3);
  Vec3d dir, right, up;
  view_basis(spec, &dir, &right, &up);
  double aspect = double(width) / double(height);
  if (spec.projection == Projection::Perspective) {
    double half_v = 0.5 * spec.fov_deg * kPi / 180.0;
    double half_h = std::atan(std::tan(half_v) * aspect);
    double half = std::min(half_v, half_h);
    double dist = r / std::sin(half);
    return Camera(Projection::Perspective, center - dir * dist, center, up, spec.fov_deg, spec.ortho_height_A,
                  width, height);
  }
  double height_A = 2.0 * r / std::min(1.0, aspect);
  // Keep the eye outside the sphere so Z stays positive.
  return Camera(Projection::Orthographic, center - dir * (2.0 * r + 1.0), center, up, spec.fov_deg, height_A,
                width, height);
}

}  // namespace ocular
