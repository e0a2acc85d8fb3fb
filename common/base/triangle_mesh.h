// An indexed triangle mesh (the Gaussian surface from marching cubes, in either
// backend), with what both backends and the exporters need: positions relative to an
// origin in double (so that a molecule 1e5 A from the world origin keeps its float
// precision), per-vertex normals (unit, pointing out of the surface), colors (linear)
// and the atom each vertex belongs to (the atom of largest density contribution).
#pragma once
#include <cstdint>
#include <vector>

#include "common/base/color.h"
#include "common/base/vec3.h"

namespace ocular {

struct TriangleMesh {
  Vec3d origin_A;                  // world position = origin_A + positions[v]
  std::vector<Vec3f> positions;    // A, relative to origin_A
  std::vector<Vec3f> normals;      // unit, outward; empty or one per vertex
  std::vector<Rgb> colors;         // linear; empty or one per vertex
  std::vector<int32_t> atom_ids;   // empty or one per vertex
  std::vector<uint32_t> indices;   // 3 per triangle, counterclockwise seen from outside

  size_t vertex_count() const { return positions.size(); }
  size_t triangle_count() const { return indices.size() / 3; }
  Vec3d world_position(size_t v) const {
    return origin_A + Vec3d{double(positions[v].x), double(positions[v].y), double(positions[v].z)};
  }
};

// Sum of the triangle areas (A^2), in double precision, in parallel (TBB) with a
// deterministic reduction order.
double mesh_area_A2(const TriangleMesh& mesh);

}  // namespace ocular
