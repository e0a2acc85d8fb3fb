#include "common/base/triangle_mesh.h"

#include <tbb/parallel_for.h>

#include <cmath>

namespace ocular {

double mesh_area_A2(const TriangleMesh& m) {
  const size_t n = m.triangle_count();
  constexpr size_t kBlock = 1 << 16;
  const size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<double> partial(blocks, 0.0);
  tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
    double sum = 0;
    for (size_t t = b * kBlock; t < std::min(n, (b + 1) * kBlock); ++t) {
      const Vec3f& pa = m.positions[m.indices[3 * t]];
      const Vec3f& pb = m.positions[m.indices[3 * t + 1]];
      const Vec3f& pc = m.positions[m.indices[3 * t + 2]];
      const Vec3d a{pa.x, pa.y, pa.z}, u = Vec3d{pb.x, pb.y, pb.z} - a, v = Vec3d{pc.x, pc.y, pc.z} - a;
      sum += 0.5 * length(cross(u, v));
    }
    partial[b] = sum;
  });
  double total = 0;
  for (double p : partial) total += p;  // fixed order: the same sum for any thread count
  return total;
}

}  // namespace ocular
