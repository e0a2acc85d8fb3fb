// The shared camera convention and auto-framing.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <utility>

#include "common/render/camera.h"
#include "common/base/error.h"

namespace ocular {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Camera, PixelCentersAndOrientation) {
  Camera cam(Projection::Perspective, {0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 90, 1, 4, 2);
  // The image center (between pixels) looks straight ahead.
  Ray c = cam.generate_ray(2.0, 1.0);
  EXPECT_NEAR(c.dir.z, -1.0, 1e-15);
  // Pixel (0,0) is top-left: its ray goes left (-x) and up (+y).
  Ray tl = cam.generate_ray(0.5, 0.5);
  EXPECT_LT(tl.dir.x, 0);
  EXPECT_GT(tl.dir.y, 0);
  // With fov 90 and aspect 2, the image edge at px = 0 is at x/z = -aspect * tan(45) = -2.
  Ray edge = cam.generate_ray(0.0, 1.0);
  EXPECT_NEAR(edge.dir.x / -edge.dir.z, -2.0, 1e-12);
  Ray top = cam.generate_ray(2.0, 0.0);
  EXPECT_NEAR(top.dir.y / -top.dir.z, 1.0, 1e-12);
}

TEST(Camera, OrthographicRaysAreParallel) {
  Camera cam(Projection::Orthographic, {0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 30, 20.0, 200, 100);
  Ray a = cam.generate_ray(0.0, 0.0), b = cam.generate_ray(200.0, 100.0);
  EXPECT_EQ(a.dir, b.dir);
  EXPECT_NEAR(a.origin.y, 10.0, 1e-12);   // half the visible height
  EXPECT_NEAR(a.origin.x, -20.0, 1e-12);  // aspect 2
  EXPECT_NEAR(b.origin.y, -10.0, 1e-12);
}

TEST(Camera, RejectsDegenerateViews) {
  EXPECT_THROW(Camera(Projection::Perspective, {1, 2, 3}, {1, 2, 3}, {0, 1, 0}, 30, 1, 8, 8), InputError);
  EXPECT_THROW(Camera(Projection::Perspective, {0, 0, 5}, {0, 0, 0}, {0, 0, 1}, 30, 1, 8, 8), InputError);
  EXPECT_THROW(Camera(Projection::Perspective, {0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 180, 1, 8, 8), InputError);
}

// Angle between a ray and the direction from its origin to a point.
double angle_to(const Ray& r, const Vec3d& p) { return std::acos(dot(r.dir, normalize(p - r.origin))); }

class FrameSphere : public ::testing::TestWithParam<std::tuple<int, int, Projection>> {};

TEST_P(FrameSphere, SphereFitsAndTouchesTheTighterBorder) {
  auto [w, h, proj] = GetParam();
  CameraSpec spec;
  spec.projection = proj;
  spec.margin = 1.0;
  spec.view_direction = normalize(Vec3d{1, -2, -3});
  const Vec3d c{1e5, 3, -7};  // far from the origin on purpose
  const double r = 12.5;
  Camera cam = frame_sphere(c, r, spec, w, h);
  // The rays through the middle of the tighter border are tangent to the sphere.
  const bool wide = w >= h;
  Ray border = wide ? cam.generate_ray(w / 2.0, 0.0) : cam.generate_ray(0.0, h / 2.0);
  if (proj == Projection::Perspective) {
    double half = std::asin(r / length(c - cam.eye()));
    EXPECT_NEAR(angle_to(border, c), half, 1e-9);
  } else {
    Vec3d oc = c - border.origin;
    double dist = length(oc - border.dir * dot(oc, border.dir));
    EXPECT_NEAR(dist, r, 1e-6);
  }
  // The other border's rays miss the sphere (it fits).
  Ray other = wide ? cam.generate_ray(0.0, h / 2.0) : cam.generate_ray(w / 2.0, 0.0);
  Vec3d oc = c - other.origin;
  EXPECT_GT(length(oc - other.dir * dot(oc, other.dir)), r * (1 - 1e-9));
  EXPECT_GT(dot(c - cam.eye(), cam.forward()), r);  // sphere entirely in front
}

INSTANTIATE_TEST_SUITE_P(Shapes, FrameSphere,
                         ::testing::Values(std::make_tuple(800, 600, Projection::Perspective),
                                           std::make_tuple(300, 900, Projection::Perspective),
                                           std::make_tuple(640, 480, Projection::Orthographic),
                                           std::make_tuple(200, 500, Projection::Orthographic)));

TEST(Camera, CameraSpaceLightsFollowTheView) {
  Camera cam(Projection::Perspective, {0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 30, 1, 8, 8);
  Vec3d towards_viewer = cam.camera_to_world({0, 0, 1});
  EXPECT_NEAR(towards_viewer.z, 1.0, 1e-15);
  Vec3d right = cam.camera_to_world({1, 0, 0});
  EXPECT_NEAR(right.x, 1.0, 1e-15);
  (void)kPi;
}

}  // namespace
}  // namespace ocular

namespace ocular {
namespace {

// Largest ratio, over spheres and both image axes, of the half-extent a sphere needs to
// the half-extent the camera shows: <= 1 means everything fits, == 1 that it is tight.
double fill_ratio(const Camera& cam, const std::vector<BoundingSphere>& spheres) {
  const double aspect = double(cam.width()) / cam.height();
  double worst = 0;
  for (const BoundingSphere& s : spheres) {
    Vec3d q = s.center - cam.eye();
    double x = dot(q, cam.right()), y = dot(q, cam.up()), z = dot(q, cam.forward());
    if (cam.projection() == Projection::Perspective) {
      double tv = std::tan(0.5 * cam.fov_deg() * 3.14159265358979323846 / 180), th = tv * aspect;
      worst = std::max(worst, (std::fabs(x) + s.radius * std::sqrt(1 + th * th)) / (z * th));
      worst = std::max(worst, (std::fabs(y) + s.radius * std::sqrt(1 + tv * tv)) / (z * tv));
    } else {
      double hv = 0.5 * cam.ortho_height_A(), hh = hv * aspect;
      worst = std::max(worst, (std::fabs(x) + s.radius) / hh);
      worst = std::max(worst, (std::fabs(y) + s.radius) / hv);
    }
  }
  return worst;
}

TEST(Camera, FrameSpheresIsTight) {
  std::vector<BoundingSphere> spheres;
  // An elongated, off-axis cloud far from the origin.
  for (int i = 0; i < 50; ++i) spheres.push_back({Vec3d{5e4 + 1.5 * i, 2.0 * std::sin(i * 0.3), -0.5 * i}, 1.0 + 0.02 * i});
  for (Projection p : {Projection::Perspective, Projection::Orthographic})
    for (auto wh : {std::make_pair(800, 600), std::make_pair(300, 900)}) {
      CameraSpec spec;
      spec.projection = p;
      spec.margin = 1.0;
      spec.view_direction = normalize(Vec3d{0.3, -0.2, -1});
      Camera cam = frame_spheres(spheres, spec, wh.first, wh.second);
      EXPECT_NEAR(fill_ratio(cam, spheres), 1.0, 1e-9);
      spec.margin = 1.25;
      cam = frame_spheres(spheres, spec, wh.first, wh.second);
      // Orthographic: exactly 1/margin; perspective: the margin shrinks the angle's
      // tangent, so the fill is 1/margin up to the sphere-radius term.
      EXPECT_NEAR(fill_ratio(cam, spheres), 1.0 / 1.25, p == Projection::Orthographic ? 1e-9 : 2e-3);
      // Every sphere is in front of the eye.
      for (const BoundingSphere& s : spheres) EXPECT_GT(dot(s.center - cam.eye(), cam.forward()), s.radius);
    }
}

// Row vector p (x, y, z, 1) times a 4x4 row-major matrix.
std::array<double, 4> times(const Vec3d& p, const std::array<double, 16>& m) {
  std::array<double, 4> r{};
  const double v[4] = {p.x, p.y, p.z, 1.0};
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 4; ++k) r[size_t(j)] += v[k] * m[size_t(4 * k + j)];
  return r;
}

// OpenEXR's worldToCamera / worldToNDC invert the camera's pixel-to-ray mapping: a point
// anywhere on the ray through image position (px, py) lands at NDC (px / W, py / H).
TEST(Camera, ExrMatricesInvertTheRayMapping) {
  for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
    const Camera cam(p, Vec3d{1e4 + 3, -20, 7}, Vec3d{1e4 - 5, 4, -30}, Vec3d{0.2, 1, 0.1}, 37.0, 42.0, 640, 360);
    const auto w2c = cam.world_to_camera_exr();
    const auto w2n = cam.world_to_ndc_exr();
    const auto eye = times(cam.eye(), w2c);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(eye[size_t(k)], 0.0, 1e-9);
    const auto ahead = times(cam.eye() + cam.forward() * 10.0, w2c);  // +z along the view (left-handed)
    EXPECT_NEAR(ahead[2], 10.0, 1e-9);
    const auto right = times(cam.eye() + cam.right() * 2.0 + cam.up() * 3.0, w2c);
    EXPECT_NEAR(right[0], 2.0, 1e-9);
    EXPECT_NEAR(right[1], 3.0, 1e-9);
    for (auto [px, py] : {std::pair{0.0, 0.0}, {640.0, 360.0}, {320.0, 180.0}, {17.25, 301.5}, {600.0, 12.0}})
      for (double t : {1.0, 55.0, 400.0}) {
        const Ray ray = cam.generate_ray(px, py);
        const auto h = times(ray.origin + ray.dir * t, w2n);
        EXPECT_NEAR(h[0] / h[3], px / 640.0, 1e-9) << int(p) << " " << px << " " << t;
        EXPECT_NEAR(h[1] / h[3], py / 360.0, 1e-9) << int(p) << " " << py << " " << t;
      }
  }
}

}  // namespace
}  // namespace ocular
