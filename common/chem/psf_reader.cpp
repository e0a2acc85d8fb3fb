// The PSF reader (psf_reader.h): the header, the title and the !NATOM section.
#include "common/chem/psf_reader.h"

#include <cmath>
#include <cstring>

#include "common/base/error.h"
#include "common/base/resource_limits.h"
#include "common/base/text.h"
#include "common/chem/element_guess.h"
#include "common/chem/text_lines.h"
#include "common/chem/topology_builder.h"

namespace ocular {
namespace {

constexpr double kVirtualMassU = 0.5;  // below: a virtual site or Drude particle

std::string quoted(std::string_view s) { return "'" + shorten(std::string(s), 40) + "'"; }

bool iequals(std::string_view a, const char* b) {
  const size_t n = std::strlen(b);
  if (a.size() != n) return false;
  for (size_t i = 0; i < n; ++i)
    if (std::toupper(static_cast<unsigned char>(a[i])) != b[i]) return false;
  return true;
}

// "<count> !NAME..." -> count, or -1 when the line is not that section's header.
long long section_count(std::string_view line, const char* section) {
  const std::vector<std::string_view> f = split_fields(line);
  if (f.size() < 2) return -1;
  std::string_view tag = f[1];
  const size_t n = std::strlen(section);
  if (tag.size() < n) return -1;
  if (!iequals(tag.substr(0, n), section)) return -1;
  if (tag.size() > n && tag[n] != ':') return -1;
  long long v = 0;
  if (!parse_whole(f[0], &v) || v < 0) return -1;
  return v;
}

// "12", "-3", "12A" -> number and insertion code.
bool parse_resid(std::string_view s, int* num, char* icode) {
  *icode = ' ';
  if (!s.empty() && std::isalpha(static_cast<unsigned char>(s.back()))) {
    *icode = char(std::toupper(static_cast<unsigned char>(s.back())));
    s.remove_suffix(1);
  }
  return parse_whole(s, num);
}

struct PsfAtom {
  TopologyAtom atom;
  double mass_u = 0;
};

// The atom fields, or a reason why they are not there.
bool parse_fields(std::string_view id, std::string_view segid, std::string_view resid, std::string_view resname,
                  std::string_view name, std::string_view charge, std::string_view mass, PsfAtom* out,
                  std::string* why) {
  if (!parse_whole(id, &out->atom.serial)) return *why = "atom id " + quoted(id) + " is not a whole number", false;
  if (!parse_resid(resid, &out->atom.residue_number, &out->atom.icode))
    return *why = "residue id " + quoted(resid) + " is not a number (with an optional insertion letter)", false;
  if (resname.empty()) return *why = "missing residue name", false;
  if (name.empty()) return *why = "missing atom name", false;
  double q = 0;
  if (!parse_whole(charge, &q) || !std::isfinite(q)) return *why = "charge " + quoted(charge) + " is not a number", false;
  if (!parse_whole(mass, &out->mass_u) || !std::isfinite(out->mass_u))
    return *why = "mass " + quoted(mass) + " is not a number", false;
  if (out->mass_u < 0) return *why = "negative mass " + quoted(mass), false;
  out->atom.chain = segid.empty() ? "A" : std::string(segid);
  out->atom.residue_name = std::string(resname);
  out->atom.name = std::string(name);
  return true;
}

class PsfParser {
 public:
  PsfParser(const std::string& text, const std::string& name) : lines_(text), name_(name) {}
  Structure read();

 private:
  [[noreturn]] void fail(const std::string& msg) const { throw InputError(name_, lines_.line_no(), msg); }
  // The next non-blank line; InputError "what" at the end of the text.
  std::string_view next_nonblank(const std::string& what) {
    std::string_view line;
    while (lines_.next(&line))
      if (!trim_view(line).empty()) return line;
    throw InputError(name_ + ": " + what);
  }
  void parse_atom(std::string_view line, PsfAtom* out);

  TextLines lines_;
  const std::string& name_;
  bool extended_ = false;
};

void PsfParser::parse_atom(std::string_view line, PsfAtom* out) {
  std::string why;
  const std::vector<std::string_view> f = split_fields(line);
  if (f.size() >= 8 && parse_fields(f[0], f[1], f[2], f[3], f[4], f[6], f[7], out, &why)) return;
  // Fixed columns (a blank segment id leaves fewer words).
  std::string why_fixed;
  const bool ok = extended_
      ? parse_fields(columns(line, 0, 10), columns(line, 11, 8), columns(line, 20, 8), columns(line, 29, 8),
                     columns(line, 38, 8), columns(line, 54, 14), columns(line, 68, 14), out, &why_fixed)
      : parse_fields(columns(line, 0, 8), columns(line, 9, 4), columns(line, 14, 4), columns(line, 19, 4),
                     columns(line, 24, 4), columns(line, 34, 14), columns(line, 48, 14), out, &why_fixed);
  if (ok) return;
  if (f.size() < 8)
    fail("malformed atom line: " + std::to_string(f.size()) +
         " fields (id, segment, residue id, residue name, atom name, type, charge, mass expected)");
  fail("malformed atom line: " + why);
}

Structure PsfParser::read() {
  std::string_view header = next_nonblank("empty file (no atoms)");
  const std::vector<std::string_view> flags = split_fields(header);
  if (flags.empty() || !iequals(flags[0], "PSF")) fail("not a PSF file: the first word is not \"PSF\"");
  for (size_t i = 1; i < flags.size(); ++i)
    if (iequals(flags[i], "EXT")) extended_ = true;

  std::string_view line = next_nonblank("no !NATOM section (the file ends after its header)");
  long long ntitle = section_count(line, "!NTITLE");
  if (ntitle >= 0) {
    if (uint64_t(ntitle) > lines_.lines_left())
      fail("!NTITLE says " + std::to_string(ntitle) + " title lines, but only " +
           std::to_string(lines_.lines_left()) + " lines follow");
    std::string_view skip;
    for (long long i = 0; i < ntitle; ++i) lines_.next(&skip);
    line = next_nonblank("no !NATOM section (the file ends after its title)");
  }
  const long long natom = section_count(line, "!NATOM");
  if (natom < 0) fail("expected the !NATOM section (\"<count> !NATOM\"), found " + quoted(trim_view(line)));
  if (natom == 0) fail("no atoms (!NATOM 0)");
  if (uint64_t(natom) > lines_.lines_left())
    fail("!NATOM says " + std::to_string(natom) + " atoms, but only " + std::to_string(lines_.lines_left()) +
         " lines follow");
  const size_t n = size_t(natom);
  check_memory(double(n) * 600.0, name_ + ": PSF of " + std::to_string(n) + " atoms");

  std::vector<PsfAtom> atoms(n);
  bool any_mass = false;
  for (size_t i = 0; i < n; ++i) {
    lines_.next(&line);  // present: counted above
    if (trim_view(line).empty())
      fail("blank line where atom " + std::to_string(i + 1) + " of " + std::to_string(n) + " was expected");
    parse_atom(line, &atoms[i]);
    any_mass = any_mass || atoms[i].mass_u >= kVirtualMassU;
  }

  TopologyBuilder builder(name_, "1", n);
  for (PsfAtom& a : atoms) {
    if (any_mass) {
      if (a.mass_u < kVirtualMassU) {
        a.atom.element = 0;
      } else {
        const int z = element_from_mass(a.mass_u);
        a.atom.element = z > 0 ? z : -1;
      }
    }
    builder.add(std::move(a.atom));
  }
  return builder.finish();
}

}  // namespace

bool looks_like_psf(const std::string& text) {
  TextLines lines(text);
  std::string_view line;
  while (lines.next(&line)) {
    const std::string_view t = trim_view(line);
    if (t.empty()) continue;
    const std::vector<std::string_view> f = split_fields(t);
    return iequals(f[0], "PSF");
  }
  return false;
}

Structure read_psf(const std::string& text, const std::string& name) {
  Structure s = PsfParser(text, name).read();
  s.has_coordinates = false;
  return s;
}

}  // namespace ocular
