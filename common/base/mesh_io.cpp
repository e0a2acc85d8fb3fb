#include "common/base/mesh_io.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "common/base/atomic_file.h"
#include "common/base/error.h"

namespace ocular {

namespace {

void check_mesh(const std::string& path, const TriangleMesh& m) {
  const size_t n = m.vertex_count();
  if (!m.normals.empty() && m.normals.size() != n)
    throw InputError(path + ": mesh has " + std::to_string(m.normals.size()) + " normals for " + std::to_string(n) +
                     " vertices");
  if (!m.colors.empty() && m.colors.size() != n)
    throw InputError(path + ": mesh has " + std::to_string(m.colors.size()) + " colors for " + std::to_string(n) +
                     " vertices");
  if (m.indices.size() % 3 != 0) throw InputError(path + ": mesh index count is not a multiple of 3");
  for (uint32_t i : m.indices)
    if (i >= n) throw InputError(path + ": mesh index " + std::to_string(i) + " out of range");
}

struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};

std::unique_ptr<FILE, FileCloser> open_temp(const std::string& path, const AtomicFile& file) {
  FILE* f = std::fopen(file.temp_path().c_str(), "wb");
  if (!f) throw InputError(path + ": cannot write " + file.temp_path() + ": " + std::strerror(errno));
  return std::unique_ptr<FILE, FileCloser>(f);
}

void finish(const std::string& path, AtomicFile& file, std::unique_ptr<FILE, FileCloser> f) {
  const bool ok = std::ferror(f.get()) == 0;
  FILE* raw = f.release();
  const bool closed = std::fclose(raw) == 0;
  if (!ok || !closed) throw DeviceError(path + ": writing " + file.temp_path() + " failed");
  file.commit();
}

uint8_t srgb8(float linear) {
  const float c = std::fmin(std::fmax(linear, 0.0f), 1.0f);
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return uint8_t(std::lround(s * 255.0f));
}

template <typename T>
void put(std::vector<unsigned char>& b, T v) {  // little-endian hosts only (x86, ARM)
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  b.insert(b.end(), bytes, bytes + sizeof(T));
}

}  // namespace

void write_ply(const std::string& path, const TriangleMesh& m) {
  check_mesh(path, m);
  static_assert(sizeof(float) == 4 && sizeof(double) == 8, "IEEE types");
  const uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  if (first != 1) throw DeviceError("write_ply: big-endian hosts are not supported");
  AtomicFile file(path);
  auto f = open_temp(path, file);
  const bool normals = !m.normals.empty(), colors = !m.colors.empty();
  char origin[160];
  std::snprintf(origin, sizeof origin, "comment units A, world coordinates (mesh origin %.17g %.17g %.17g)\n",
                m.origin_A.x, m.origin_A.y, m.origin_A.z);
  std::string h = "ply\nformat binary_little_endian 1.0\ncomment written by ocular\n";
  h += origin;
  h += "element vertex " + std::to_string(m.vertex_count()) + "\n";
  h += "property double x\nproperty double y\nproperty double z\n";
  if (normals) h += "property float nx\nproperty float ny\nproperty float nz\n";
  if (colors) h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  h += "element face " + std::to_string(m.triangle_count()) + "\n";
  h += "property list uchar uint vertex_indices\nend_header\n";
  std::fwrite(h.data(), 1, h.size(), f.get());
  std::vector<unsigned char> buf;
  buf.reserve(1 << 20);
  auto flush = [&](bool force) {
    if (buf.size() >= (1u << 20) || (force && !buf.empty())) {
      std::fwrite(buf.data(), 1, buf.size(), f.get());
      buf.clear();
    }
  };
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    const Vec3d p = m.world_position(v);
    put(buf, p.x);
    put(buf, p.y);
    put(buf, p.z);
    if (normals) {
      put(buf, m.normals[v].x);
      put(buf, m.normals[v].y);
      put(buf, m.normals[v].z);
    }
    if (colors) {
      put(buf, srgb8(m.colors[v].r));
      put(buf, srgb8(m.colors[v].g));
      put(buf, srgb8(m.colors[v].b));
    }
    flush(false);
  }
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    put(buf, uint8_t(3));
    for (int k = 0; k < 3; ++k) put(buf, m.indices[3 * t + k]);
    flush(false);
  }
  flush(true);
  finish(path, file, std::move(f));
}

void write_obj(const std::string& path, const TriangleMesh& m) {
  check_mesh(path, m);
  AtomicFile file(path);
  auto f = open_temp(path, file);
  const bool normals = !m.normals.empty();
  std::fprintf(f.get(), "# written by ocular: %zu vertices, %zu triangles, units A, world coordinates\n",
               m.vertex_count(), m.triangle_count());
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    const Vec3d p = m.world_position(v);
    std::fprintf(f.get(), "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
  }
  if (normals)
    for (size_t v = 0; v < m.vertex_count(); ++v)
      std::fprintf(f.get(), "vn %.9g %.9g %.9g\n", double(m.normals[v].x), double(m.normals[v].y),
                   double(m.normals[v].z));
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const unsigned long a = m.indices[3 * t] + 1ul, b = m.indices[3 * t + 1] + 1ul, c = m.indices[3 * t + 2] + 1ul;
    if (normals)
      std::fprintf(f.get(), "f %lu//%lu %lu//%lu %lu//%lu\n", a, a, b, b, c, c);
    else
      std::fprintf(f.get(), "f %lu %lu %lu\n", a, b, c);
  }
  finish(path, file, std::move(f));
}

}  // namespace ocular
