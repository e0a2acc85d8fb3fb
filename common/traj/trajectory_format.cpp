#include "common/traj/trajectory_format.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

#include "common/base/error.h"

namespace ocular {

namespace {

uint32_t be32(const unsigned char* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}
uint32_t le32(const unsigned char* p) {
  return uint32_t(p[3]) << 24 | uint32_t(p[2]) << 16 | uint32_t(p[1]) << 8 | uint32_t(p[0]);
}

bool starts_with_record(const unsigned char* data, size_t size) {
  static const char* const kRecords[] = {"HEADER", "TITLE ", "REMARK", "CRYST1", "MODEL ", "ATOM  ",
                                         "HETATM", "COMPND", "SOURCE", "AUTHOR", "EXPDTA", "KEYWDS"};
  for (const char* r : kRecords) {
    const size_t n = std::strlen(r);
    if (size >= n && std::memcmp(data, r, n) == 0) return true;
  }
  return false;
}

}  // namespace

const char* to_string(TrajectoryFormat f) {
  switch (f) {
    case TrajectoryFormat::Xtc: return "xtc";
    case TrajectoryFormat::Trr: return "trr";
    case TrajectoryFormat::Dcd: return "dcd";
    case TrajectoryFormat::Pdb: return "pdb";
    default: return "unknown";
  }
}

TrajectoryFormat detect_trajectory_format_from_bytes(const unsigned char* d, size_t n) {
  if (n >= 4 && be32(d) == 1995) return TrajectoryFormat::Xtc;
  if (n >= 4 && be32(d) == 1993) return TrajectoryFormat::Trr;
  if (n >= 8 && (le32(d) == 84 || be32(d) == 84) && std::memcmp(d + 4, "CORD", 4) == 0) return TrajectoryFormat::Dcd;
  if (n >= 12 && ((le32(d) == 84 && le32(d + 4) == 0) || (be32(d) == 0 && be32(d + 4) == 84)) &&
      std::memcmp(d + 8, "CORD", 4) == 0)
    return TrajectoryFormat::Dcd;  // 8-byte record markers
  if (starts_with_record(d, n)) return TrajectoryFormat::Pdb;
  return TrajectoryFormat::Unknown;
}

TrajectoryFormat detect_trajectory_format(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(path + ": cannot open trajectory: " + std::strerror(errno));
  unsigned char head[64];
  const size_t n = std::fread(head, 1, sizeof head, f.get());
  if (std::ferror(f.get())) throw InputError(path + ": cannot read trajectory: " + std::strerror(errno));
  return detect_trajectory_format_from_bytes(head, n);
}

}  // namespace ocular
