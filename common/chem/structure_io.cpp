// Structure reading through gemmi 0.5.7, with our own checks in front of it: gemmi's
// PDB reader does not validate numbers (a letter in a coordinate silently reads as 0)
// and its messages may span several lines, so every ATOM/HETATM line is checked here
// first and gemmi's messages are reshaped into one line naming the file.
#include "common/chem/structure_io.h"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gemmi/cif.hpp>
#include <gemmi/mmcif.hpp>
#include <gemmi/pdb.hpp>
#include <gemmi/resinfo.hpp>

#include "common/chem/element_data.h"
#include "common/chem/gro_reader.h"
#include "common/chem/psf_reader.h"
#include "common/base/error.h"
#include "common/base/input_file.h"
#include "common/base/resource_limits.h"
#include "common/base/text.h"

namespace ocular {
namespace {

[[noreturn]] void fail(const std::string& name, const std::string& msg) {
  throw InputError(name + ": " + msg);
}
[[noreturn]] void fail_line(const std::string& name, int line, const std::string& msg) {
  throw InputError(name, line, msg);
}

// Collapses whitespace runs (newlines included) to one space and caps the length.
std::string one_line(const std::string& s) {
  std::string out;
  bool space = false;
  for (char c : s) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      space = !out.empty();
    } else {
      if (space) out += ' ';
      space = false;
      out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
    }
  }
  if (out.size() > 300) out = out.substr(0, 297) + "...";
  return out;
}

// gemmi message -> "name:N: msg" (for "Problem in line N: msg") or "name: msg".
std::string reshape_gemmi_message(const std::string& name, const std::string& raw) {
  std::string msg = one_line(raw);
  static const char kPrefix[] = "Problem in line ";
  if (msg.rfind(kPrefix, 0) == 0) {
    const char* p = msg.c_str() + sizeof(kPrefix) - 1;
    char* end = nullptr;
    long line = std::strtol(p, &end, 10);
    if (end != p && *end == ':') {
      std::string rest = one_line(end + 1);
      return name + ":" + std::to_string(line) + ": " + rest;
    }
  }
  if (!name.empty() && msg.rfind(name, 0) == 0) return msg;  // PEGTL: "name:line:col(byte): ..."
  return name + ": " + msg;
}

// ---- reading bytes ----

bool has_magic(const std::string& b, unsigned char m0, unsigned char m1) {
  return b.size() >= 2 && static_cast<unsigned char>(b[0]) == m0 &&
         static_cast<unsigned char>(b[1]) == m1;
}

bool ends_with_ci(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i])
      return false;
  return true;
}

// Inflates gzip data (several concatenated members allowed). Done in memory with zlib
// rather than with gemmi::MaybeGzipped, which picks by file name only and guesses the
// output size from the trailer (refusing ratios above 100x).
std::string gunzip(const std::string& in, const std::string& name) {
  if (in.size() > 0xffffffffu) fail(name, "gzip file too large (over 4 GiB compressed)");
  z_stream zs{};
  if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK) fail(name, "cannot initialise zlib");
  std::string out;
  const uint64_t limit = resource_limits().max_input_bytes;
  out.reserve(std::min<size_t>(in.size() * 4, limit));
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  zs.avail_in = static_cast<uInt>(in.size());
  char buf[1 << 16];
  bool leading_blank = true;
  for (;;) {
    zs.next_out = reinterpret_cast<Bytef*>(buf);
    zs.avail_out = sizeof(buf);
    int ret = inflate(&zs, Z_NO_FLUSH);
    const size_t got = sizeof(buf) - zs.avail_out;
    if (out.size() + got > limit) {
      inflateEnd(&zs);
      fail_input_too_large(name + " (decompressed)", double(out.size() + got));
    }
    try {
      // Checked as it inflates: a bomb of zeros stops at its first block.
      check_text(buf, got, name, "structure file (after gzip decompression)", out.size());
    } catch (...) {
      inflateEnd(&zs);
      throw;
    }
    out.append(buf, got);
    // A bomb of blanks: no structure starts with 16 MiB of whitespace.
    if (leading_blank && std::all_of(buf, buf + got, [](char c) { return std::isspace(static_cast<unsigned char>(c)); })) {
      if (out.size() > (size_t(16) << 20)) {
        inflateEnd(&zs);
        fail(name, "empty file (the first 16 MiB after gzip decompression are blank)");
      }
    } else {
      leading_blank = false;
    }
    if (ret == Z_STREAM_END) {
      if (zs.avail_in == 0) break;
      // Another gzip member follows (or trailing garbage: then the magic is missing).
      if (zs.avail_in < 2 || zs.next_in[0] != 0x1f || zs.next_in[1] != 0x8b) break;
      inflateReset(&zs);
      continue;
    }
    if (ret == Z_BUF_ERROR && zs.avail_in == 0) {
      inflateEnd(&zs);
      fail(name, "truncated gzip data (the compressed stream ends early)");
    }
    if (ret != Z_OK) {
      std::string why = zs.msg ? zs.msg : "error " + std::to_string(ret);
      inflateEnd(&zs);
      fail(name, "corrupt gzip data (zlib: " + why + ")");
    }
  }
  inflateEnd(&zs);
  return out;
}

std::string read_file_text(const std::string& path) {
  std::string bytes = read_input_file(path, "structure file", InputKind::TextOrGzip);
  if (has_magic(bytes, 0x1f, 0x8b)) return gunzip(bytes, path);
  if (has_magic(bytes, 0x1f, 0x9d))
    fail(path, "Unix compress (.Z) data is not supported: decompress it first (gzip -dc)");
  if (bytes.rfind("BZh", 0) == 0 || bytes.rfind("\xfd" "7zXZ", 0) == 0)
    fail(path, "bzip2/xz data is not supported: decompress it first (or use gzip)");
  if (ends_with_ci(path, ".gz"))
    fail(path, bytes.empty() ? "empty file (no atoms)"
                             : "not gzip data, although the name ends in .gz");
  return bytes;
}

// ---- format detection ----

enum class Format { Pdb, Mmcif, Mmjson, Gro, Psf, Unknown };

bool starts_with_ci(const char* p, const char* end, const char* word) {
  for (; *word; ++word, ++p)
    if (p >= end || std::toupper(static_cast<unsigned char>(*p)) != *word) return false;
  return true;
}

// Calls fn(line_number, line, length without "\r\n") for each line until fn returns false.
template <typename Fn>
void for_each_line(const std::string& text, Fn&& fn) {
  int line_no = 0;
  for (const char *q = text.data(), *end = q + text.size(); q < end;) {
    const char* e = std::find(q, end, '\n');
    size_t len = size_t(e - q);
    if (len && q[len - 1] == '\r') --len;
    if (!fn(++line_no, q, len)) return;
    q = e + 1;
  }
}

// gemmi 0.5.7 reads the SSBOND/LINK distance (columns 74-78) from a line of 73 or more
// characters, and its number parser then reads up to three bytes past the
// line (a heap overflow, found by fuzzing): such lines are padded to 80 columns first,
// and so are short DBREF2 lines (below).
void pad_connection_records(std::string& text) {
  std::string out;  // built only once a line needs padding
  size_t copied = 0;  // text[0, copied) is in `out`
  for_each_line(text, [&](int, const char* line, size_t len) {
    // gemmi keeps a '\r' in the line's length, and tells records by their first four
    // letters in any case. (line[len] is '\0' at the end of the text.)
    const size_t raw = len + (line[len] == '\r' ? 1 : 0);
    // DBREF2 too, at any length below 80: gemmi reads its 10-column numbers at columns
    // 46-55 and 58-67 even past the line's end, from what the previous line left in its
    // buffer (an int overflow when that was digits, found by fuzzing).
    const bool dbref2 = starts_with_ci(line, line + len, "DBREF2") && raw < 80;
    if (dbref2 || (raw > 72 && raw < 80 &&
                   (starts_with_ci(line, line + len, "SSBO") || starts_with_ci(line, line + len, "LINK")))) {
      const size_t end = size_t(line - text.data()) + len;
      out.append(text, copied, end - copied).append(80 - len, ' ');
      copied = end;
    }
    return true;
  });
  if (copied == 0) return;
  out.append(text, copied, std::string::npos);
  text.swap(out);
}

// gemmi 0.5.7 reads at most `max_len` characters of a line and discards the rest up to the
// newline, but its discarding loop stops at the first byte >= 0x80 (a char compared as
// > 0), so the rest of a long line after such a byte becomes a line of its own (found by
// fuzzing: a "LINK" there read past its buffer). Lines are cut to `max_len` first, which
// is what gemmi means to read. ('\r' counts in gemmi's length and goes with the cut.)
void cut_long_lines(std::string& text, size_t max_len) {
  std::string out;  // built only once a line needs cutting
  size_t copied = 0;
  for_each_line(text, [&](int, const char* line, size_t len) {
    const size_t raw = len + (line[len] == '\r' ? 1 : 0);
    if (raw > max_len) {
      const size_t begin = size_t(line - text.data());
      out.append(text, copied, begin + max_len - copied);
      copied = begin + raw;  // the '\n' after it is copied with what follows
    }
    return true;
  });
  if (copied == 0) return;
  out.append(text, copied, std::string::npos);
  text.swap(out);
}

bool is_atom_record(const char* line, size_t len) {
  // gemmi compares the first four letters, case-insensitively.
  return len >= 4 && (starts_with_ci(line, line + len, "ATOM") ||
                      starts_with_ci(line, line + len, "HETA"));
}

Format detect_format(const std::string& text, bool default_pdb) {
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {  // skip blanks and '#' comment lines
    if (std::isspace(static_cast<unsigned char>(*p))) {
      ++p;
    } else if (*p == '#') {
      while (p < end && *p != '\n') ++p;
    } else {
      break;
    }
  }
  if (starts_with_ci(p, end, "DATA_")) return Format::Mmcif;
  if (p < end && *p == '{') return Format::Mmjson;
  // GRO and PSF (gro_reader.h, psf_reader.h): their shapes are no PDB file's.
  if (looks_like_psf(text)) return Format::Psf;
  if (looks_like_gro(text)) return Format::Gro;
  if (default_pdb) return Format::Pdb;
  static const char* const kRecords[] = {
      "HEADER", "OBSLTE", "TITLE", "SPLIT", "CAVEAT", "COMPND", "SOURCE", "KEYWDS",
      "EXPDTA", "NUMMDL", "MDLTYP", "AUTHOR", "REVDAT", "SPRSDE", "JRNL", "REMARK",
      "DBREF", "SEQADV", "SEQRES", "MODRES", "HET", "FORMUL", "HELIX", "SHEET",
      "SSBOND", "LINK", "CISPEP", "SITE", "CRYST1", "ORIGX", "SCALE", "MTRIX",
      "MODEL", "ATOM", "HETATM", "TER", "ENDMDL", "CONECT", "MASTER", "END"};
  // The first non-blank line must be a PDB record; any ATOM/HETATM line also counts.
  const char* line_end = std::find(p, end, '\n');
  for (const char* rec : kRecords) {
    size_t n = std::strlen(rec);
    if (starts_with_ci(p, line_end, rec) &&
        (p + n == line_end || !std::isalpha(static_cast<unsigned char>(p[n]))))
      return Format::Pdb;
  }
  bool atoms = false;
  for_each_line(text, [&](int, const char* q, size_t len) { return !(atoms = is_atom_record(q, len)); });
  return atoms ? Format::Pdb : Format::Unknown;
}

// ---- PDB line checks ----

std::string trim(const char* p, size_t n) {
  while (n && std::isspace(static_cast<unsigned char>(*p))) ++p, --n;
  while (n && std::isspace(static_cast<unsigned char>(p[n - 1]))) --n;
  return std::string(p, n);
}

// Parses a whole field as a number; false if it is not one.
bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* b = s.c_str();
  const char* e = b + s.size();
  if (*b == '+') ++b;
  auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e;
}

// Columns 73-80 of ATOM lines hold "IDCD" + a line serial in pre-2000s files: no element
// letters in 77-78, only digits and blanks in 77-80. Decided by the majority of lines.
bool is_legacy_pdb(const std::string& text) {
  size_t legacy = 0, modern = 0;
  for_each_line(text, [&](int, const char* q, size_t len) {
    if (is_atom_record(q, len) && len >= 77) {
      const char* c = q + 76;
      if (std::isalpha(static_cast<unsigned char>(c[0])) ||
          (len >= 78 && std::isalpha(static_cast<unsigned char>(c[1])))) {
        ++modern;
      } else {
        bool digits = false, only = true;
        for (size_t i = 76; i < std::min<size_t>(len, 80); ++i) {
          if (std::isdigit(static_cast<unsigned char>(q[i]))) digits = true;
          else if (q[i] != ' ') only = false;
        }
        if (digits && only) ++legacy;
      }
    }
    return true;
  });
  return legacy > modern;
}

void check_number_field(const std::string& name, int line_no, const char* line, size_t len,
                        size_t col0, size_t width, const char* what, bool required) {
  std::string cols = std::to_string(col0 + 1) + "-" + std::to_string(col0 + width);
  std::string field = len > col0 ? trim(line + col0, std::min(width, len - col0)) : "";
  if (field.empty()) {
    if (required) fail_line(name, line_no, std::string("missing ") + what + " (columns " + cols + ")");
    return;
  }
  double v = 0;
  if (!parse_number(field, v))
    fail_line(name, line_no, std::string("malformed ") + what + " '" + field + "' (columns " + cols + ")");
  if (!std::isfinite(v))
    fail_line(name, line_no, std::string("non-finite ") + what + " '" + field + "' (columns " + cols + ")");
  if (required && std::fabs(v) > kMaxAbsCoordinateA)
    fail_line(name, line_no, std::string("absurd ") + what + " " + field + " A (columns " + cols +
                                 "): beyond 1e7 A, the file is corrupt");
}

// An integer field as gemmi 0.5.7's read_int takes it (blanks, a sign, then digits up to
// `width` columns): refused when its value does not fit an int, which gemmi would overflow
// (undefined behaviour: its 10-column DBREF2 fields, found by fuzz_pdb).
void check_int_field(const std::string& name, int line_no, const char* q, size_t len, size_t start, size_t width,
                     const char* what) {
  if (len <= start) return;
  const size_t end = std::min(len, start + width);
  size_t i = start;
  while (i < end && q[i] == ' ') ++i;
  if (i < end && (q[i] == '-' || q[i] == '+')) ++i;
  long long v = 0;
  for (; i < end && q[i] >= '0' && q[i] <= '9'; ++i) {
    v = v * 10 + (q[i] - '0');
    if (v > 2147483647LL)
      fail_line(name, line_no, std::string(what) + " '" + std::string(q + start, end - start) + "' (columns " +
                                   std::to_string(start + 1) + "-" + std::to_string(end) + "): out of range");
  }
}

// Checks every ATOM/HETATM line (up to END) that gemmi would take without complaint, and
// the integer fields gemmi could overflow.
void check_pdb_lines(const std::string& text, const std::string& name, size_t max_len) {
  for_each_line(text, [&](int line_no, const char* q, size_t len) {
    len = std::min(len, max_len);
    if (len >= 3 && starts_with_ci(q, q + len, "END") && (len == 3 || q[3] == ' '))
      return false;  // gemmi stops at END
    if (len >= 6 && starts_with_ci(q, q + len, "DBREF2")) {
      check_int_field(name, line_no, q, len, 45, 10, "DBREF2 sequence begin");
      check_int_field(name, line_no, q, len, 57, 10, "DBREF2 sequence end");
    }
    if (is_atom_record(q, len)) {
      std::string rec = std::toupper(static_cast<unsigned char>(q[0])) == 'A' ? "ATOM" : "HETATM";
      if (len < 54)
        fail_line(name, line_no, "truncated " + rec + " record (" + std::to_string(len) +
                                     " columns; coordinates need columns 31-54)");
      check_number_field(name, line_no, q, len, 30, 8, "x coordinate", true);
      check_number_field(name, line_no, q, len, 38, 8, "y coordinate", true);
      check_number_field(name, line_no, q, len, 46, 8, "z coordinate", true);
      check_number_field(name, line_no, q, len, 54, 6, "occupancy", false);
      check_number_field(name, line_no, q, len, 60, 6, "B-factor", false);
      if (len >= 79) {  // charge as gemmi reads it: "2+", "+2" or blank
        char d = q[78], s = len >= 80 ? q[79] : ' ';
        if (std::isdigit(static_cast<unsigned char>(s))) std::swap(d, s);
        bool ok = (d == ' ' && s == ' ') ||
                  (std::isdigit(static_cast<unsigned char>(d)) && (s == '+' || s == '-' || s == ' ')) ||
                  !std::isdigit(static_cast<unsigned char>(d));
        if (!ok)
          fail_line(name, line_no, "malformed charge '" + std::string(q + 78, len >= 80 ? 2 : 1) +
                                       "' (columns 79-80)");
      }
    }
    return true;
  });
}

// ---- gemmi -> Structure ----

bool has_atom(const gemmi::Residue& r, const char* atom_name) {
  for (const gemmi::Atom& a : r.atoms)
    if (a.name == atom_name) return true;
  return false;
}

bool all_altloc(const gemmi::Residue& r) {
  if (r.atoms.empty()) return false;
  for (const gemmi::Atom& a : r.atoms)
    if (!a.has_altloc()) return false;
  return true;
}

float max_occupancy(const gemmi::Residue& r) {
  float m = -1;
  for (const gemmi::Atom& a : r.atoms) m = std::max(m, a.occ);
  return m;
}

// Point mutations ("microheterogeneity"): consecutive residues with one sequence id,
// different names, every atom with an altloc. Keeps the one of highest occupancy.
std::vector<bool> skipped_residues(const gemmi::Chain& ch) {
  std::vector<bool> skip(ch.residues.size(), false);
  size_t i = 0;
  while (i < ch.residues.size()) {
    size_t j = i + 1;
    while (j < ch.residues.size() && ch.residues[j].seqid == ch.residues[i].seqid &&
           all_altloc(ch.residues[i]) && all_altloc(ch.residues[j]))
      ++j;
    if (j - i > 1) {
      size_t best = i;
      for (size_t k = i + 1; k < j; ++k)
        if (max_occupancy(ch.residues[k]) > max_occupancy(ch.residues[best])) best = k;
      for (size_t k = i; k < j; ++k) skip[k] = k != best;
    }
    i = j;
  }
  return skip;
}

// Indices of the atoms kept: all without altloc, and per atom name the altloc'd atom of
// highest occupancy (ties: first), at the place of that name's first conformer.
std::vector<size_t> kept_atoms(const gemmi::Residue& r) {
  std::vector<size_t> keep;
  keep.reserve(r.atoms.size());
  for (size_t i = 0; i < r.atoms.size(); ++i) {
    const gemmi::Atom& a = r.atoms[i];
    if (!a.has_altloc()) {
      keep.push_back(i);
      continue;
    }
    bool merged = false;
    for (size_t& k : keep) {
      const gemmi::Atom& b = r.atoms[k];
      if (b.has_altloc() && b.name == a.name) {
        if (a.occ > b.occ) k = i;
        merged = true;
        break;
      }
    }
    if (!merged) keep.push_back(i);
  }
  return keep;
}

uint8_t residue_flags(const gemmi::Residue& r) {
  gemmi::ResidueInfo ri = gemmi::find_tabulated_residue(r.name);
  uint8_t f = 0;
  bool water = ri.is_water() || r.entity_type == gemmi::EntityType::Water;
  if (water) f |= ATOM_WATER;
  // An ATOM record (group_PDB ATOM) is polymer whatever the entity says: gemmi calls
  // a one-residue chain a non-polymer entity, which would hide a single residue.
  const bool atom_record = r.het_flag == 'A';
  if (water || r.het_flag == 'H' ||
      (!atom_record && (r.entity_type == gemmi::EntityType::NonPolymer ||
                        r.entity_type == gemmi::EntityType::Branched)))
    f |= ATOM_HETERO;
  if (!water) {
    if (ri.is_amino_acid() ||
        (!ri.found() && has_atom(r, "N") && has_atom(r, "CA") && has_atom(r, "C")))
      f |= ATOM_PROTEIN;
    else if (ri.is_nucleic_acid() ||
             (!ri.found() && has_atom(r, "C1'") && has_atom(r, "C4'") &&
              (has_atom(r, "P") || has_atom(r, "O3'"))))
      f |= ATOM_NUCLEIC;
  }
  return f;
}

std::string describe_atom(const gemmi::Chain& ch, const gemmi::Residue& r, const gemmi::Atom& a) {
  return "atom " + std::to_string(a.serial) + " (" + a.name + " of " + r.name + " " + ch.name +
         "/" + r.seqid.str() + ")";
}

Structure convert(const gemmi::Model& model, const std::string& name) {
  Structure s;
  s.source = name;
  s.model = model.name;
  size_t n = 0;
  for (const gemmi::Chain& ch : model.chains)
    for (const gemmi::Residue& r : ch.residues) n += r.atoms.size();
  s.position.reserve(n);

  for (const gemmi::Chain& ch : model.chains) {
    std::vector<bool> skip = skipped_residues(ch);
    Chain chain;
    chain.name = ch.name;
    chain.first_residue = uint32_t(s.residues.size());
    for (size_t ri = 0; ri < ch.residues.size(); ++ri) {
      if (skip[ri]) continue;
      const gemmi::Residue& r = ch.residues[ri];
      std::vector<size_t> keep = kept_atoms(r);
      if (keep.empty()) continue;
      Residue res;
      res.name = r.name;
      res.seq_num = r.seqid.num.has_value() ? r.seqid.num.value : 0;
      res.icode = r.seqid.icode ? r.seqid.icode : ' ';
      res.chain = int(s.chains.size());
      res.first_atom = uint32_t(s.position.size());
      res.atom_count = uint32_t(keep.size());
      uint8_t rflags = residue_flags(r);
      for (size_t k : keep) {
        const gemmi::Atom& a = r.atoms[k];
        Vec3d p(a.pos.x, a.pos.y, a.pos.z);
        for (int c = 0; c < 3; ++c) {
          const char* axis = c == 0 ? "x" : (c == 1 ? "y" : "z");
          if (!std::isfinite(p[c]))
            fail(name, describe_atom(ch, r, a) + " has a non-finite or malformed " + axis +
                           " coordinate");
          if (std::fabs(p[c]) > kMaxAbsCoordinateA)
            fail(name, describe_atom(ch, r, a) + " has an absurd " + axis + " coordinate " +
                           std::to_string(p[c]) + " A: beyond 1e7 A, the file is corrupt");
        }
        int z = a.element.atomic_number();
        if (z < 0 || z > kMaxAtomicNumber) z = 0;
        uint8_t f = rflags;
        if (z == 1) f |= ATOM_HYDROGEN;
        s.position.push_back(p);
        s.element.push_back(uint8_t(z));
        s.vdw_radius_A.push_back(element_info(z).vdw_radius_A);
        // mmCIF may give '?' for B or occupancy: read as unknown -> 0 and 1.
        s.b_factor.push_back(std::isfinite(a.b_iso) ? a.b_iso : 0.0f);
        s.occupancy.push_back(std::isfinite(a.occ) ? a.occ : 1.0f);
        s.residue.push_back(uint32_t(s.residues.size()));
        s.flags.push_back(f);
        s.atom_name.push_back(a.name);
        s.altloc.push_back(a.altloc ? a.altloc : ' ');
        s.serial.push_back(a.serial);
      }
      s.residues.push_back(std::move(res));
    }
    chain.residue_count = uint32_t(s.residues.size()) - chain.first_residue;
    if (chain.residue_count) s.chains.push_back(std::move(chain));
  }
  return s;
}

// gemmi reads integers (residue numbers, serials, counts, in _atom_site, _struct_conn,
// _struct_conf and more) with an int parser that overflows silently (found by fuzzing): a
// whole number beyond the int range anywhere in the block is refused instead of becoming
// a wrong number. Real files hold none (ids and counts stay far below 2^31).
void check_cif_integers(const gemmi::cif::Block& block, const std::string& name) {
  auto check = [&](const std::string& tag, const std::string& v, int line, size_t row) {
    // gemmi's parser takes the leading digits of a value, whatever follows them.
    size_t i = (!v.empty() && (v[0] == '-' || v[0] == '+')) ? 1 : 0;
    size_t end = i;
    while (end < v.size() && std::isdigit(static_cast<unsigned char>(v[end]))) ++end;
    if (end - i < 10) return;
    size_t first = i;
    while (first + 1 < end && v[first] == '0') ++first;
    const std::string digits = v.substr(first, end - first);
    if (digits.size() < 10 || (digits.size() == 10 && digits <= "2147483647")) return;
    const std::string msg = tag + (row > 0 ? " (row " + std::to_string(row) + ")" : "") + " is '" + shorten(v, 24) +
                            "': a number beyond the 32-bit integer range";
    if (line > 0) throw InputError(name, line, msg);
    fail(name, msg);
  };
  for (const gemmi::cif::Item& item : block.items) {
    if (item.type == gemmi::cif::ItemType::Pair) {
      check(item.pair[0], item.pair[1], item.line_number, 0);
    } else if (item.type == gemmi::cif::ItemType::Loop) {
      const gemmi::cif::Loop& loop = item.loop;
      const size_t w = loop.tags.size();
      for (size_t k = 0; w > 0 && k < loop.values.size(); ++k)
        check(loop.tags[k % w], loop.values[k], item.line_number, k / w + 1);
    }
  }
}

// gemmi silently reads no atoms when a tag it requires is missing: say which.
void check_atom_site_tags(const gemmi::cif::Block& block, const std::string& name) {
  static const char* const kRequired[] = {"id", "type_symbol", "label_alt_id", "label_asym_id",
                                          "Cartn_x", "Cartn_y", "Cartn_z", "occupancy",
                                          "B_iso_or_equiv", "auth_seq_id"};
  std::string missing;
  size_t present = 0;
  for (const char* tag : kRequired) {
    if (block.has_tag(std::string("_atom_site.") + tag)) ++present;
    else missing += std::string(missing.empty() ? "" : ", ") + "_atom_site." + tag;
  }
  if (present > 0 && !missing.empty())
    fail(name, "no atoms read: the _atom_site table lacks " + missing);
}

Structure parse_text(std::string text, const std::string& name, const LoadOptions& opt,
                     bool default_pdb) {
  if (std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }))
    fail(name, "empty file (no atoms)");
  if (std::memchr(text.data(), '\0', text.size()))
    fail(name, "unknown format: binary data, not PDB or mmCIF text");
  Format format = detect_format(text, default_pdb);
  if (format == Format::Mmjson) fail(name, "unknown format: mmJSON is not supported (use PDB or mmCIF)");
  if (format == Format::Unknown)
    fail(name, "unknown format: neither PDB (no PDB records such as ATOM or HEADER) nor mmCIF "
               "(no data_ block)");
  if (format == Format::Gro) return read_gro(text, name, opt.model);
  if (format == Format::Psf) {
    if (opt.model != 1)
      fail(name, "model " + std::to_string(opt.model) +
                     " requested, but a PSF file has 1 model (and no coordinates)");
    return read_psf(text, name);
  }

  // gemmi's document and structure, and ours: peak growth measured 8.3x the text for the
  // 6ZU5 ribosome mmCIF (21 MB -> 175 MB) and 4.3x for 1AON's PDB (5 MB -> 21 MB).
  check_memory(double(text.size()) * 10.0, name + ": reading " + format_bytes(double(text.size())));
  gemmi::Structure gst;
  try {
    if (format == Format::Pdb) {
      if (text.back() != '\n') text += '\n';
      bool legacy = is_legacy_pdb(text);
      check_pdb_lines(text, name, legacy ? 72 : 120);
      cut_long_lines(text, legacy ? 72 : 120);
      pad_connection_records(text);
      gemmi::PdbReadOptions po;
      if (legacy) po.max_line_length = 72;  // columns 73-80 hold ID + serial, not element
      gst = gemmi::read_pdb_string(text, name, po);
    } else {
      gemmi::cif::Document doc = gemmi::cif::read_memory(text.data(), text.size(), name.c_str());
      if (doc.blocks.empty()) fail(name, "no atoms (no mmCIF data block)");
      check_atom_site_tags(doc.blocks[0], name);
      check_cif_integers(doc.blocks[0], name);
      gst = gemmi::make_structure(doc);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    std::string msg = reshape_gemmi_message(name, e.what());
    // gemmi's mmCIF value errors ("not an integer: x") name neither file nor place.
    if (format == Format::Mmcif && msg.rfind(name + ": ", 0) == 0)
      msg.insert(name.size() + 2, "invalid mmCIF: ");
    throw InputError(msg);
  }

  const size_t n_models = gst.models.size();
  bool any_atoms = false;
  for (const gemmi::Model& m : gst.models)
    for (const gemmi::Chain& ch : m.chains) any_atoms = any_atoms || !ch.residues.empty();
  if (!any_atoms) fail(name, "no atoms (no ATOM/HETATM records)");
  if (opt.model < 1 || size_t(opt.model) > n_models)
    fail(name, "model " + std::to_string(opt.model) + " requested, but the file has " +
                   std::to_string(n_models) + (n_models == 1 ? " model" : " models"));
  Structure s = convert(gst.models[size_t(opt.model - 1)], name);
  if (s.atom_count() == 0) fail(name, "no atoms in model " + std::to_string(opt.model));
  return s;
}

}  // namespace

Structure load_structure(const std::string& path, const LoadOptions& options) {
  return parse_text(read_file_text(path), path, options, false);
}

Structure load_structure_from_memory(const std::string& text, const std::string& name_for_messages,
                                     const LoadOptions& options) {
  return parse_text(text, name_for_messages, options, true);
}

}  // namespace ocular
