// The camera model shared by both backends: one definition of how pixel (i, j) maps to
// a ray, so that their images are pixel-aligned (see common/render/frame.h).
#pragma once
#include <array>
#include <vector>

#include "common/scene/scene.h"
#include "common/base/vec3.h"

namespace ocular {

struct Ray {
  Vec3d origin;
  Vec3d dir;  // unit
};

class Camera {
 public:
  Camera() = default;
  // Explicit camera. Throws InputError when eye == target or up is parallel to the view.
  Camera(Projection projection, const Vec3d& eye, const Vec3d& target, const Vec3d& up,
         double fov_deg, double ortho_height_A, int width, int height);

  // Ray through image position (px, py) in pixel units: px in [0, width) from the left,
  // py in [0, height) from the top; the center of pixel (i, j) is (i + 0.5, j + 0.5).
  // Perspective rays start at the eye; orthographic rays on the plane through the eye.
  Ray generate_ray(double px, double py) const;

  Projection projection() const { return projection_; }
  const Vec3d& eye() const { return eye_; }
  const Vec3d& forward() const { return forward_; }
  const Vec3d& right() const { return right_; }
  const Vec3d& up() const { return up_; }
  int width() const { return width_; }
  int height() const { return height_; }
  double fov_deg() const { return fov_deg_; }
  double ortho_height_A() const { return ortho_height_A_; }
  // OpenEXR's standard camera attributes, 4x4 row-major for row vectors (p' = p M):
  // worldToCamera maps to a left-handed camera space (x right, y up, z along the view,
  // origin at the eye, A); worldToNDC to the image plane after the homogeneous divide,
  // (0, 0) the top-left and (1, 1) the bottom-right corner of the image.
  std::array<double, 16> world_to_camera_exr() const;
  std::array<double, 16> world_to_ndc_exr() const;
  // Camera-space vector (x right, y up, z towards the viewer) to world space.
  Vec3d camera_to_world(const Vec3d& v) const { return right_ * v.x + up_ * v.y - forward_ * v.z; }

 private:
  Projection projection_ = Projection::Perspective;
  Vec3d eye_{0, 0, 1}, forward_{0, 0, -1}, right_{1, 0, 0}, up_{0, 1, 0};
  double fov_deg_ = 30, ortho_height_A_ = 50;
  double tan_half_fov_ = 0.2679491924311227;
  int width_ = 1, height_ = 1;
};

// Fits a bounding sphere (center, radius) into the view: looking along `view_dir`, with
// `up` as the up hint, so that the whole sphere is visible in both image directions,
// enlarged by `margin`.
Camera frame_sphere(const Vec3d& center, double radius, const CameraSpec& spec, int width, int height);

// Tight framing of a set of spheres (every primitive's bounding sphere): looking along
// `view_dir` at the center of their bounds, the closest eye (perspective) or the smallest
// visible height (orthographic) that keeps every sphere inside the image, the image
// extent enlarged by `margin`.
struct BoundingSphere {
  Vec3d center;
  double radius;
};
Camera frame_spheres(const std::vector<BoundingSphere>& spheres, const CameraSpec& spec, int width, int height);

}  // namespace ocular
