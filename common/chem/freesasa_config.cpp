#include "common/chem/freesasa_config.h"

#include <cctype>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "common/base/error.h"
#include "common/base/text.h"

namespace ocular {
namespace {


using Line = RadiusFileLine;

}  // namespace

std::vector<RadiusFileLine> radius_file_lines(const std::string& text) {
  std::vector<Line> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    Line l{number, {}};
    std::string w;
    while (fields >> w) l.words.push_back(w);
    if (!l.words.empty()) out.push_back(std::move(l));
  }
  return out;
}

namespace {

std::string field_count(const std::vector<std::string>& words) {
  return "(3 fields), got " + std::to_string(words.size());
}

}  // namespace

bool looks_like_freesasa_config(const std::string& text) {
  for (const Line& l : radius_file_lines(text)) {
    const std::string& w = l.words[0];
    if (w == "types:" || w == "atoms:" || w == "name:") return true;
  }
  return false;
}

RadiiTable parse_freesasa_config(const std::string& text, const std::string& name_for_messages) {
  const std::string& file = name_for_messages;
  RadiiTable t;
  t.source = file;

  // Pass 1: sections, name, types. Atom lines are kept for pass 2, so that they may name
  // types defined further down (FreeSASA reads the types section first too).
  enum class Section { None, Types, Atoms };
  struct Type {
    double radius_A;
    int line;
  };
  std::map<std::string, Type> types;
  std::vector<Line> atom_lines;
  Section section = Section::None;
  int types_header = 0, atoms_header = 0, name_line = 0;
  for (Line l : radius_file_lines(text)) {
    std::vector<std::string>& w = l.words;
    if (w[0] == "name:") {
      if (name_line)
        throw InputError(file, l.number, "second 'name:' line (first on line " + std::to_string(name_line) + ")");
      if (w.size() < 2) throw InputError(file, l.number, "'name:' without a name");
      name_line = l.number;
      t.name = w[1];
      for (size_t i = 2; i < w.size(); ++i) t.name += " " + w[i];
      t.name = shorten(t.name, 80);
      continue;
    }
    if (w[0] == "types:" || w[0] == "atoms:") {
      const bool is_types = w[0] == "types:";
      int& header = is_types ? types_header : atoms_header;
      if (header)
        throw InputError(file, l.number,
                         "second '" + w[0] + "' section (first on line " + std::to_string(header) + ")");
      header = l.number;
      section = is_types ? Section::Types : Section::Atoms;
      w.erase(w.begin());
      if (w.empty()) continue;
    }
    switch (section) {
      case Section::None:
        throw InputError(file, l.number,
                         "'" + shorten(w[0], 40) + "' before any 'types:' or 'atoms:' section (FreeSASA configuration)");
      case Section::Types: {
        if (w.size() != 3) throw InputError(file, l.number, "expected 'TYPE RADIUS CLASS' " + field_count(w));
        const double r = parse_table_radius(w[1], file, l.number);
        auto [it, inserted] = types.emplace(w[0], Type{r, l.number});
        if (!inserted)
          throw InputError(file, l.number,
                           "type '" + shorten(w[0], 40) + "' defined twice (first on line " +
                               std::to_string(it->second.line) + ")");
        break;
      }
      case Section::Atoms:
        if (w.size() != 3) throw InputError(file, l.number, "expected 'RESIDUE ATOM TYPE' " + field_count(w));
        atom_lines.push_back(std::move(l));
        break;
    }
  }

  // Pass 2: atoms.
  std::map<std::pair<std::string, std::string>, int> first_line;
  for (const Line& l : atom_lines) {
    const std::vector<std::string>& w = l.words;
    auto type = types.find(w[2]);
    if (type == types.end())
      throw InputError(file, l.number,
                       "unknown type '" + shorten(w[2], 40) + "' (" +
                           (types_header ? "not defined in the 'types:' section on line " + std::to_string(types_header)
                                         : std::string("the file has no 'types:' section")) +
                           ")");
    const std::string residue = ascii_upper(w[0]) == "ANY" ? "*" : ascii_upper(w[0]);
    auto key = std::make_pair(residue, ascii_upper(w[1]));
    auto [it, inserted] = first_line.emplace(key, l.number);
    if (!inserted)
      throw InputError(file, l.number,
                       "repeated entry " + shorten(w[0], 40) + " " + shorten(w[1], 40) + " (first on line " +
                           std::to_string(it->second) + ")");
    t.add(key.first, key.second, type->second.radius_A);
  }
  if (t.size() == 0)
    throw InputError(file + ": no atom entries (a FreeSASA configuration needs an 'atoms:' section with lines "
                            "'RESIDUE ATOM TYPE')");
  return t;
}

}  // namespace ocular
