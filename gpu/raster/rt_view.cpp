#include "gpu/raster/rt_view.h"
#include "gpu/layout/pack_float4.h"
#include "common/base/math.h"

#include <algorithm>
#include <cmath>

namespace ocular::rt {


RtView make_rt_view(const Camera& cam, const Bounds3d& bounds) {
  RtView v;
  v.local_origin = bounds.empty() ? Vec3d{0, 0, 0} : bounds.center();
  v.eye_local = cam.eye() - v.local_origin;
  v.orthographic = cam.projection() == Projection::Orthographic;
  const Vec3d f = cam.forward(), r = cam.right(), u = cam.up();
  const double aspect = double(cam.width()) / double(cam.height());
  const double tan_half = std::tan(0.5 * cam.fov_deg() * kPi / 180.0);
  const double half_h = 0.5 * cam.ortho_height_A();

  // Near/far: the scene's bounding sphere (center = local origin) along the view.
  const double radius = bounds.empty() ? 1.0 : 0.5 * length(bounds.extent());
  const double zc = dot(Vec3d{0, 0, 0} - v.eye_local, f);
  const double pad = 1e-3 * radius + 1e-3;
  double far_z = zc + radius + pad;
  double near_z = zc - radius - pad;
  if (v.orthographic) {
    near_z = std::max(0.0, near_z);  // hits behind the image plane are not rendered
    if (!(far_z > near_z)) far_z = near_z + 1.0;
  } else {
    if (!(far_z > 0)) far_z = 1.0;  // everything behind the eye: nothing is drawn anyway
    near_z = std::max(near_z, 1e-3 * far_z);
  }
  v.near_A = near_z;
  v.far_A = far_z;

  ViewUniforms& U = v.uniforms;
  pack_float4(U.eye, v.eye_local, v.orthographic ? 1.0 : 0.0);
  pack_float4(U.forward, f, tan_half);
  pack_float4(U.right, r, aspect);
  pack_float4(U.up, u, half_h);
  U.image[0] = float(cam.width());
  U.image[1] = float(cam.height());
  U.image[2] = float(near_z);
  U.image[3] = float(far_z);

  // view (rows right, up, -forward; eye at the origin), then the projection whose x/y
  // match Camera::generate_ray: x_ndc = sx / aspect, y_ndc = sy.
  double V[4][4] = {{r.x, r.y, r.z, -dot(r, v.eye_local)},
                    {u.x, u.y, u.z, -dot(u, v.eye_local)},
                    {-f.x, -f.y, -f.z, dot(f, v.eye_local)},
                    {0, 0, 0, 1}};
  double P[4][4] = {};
  const double n = near_z, fa = far_z;
  if (v.orthographic) {
    P[0][0] = 1.0 / (half_h * aspect);
    P[1][1] = 1.0 / half_h;
    P[2][2] = -2.0 / (fa - n);
    P[2][3] = -(fa + n) / (fa - n);
    P[3][3] = 1.0;
  } else {
    P[0][0] = 1.0 / (tan_half * aspect);
    P[1][1] = 1.0 / tan_half;
    P[2][2] = -(fa + n) / (fa - n);
    P[2][3] = -2.0 * fa * n / (fa - n);
    P[3][2] = -1.0;
  }
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += P[row][k] * V[k][c];
      U.view_proj[c * 4 + row] = float(s);
    }
  return v;
}

}  // namespace ocular::rt
