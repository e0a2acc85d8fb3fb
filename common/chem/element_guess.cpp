// Guessing elements from atom names and masses (element_guess.h).
#include "common/chem/element_guess.h"

#include <cctype>
#include <cmath>
#include <cstring>

#include "common/chem/element_data.h"

namespace ocular {
namespace {

// Standard atomic weights, u (IUPAC 2021, conventional/abridged values; for elements
// without a standard weight, the mass number of the longest-lived isotope), Z = 1..92.
constexpr double kAtomicWeight[93] = {
    0,       1.008,   4.0026,  6.94,    9.0122,  10.81,   12.011,  14.007,  15.999,  18.998,
    20.180,  22.990,  24.305,  26.982,  28.085,  30.974,  32.06,   35.45,   39.95,   39.098,
    40.078,  44.956,  47.867,  50.942,  51.996,  54.938,  55.845,  58.933,  58.693,  63.546,
    65.38,   69.723,  72.630,  74.922,  78.971,  79.904,  83.798,  85.468,  87.62,   88.906,
    91.224,  92.906,  95.95,   98.0,    101.07,  102.91,  106.42,  107.87,  112.41,  114.82,
    118.71,  121.76,  127.60,  126.90,  131.29,  132.91,  137.33,  138.91,  140.12,  140.91,
    144.24,  145.0,   150.36,  151.96,  157.25,  158.93,  162.50,  164.93,  167.26,  168.93,
    173.05,  174.97,  178.49,  180.95,  183.84,  186.21,  190.23,  192.22,  195.08,  196.97,
    200.59,  204.38,  207.2,   208.98,  209.0,   210.0,   222.0,   223.0,   226.0,   227.0,
    232.04,  231.04,  238.03};

// The letters of an atom name after leading digits, up to the first non-letter, upper case.
std::string name_letters(const std::string& name) {
  size_t i = 0;
  while (i < name.size() && (std::isdigit(static_cast<unsigned char>(name[i])) || name[i] == ' ')) ++i;
  std::string out;
  for (; i < name.size() && std::isalpha(static_cast<unsigned char>(name[i])); ++i)
    out += char(std::toupper(static_cast<unsigned char>(name[i])));
  return out;
}

int first_letter_element(const std::string& letters) {
  if (letters.empty()) return 0;
  return element_from_symbol(letters.substr(0, 1));  // "D" gives hydrogen
}

// CHARMM's names of ion residues/atoms.
int charmm_ion(const std::string& s) {
  static const struct { const char* name; int z; } kIons[] = {
      {"SOD", 11}, {"CLA", 17}, {"POT", 19}, {"CAL", 20}, {"CES", 55}, {"LIT", 3},
      {"RUB", 37}, {"BAR", 56}, {"ZN2", 30}, {"CD2", 48}, {"MG", 12}};
  for (const auto& ion : kIons)
    if (s == ion.name) return ion.z;
  return 0;
}

std::string upper_trimmed(const std::string& s) {
  std::string out;
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c))) out += char(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

double standard_atomic_weight(int z) { return z >= 1 && z <= 92 ? kAtomicWeight[z] : 0.0; }

int element_from_mass(double mass_u) {
  if (!std::isfinite(mass_u) || mass_u < 0.5) return 0;
  int best = 0;
  double best_d = 0.1;
  for (int z = 1; z <= 92; ++z) {
    const double d = std::fabs(mass_u - kAtomicWeight[z]);
    if (d <= best_d) best = z, best_d = d;
  }
  return best;
}

int element_from_atom_name(const std::string& atom_name, const std::string& residue_name, ResidueClass cls,
                           size_t residue_atoms) {
  const std::string letters = name_letters(atom_name);
  if (cls == ResidueClass::Water) {
    if (letters.empty()) return 0;
    if (letters[0] == 'O') return 8;
    if (letters[0] == 'H' || letters[0] == 'D') return 1;
    return 0;  // virtual site
  }
  if (cls == ResidueClass::Other && residue_atoms == 1) {
    const std::string res = upper_trimmed(residue_name);
    if (int z = charmm_ion(res)) return z;
    if (int z = charmm_ion(upper_trimmed(atom_name))) return z;
    // The residue name without charge signs and digits: "NA+", "ZN2", "CL-".
    std::string bare;
    for (char c : res)
      if (std::isalpha(static_cast<unsigned char>(c))) bare += c;
    if (bare.size() <= 2) {
      if (int z = element_from_symbol(bare)) return z;
    }
    if (letters.size() <= 2) {
      if (int z = element_from_symbol(letters)) return z;
    }
  }
  if (cls == ResidueClass::Protein || cls == ResidueClass::Nucleic) {
    if (letters == "SE" && upper_trimmed(residue_name) == "MSE") return 34;
    return first_letter_element(letters);
  }
  if (letters.rfind("CL", 0) == 0) return 17;
  if (letters.rfind("BR", 0) == 0) return 35;
  static const char* const kMetals[] = {"FE", "ZN", "MG", "MN", "CU"};
  for (const char* m : kMetals)
    if (letters == m) return element_from_symbol(m);
  return first_letter_element(letters);
}

}  // namespace ocular
