// PLY / OBJ export (common/base/mesh_io.h): round trip of the header, counts, positions in
// world coordinates (1e5 A offsets kept in double), normals, sRGB colors and faces;
// atomic writes; InputError on a bad path or an inconsistent mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/base/error.h"
#include "common/base/mesh_io.h"
#include "tests/support/test_paths.h"

using namespace ocular;

namespace {

TriangleMesh tetrahedron(Vec3d origin) {
  TriangleMesh m;
  m.origin_A = origin;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const Vec3f& p : m.positions) {
    const Vec3d d = normalize(Vec3d{p.x - 0.25, p.y - 0.25, p.z - 0.25});
    m.normals.push_back({float(d.x), float(d.y), float(d.z)});
  }
  m.colors = {Rgb(1, 0, 0), Rgb(0, 1, 0), Rgb(0, 0, 1), Rgb(0.2140411f, 0.2140411f, 0.2140411f)};
  m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  return m;
}

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(MeshIo, PlyRoundTrip) {
  const std::string dir = test::make_temp_dir("mesh_io");
  const std::string path = dir + "/t.ply";
  const TriangleMesh m = tetrahedron({1e5, -2e5, 3.25});
  write_ply(path, m);
  const std::string data = read_all(path);
  const size_t end = data.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  const std::string header = data.substr(0, end);
  EXPECT_EQ(header.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(header.find("element vertex 4\n"), std::string::npos);
  EXPECT_NE(header.find("element face 4\n"), std::string::npos);
  EXPECT_NE(header.find("property float nx"), std::string::npos);
  EXPECT_NE(header.find("property uchar red"), std::string::npos);
  const size_t vsize = 3 * 8 + 3 * 4 + 3, fsize = 1 + 3 * 4;
  const size_t body = end + std::strlen("end_header\n");
  ASSERT_EQ(data.size(), body + 4 * vsize + 4 * fsize);
  for (size_t v = 0; v < 4; ++v) {
    const char* p = data.data() + body + v * vsize;
    double x[3];
    float n[3];
    std::memcpy(x, p, 24);
    std::memcpy(n, p + 24, 12);
    const Vec3d w = m.world_position(v);
    EXPECT_EQ(x[0], w.x);
    EXPECT_EQ(x[1], w.y);
    EXPECT_EQ(x[2], w.z);
    EXPECT_EQ(n[0], m.normals[v].x);
    const unsigned char* c = reinterpret_cast<const unsigned char*>(p + 36);
    if (v == 0) {
      EXPECT_EQ(c[0], 255);
      EXPECT_EQ(c[1], 0);
    }
    if (v == 3) {
      EXPECT_NEAR(int(c[0]), 128, 1);  // linear 0.214 is sRGB 0.5
    }
  }
  for (size_t t = 0; t < 4; ++t) {
    const char* p = data.data() + body + 4 * vsize + t * fsize;
    EXPECT_EQ(uint8_t(p[0]), 3);
    uint32_t idx[3];
    std::memcpy(idx, p + 1, 12);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(idx[k], m.indices[3 * t + k]);
  }
}

TEST(MeshIo, ObjRoundTrip) {
  const std::string dir = test::make_temp_dir("mesh_io");
  const std::string path = dir + "/t.obj";
  const TriangleMesh m = tetrahedron({1e5, 0, 0});
  write_obj(path, m);
  std::ifstream f(path);
  std::string line;
  std::vector<Vec3d> v;
  size_t vn = 0, faces = 0;
  while (std::getline(f, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      Vec3d p;
      s >> p.x >> p.y >> p.z;
      v.push_back(p);
    } else if (tag == "vn") {
      ++vn;
    } else if (tag == "f") {
      std::string a, b, c;
      s >> a >> b >> c;
      EXPECT_EQ(a, std::to_string(m.indices[3 * faces] + 1) + "//" + std::to_string(m.indices[3 * faces] + 1));
      ++faces;
    }
  }
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(vn, 4u);
  EXPECT_EQ(faces, 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(v[i].x, m.world_position(i).x);
}

TEST(MeshIo, BadPathOrMeshIsInputErrorAndLeavesNothing) {
  const TriangleMesh m = tetrahedron({0, 0, 0});
  EXPECT_THROW(write_ply("/nonexistent-folder-ocular/x.ply", m), InputError);
  EXPECT_THROW(write_obj("/nonexistent-folder-ocular/x.obj", m), InputError);
  const std::string dir = test::make_temp_dir("mesh_io");
  TriangleMesh bad = m;
  bad.indices.push_back(9);
  bad.indices.push_back(0);
  bad.indices.push_back(1);
  EXPECT_THROW(write_ply(dir + "/bad.ply", bad), InputError);
  EXPECT_FALSE(test::file_exists(dir + "/bad.ply"));
  bad = m;
  bad.normals.pop_back();
  EXPECT_THROW(write_obj(dir + "/bad.obj", bad), InputError);
  // An empty mesh is written (zero counts), not refused.
  write_ply(dir + "/empty.ply", TriangleMesh{});
  EXPECT_NE(read_all(dir + "/empty.ply").find("element face 0\n"), std::string::npos);
}

}  // namespace
