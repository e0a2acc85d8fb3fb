// The GRO reader (gro_reader.h): fixed columns as GROMACS reads them, every field checked.
#include "common/chem/gro_reader.h"

#include <cmath>
#include <limits>

#include "common/base/error.h"
#include "common/base/resource_limits.h"
#include "common/base/text.h"
#include "common/chem/structure_io.h"
#include "common/chem/text_lines.h"
#include "common/chem/topology_builder.h"

namespace ocular {
namespace {

constexpr size_t kCoordColumn = 20;  // 0-based column where x starts
constexpr double kAngstromPerNm = 10.0;

std::string quoted(std::string_view s) { return "'" + shorten(std::string(s), 40) + "'"; }

std::string cols(size_t begin, size_t width) {
  return "columns " + std::to_string(begin + 1) + "-" + std::to_string(begin + width);
}

// The atom count of line 2 of a frame: a positive whole number, or -1.
long long parse_count(std::string_view line) {
  const std::string_view t = trim_view(line);
  if (t.empty() || t.size() > 12) return -1;
  for (char c : t)
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
  long long n = 0;
  if (!parse_whole(t, &n)) return -1;
  return n;
}

// The field width of the coordinates: the distance between the first two decimal points
// from column 21 on, which must equal that between the second and third. 0 if none.
size_t coordinate_width(std::string_view line) {
  if (line.size() <= kCoordColumn) return 0;
  const size_t p1 = line.find('.', kCoordColumn);
  if (p1 == std::string_view::npos) return 0;
  const size_t p2 = line.find('.', p1 + 1);
  if (p2 == std::string_view::npos) return 0;
  const size_t p3 = line.find('.', p2 + 1);
  if (p3 == std::string_view::npos || p3 - p2 != p2 - p1) return 0;
  const size_t w = p2 - p1;
  return w >= 5 && w <= 40 ? w : 0;
}

bool is_residue_number(std::string_view line) {
  int v = 0;
  return parse_whole(columns(line, 0, 5), &v);
}

class GroParser {
 public:
  GroParser(const std::string& text, const std::string& name) : lines_(text), name_(name) {}
  Structure read(int frame);

 private:
  [[noreturn]] void fail(const std::string& msg) const { throw InputError(name_, lines_.line_no(), msg); }
  Structure read_atoms(size_t natoms, int frame);
  void check_box(std::string_view line);

  TextLines lines_;
  const std::string& name_;
};

Structure GroParser::read(int frame) {
  if (frame < 1) throw InputError(name_ + ": model " + std::to_string(frame) + " requested (models count from 1)");
  for (int f = 1;; ++f) {
    std::string_view title, count;
    const bool more = lines_.next(&title);
    if (f > 1) {
      // After the last frame only blank lines may follow.
      bool blank_rest = !more || trim_view(title).empty();
      while (blank_rest && lines_.next(&title)) blank_rest = trim_view(title).empty();
      if (blank_rest || !more)
        throw InputError(name_ + ": model " + std::to_string(frame) + " requested, but the file has " +
                         std::to_string(f - 1) + (f - 1 == 1 ? " frame" : " frames"));
    }
    if (!more) throw InputError(name_ + ": empty file (no atoms)");
    if (!lines_.next(&count)) fail("missing atom count (the file ends after the title line)");
    const long long n = parse_count(count);
    if (n < 0) fail("atom count " + quoted(trim_view(count)) + " is not a whole number");
    if (n == 0) fail("no atoms (atom count 0)");
    if (uint64_t(n) + 1 > lines_.lines_left())
      fail("atom count " + std::to_string(n) + " needs " + std::to_string(n) + " atom lines and a box line, but only " +
           std::to_string(lines_.lines_left()) + " lines follow");
    if (f == frame) return read_atoms(size_t(n), frame);
    std::string_view skip;
    for (long long i = 0; i <= n; ++i) lines_.next(&skip);
  }
}

Structure GroParser::read_atoms(size_t natoms, int frame) {
  // The topology records, the Structure's arrays and strings.
  check_memory(double(natoms) * 400.0, name_ + ": GRO of " + std::to_string(natoms) + " atoms");
  TopologyBuilder builder(name_, std::to_string(frame), natoms);
  size_t width = 0;
  std::string_view line;
  for (size_t i = 0; i < natoms; ++i) {
    lines_.next(&line);  // present: counted in read()
    if (i == 0) {
      width = coordinate_width(line);
      if (width == 0)
        fail("no coordinates as GRO writes them: from column 21 on, three numbers with equally spaced "
             "decimal points");
    }
    const size_t need = kCoordColumn + 3 * width;
    if (line.size() < need)
      fail("truncated atom line (" + std::to_string(line.size()) + " columns; x, y, z need " + cols(0, need) + ")");
    TopologyAtom a;
    const std::string_view resnum = columns(line, 0, 5);
    if (!parse_whole(resnum, &a.residue_number))
      fail("malformed residue number " + quoted(resnum) + " (" + cols(0, 5) + ")");
    a.residue_name = std::string(columns(line, 5, 5));
    if (a.residue_name.empty()) fail("missing residue name (" + cols(5, 5) + ")");
    a.name = std::string(columns(line, 10, 5));
    if (a.name.empty()) fail("missing atom name (" + cols(10, 5) + ")");
    const int position = int(i + 1);
    int number = 0;
    if (parse_whole(columns(line, 15, 5), &number) && number >= 0 && number % 100000 != position % 100000)
      a.serial = number;  // a number of its own: kept
    else
      a.serial = position;  // agrees modulo 100000 (or absent)
    a.chain = "A";
    double xyz[3];
    for (int c = 0; c < 3; ++c) {
      const size_t begin = kCoordColumn + size_t(c) * width;
      const std::string_view field = columns(line, begin, width);
      const char* axis = c == 0 ? "x" : (c == 1 ? "y" : "z");
      double v = 0;
      if (!parse_whole(field, &v))
        fail(std::string("malformed ") + axis + " coordinate " + quoted(field) + " (" + cols(begin, width) + ")");
      if (!std::isfinite(v))
        fail(std::string("non-finite ") + axis + " coordinate " + quoted(field) + " (" + cols(begin, width) + ")");
      v *= kAngstromPerNm;
      if (std::fabs(v) > kMaxAbsCoordinateA)
        fail(std::string("absurd ") + axis + " coordinate " + std::string(field) + " nm (" + cols(begin, width) +
             "): beyond 1e7 A, the file is corrupt");
      xyz[c] = v;
    }
    a.position_A = Vec3d(xyz[0], xyz[1], xyz[2]);
    builder.add(std::move(a));
  }
  lines_.next(&line);
  check_box(line);
  return builder.finish();
}

void GroParser::check_box(std::string_view line) {
  const std::vector<std::string_view> f = split_fields(line);
  if (f.size() != 3 && f.size() != 9)
    fail("malformed box line " + quoted(trim_view(line)) + " (3 or 9 numbers, nm, expected after the atoms)");
  for (std::string_view v : f) {
    double x = 0;
    if (!parse_whole(v, &x) || !std::isfinite(x))
      fail("malformed box line: " + quoted(v) + " is not a finite number");
  }
}

}  // namespace

bool looks_like_gro(const std::string& text) {
  TextLines lines(text);
  std::string_view title, count, atom;
  if (!lines.next(&title) || !lines.next(&count) || !lines.next(&atom)) return false;
  return parse_count(count) > 0 && is_residue_number(atom) && coordinate_width(atom) > 0;
}

Structure read_gro(const std::string& text, const std::string& name, int frame) {
  return GroParser(text, name).read(frame);
}

}  // namespace ocular
