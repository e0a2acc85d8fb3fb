// The local lighting model (a convention shared by both backends, like the camera):
//   color = ao * ( ambient*albedo + sum_l I_l * ( diffuse*albedo*max(0, n.l)
//                                                 + specular*max(0, n.h)^shininess ) )
// with n the unit normal facing the viewer, l the unit direction towards light l,
// h = normalize(l + v) and v the unit direction towards the eye. Ambient occlusion is
// the method under validation; this formula is not.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "common/base/color.h"
#include "common/scene/scene.h"
#include "common/base/vec3.h"

namespace ocular {

struct ShadingLight {
  Vec3d direction;  // unit, world space, towards the light
  Rgb radiance;     // color * intensity
};

inline Rgb shade_local(const Rgb& albedo, const Vec3d& n, const Vec3d& v, const std::vector<ShadingLight>& lights,
                       const Material& m, double ao) {
  double r = m.ambient * albedo.r, g = m.ambient * albedo.g, b = m.ambient * albedo.b;
  for (const ShadingLight& L : lights) {
    double ndl = dot(n, L.direction);
    if (ndl <= 0) continue;
    Vec3d h = L.direction + v;
    double hl = length(h);
    double spec = 0;
    if (hl > 0) {
      double ndh = std::max(0.0, dot(n, h) / hl);
      spec = m.specular * std::pow(ndh, m.shininess);
    }
    r += L.radiance.r * (m.diffuse * albedo.r * ndl + spec);
    g += L.radiance.g * (m.diffuse * albedo.g * ndl + spec);
    b += L.radiance.b * (m.diffuse * albedo.b * ndl + spec);
  }
  return Rgb(float(ao * r), float(ao * g), float(ao * b));
}

}  // namespace ocular
