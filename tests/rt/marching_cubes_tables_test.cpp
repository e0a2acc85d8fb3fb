// Self-consistency of the marching-cubes lookup tables (gpu/compute/kernels/marching_cubes_tables.h),
// case by case, with no device: the edge table is exactly the set of edges whose corners
// differ, the triangle table uses exactly those edges with the stated triangle count, the
// triangles of a case close up against the cube faces (every triangle edge that does not
// lie in a face is shared by two triangles in opposite directions, every face segment is
// used once), the face contours depend only on the face's own corners (so neighbours
// agree), and the orientation is counterclockwise seen from outside.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <utility>

#include "gpu/compute/kernels/marching_cubes_tables.h"

namespace {

bool inside(int c, int corner) { return (c >> corner) & 1; }

// The faces (by axis and side) that hold an edge: an edge lies in two faces.
std::set<std::pair<int, int>> faces_of_edge(int e) {
  const signed char* a = OCULAR_MC_CORNER[OCULAR_MC_EDGE_CORNERS[e][0]];
  const signed char* b = OCULAR_MC_CORNER[OCULAR_MC_EDGE_CORNERS[e][1]];
  std::set<std::pair<int, int>> f;
  for (int ax = 0; ax < 3; ++ax)
    if (a[ax] == b[ax]) f.insert({ax, a[ax]});
  return f;
}

bool same_face(int e0, int e1) {
  for (const auto& f : faces_of_edge(e0))
    if (faces_of_edge(e1).count(f)) return true;
  return false;
}

TEST(MarchingCubesTables, GeometryTablesAreTheCube) {
  for (int e = 0; e < 12; ++e) {
    const signed char* a = OCULAR_MC_CORNER[OCULAR_MC_EDGE_CORNERS[e][0]];
    const signed char* b = OCULAR_MC_CORNER[OCULAR_MC_EDGE_CORNERS[e][1]];
    int diff = 0;
    for (int ax = 0; ax < 3; ++ax) {
      diff += a[ax] != b[ax];
      EXPECT_LE(a[ax], b[ax]) << "edge " << e << ": the lower corner first";
    }
    EXPECT_EQ(diff, 1) << "edge " << e;
    EXPECT_EQ(faces_of_edge(e).size(), 2u);
  }
}

TEST(MarchingCubesTables, EdgeTableIsTheCrossedEdges) {
  for (int c = 0; c < 256; ++c) {
    int expect = 0;
    for (int e = 0; e < 12; ++e)
      if (inside(c, OCULAR_MC_EDGE_CORNERS[e][0]) != inside(c, OCULAR_MC_EDGE_CORNERS[e][1])) expect |= 1 << e;
    EXPECT_EQ(int(OCULAR_MC_EDGE_TABLE[c]), expect) << "case " << c;
  }
  EXPECT_EQ(OCULAR_MC_EDGE_TABLE[1], 0x109);  // the published table's first entries
  EXPECT_EQ(OCULAR_MC_EDGE_TABLE[2], 0x203);
}

TEST(MarchingCubesTables, TrianglesUseExactlyTheCrossedEdgesAndCloseUp) {
  for (int c = 0; c < 256; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const int n = OCULAR_MC_TRI_COUNT[c];
    ASSERT_LE(n, OCULAR_MC_MAX_TRIANGLES);
    int used = 0;
    for (int i = 0; i < 3 * OCULAR_MC_MAX_TRIANGLES; ++i) {
      const int e = OCULAR_MC_TRI_TABLE[c][i];
      if (i < 3 * n) {
        ASSERT_GE(e, 0);
        ASSERT_LT(e, 12);
        used |= 1 << e;
      } else {
        EXPECT_EQ(e, -1) << "padding";
      }
    }
    EXPECT_EQ(used, int(OCULAR_MC_EDGE_TABLE[c])) << "edges used vs the edge table";
    EXPECT_EQ(n == 0, OCULAR_MC_EDGE_TABLE[c] == 0);
    // Closing up: directed triangle edges.
    std::map<std::pair<int, int>, int> directed;
    for (int t = 0; t < n; ++t)
      for (int k = 0; k < 3; ++k) {
        const int a = OCULAR_MC_TRI_TABLE[c][3 * t + k], b = OCULAR_MC_TRI_TABLE[c][3 * t + (k + 1) % 3];
        EXPECT_NE(a, b);
        ++directed[{a, b}];
      }
    int face_segments = 0;
    for (const auto& [ab, count] : directed) {
      const bool reverse = directed.count({ab.second, ab.first}) > 0;
      if (same_face(ab.first, ab.second) && !reverse) {
        EXPECT_EQ(count, 1);
        ++face_segments;
      } else {
        EXPECT_TRUE(reverse) << "interior edge " << ab.first << "-" << ab.second << " used once";
        EXPECT_EQ(count, 1);
      }
    }
    // Each crossed edge lies in two faces and ends one segment in each: segments = crossed edges.
    EXPECT_EQ(face_segments, __builtin_popcount(OCULAR_MC_EDGE_TABLE[c]));
  }
}

TEST(MarchingCubesTables, SingleCornerCasesAreOrientedOutwardAndTheirComplementsReversed) {
  // One inside corner: a single triangle cutting it off, its normal pointing away from it.
  for (int corner = 0; corner < 8; ++corner) {
    const int c = 1 << corner;
    ASSERT_EQ(OCULAR_MC_TRI_COUNT[c], 1);
    double p[3][3];
    for (int k = 0; k < 3; ++k) {
      const int e = OCULAR_MC_TRI_TABLE[c][k];
      for (int ax = 0; ax < 3; ++ax)
        p[k][ax] = 0.5 * (OCULAR_MC_CORNER[OCULAR_MC_EDGE_CORNERS[e][0]][ax] + OCULAR_MC_CORNER[OCULAR_MC_EDGE_CORNERS[e][1]][ax]);
    }
    double u[3], v[3], nrm[3], out = 0;
    for (int ax = 0; ax < 3; ++ax) u[ax] = p[1][ax] - p[0][ax], v[ax] = p[2][ax] - p[0][ax];
    nrm[0] = u[1] * v[2] - u[2] * v[1];
    nrm[1] = u[2] * v[0] - u[0] * v[2];
    nrm[2] = u[0] * v[1] - u[1] * v[0];
    for (int ax = 0; ax < 3; ++ax) out += nrm[ax] * (p[0][ax] - OCULAR_MC_CORNER[corner][ax]);
    EXPECT_GT(out, 0) << "corner " << corner << ": counterclockwise seen from outside";
    // Its complement (seven inside corners): the same three edges, the other way round.
    const int comp = 255 ^ c;
    ASSERT_EQ(OCULAR_MC_TRI_COUNT[comp], 1);
    std::multiset<int> a(OCULAR_MC_TRI_TABLE[c], OCULAR_MC_TRI_TABLE[c] + 3),
        b(OCULAR_MC_TRI_TABLE[comp], OCULAR_MC_TRI_TABLE[comp] + 3);
    EXPECT_EQ(a, b);
    const signed char* t = OCULAR_MC_TRI_TABLE[c];
    const signed char* s = OCULAR_MC_TRI_TABLE[comp];
    int rot = 0;
    while (rot < 3 && s[rot] != t[0]) ++rot;
    EXPECT_EQ(s[(rot + 2) % 3], t[1]) << "reversed winding";
  }
}

TEST(MarchingCubesTables, FaceContoursDependOnlyOnTheFace) {
  // For every pair of cases that agree on a face's four corners, the segments drawn on
  // that face are the same (as undirected pairs of edges): two cubes sharing a face agree.
  for (int ax = 0; ax < 3; ++ax)
    for (int side = 0; side < 2; ++side) {
      std::map<int, std::set<std::pair<int, int>>> by_face_code;
      for (int c = 0; c < 256; ++c) {
        int code = 0;
        for (int k = 0; k < 8; ++k)
          if (OCULAR_MC_CORNER[k][ax] == side) code |= int(inside(c, k)) << k;
        std::set<std::pair<int, int>> segs;
        std::map<std::pair<int, int>, int> directed;
        for (int t = 0; t < OCULAR_MC_TRI_COUNT[c]; ++t)
          for (int k = 0; k < 3; ++k)
            ++directed[{OCULAR_MC_TRI_TABLE[c][3 * t + k], OCULAR_MC_TRI_TABLE[c][3 * t + (k + 1) % 3]}];
        for (const auto& [ab, n] : directed) {
          (void)n;
          if (directed.count({ab.second, ab.first})) continue;
          const auto fa = faces_of_edge(ab.first), fb = faces_of_edge(ab.second);
          if (fa.count({ax, side}) && fb.count({ax, side})) segs.insert({std::min(ab.first, ab.second), std::max(ab.first, ab.second)});
        }
        auto it = by_face_code.find(code);
        if (it == by_face_code.end())
          by_face_code[code] = segs;
        else
          EXPECT_EQ(it->second, segs) << "case " << c << " face " << ax << "/" << side;
      }
    }
}

}  // namespace
