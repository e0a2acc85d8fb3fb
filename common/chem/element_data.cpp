#include "common/chem/element_data.h"

#include <gemmi/elem.hpp>

#include <array>
#include <cctype>

namespace ocular {
namespace {

constexpr Rgb hex(unsigned v) {
  return Rgb(float((v >> 16) & 0xff) / 255.0f, float((v >> 8) & 0xff) / 255.0f,
             float(v & 0xff) / 255.0f);
}

// Radius sources (ElementInfo::radius_source).
constexpr const char* kBondi = "Bondi 1964";
constexpr const char* kMantina = "Mantina 2009";
constexpr const char* kGemmi = "gemmi 0.5.7 vdw_radius (cctbx eltbx table)";
constexpr const char* kNoValue = "fallback 2.0 A (no published value; Z > 103)";
constexpr const char* kUnknown = "fallback 2.0 A (unknown element)";
constexpr float F = kFallbackVdwRadiusA;
// Marks the radii taken from gemmi::vdw_radius() when the table is first used.
constexpr float G = -1.0f;
// Covalent radius where Cordero 2008 gives none (Z > 96, unknown atoms).
constexpr float kNoCov = 1.50f;
// Color of elements past meitnerium (109) and of unknown atoms: Jmol's catch-all pink.
constexpr unsigned kNoColor = 0xFF1493;

// Van der Waals radii:
//  B = Bondi 1964, Table I (nonmetals, incl. H 1.20) and his metal values (Li, Na, K,
//      Mg, Ni, Cu, Zn, Ga, Pd, Ag, Cd, In, Sn, Pt, Au, Hg, Tl, Pb, U). Pt is quoted as
//      1.72 in the 1964 tables (1.75 in some later compilations, gemmi's among them);
//      Cd 1.58 and Hg 1.55 are the 1964 values (Bondi's 1966 note revised them to 1.62
//      and 1.70).
//  M = Mantina et al. 2009, Table 12, for the main-group elements Bondi lacks (Be, B,
//      Al, Ca, Ge, Rb, Sr, Sb, Cs, Ba, Bi, Po, At, Rn, Fr, Ra); Mantina's other entries
//      repeat Bondi's (except H 1.10 and Li 1.81, Br 1.83, where Bondi's are kept).
//  G = the other elements up to lawrencium (Sc-Co, Y-Rh, La-Lu, Hf-Ir, Ac, Th, Pa,
//      Np-Lr): gemmi's vdw_radius() (gemmi/elem.hpp, read at run time, not copied). gemmi
//      takes Bondi and Mantina from Wikipedia's "Atomic radii of the elements (data page)"
//      and fills the gaps from cctbx's eltbx/van_der_waals_radii.py (P. Afonine), e.g. Fe
//      1.26, Co 1.13, Mn 1.19, Mo 1.75; its Sc 2.11 is the Wikipedia value. cctbx cites
//      no source for these metals, and some (V 1.06, Co 1.13, Fe 1.26) are below the
//      element's covalent radius: treat them as rough. gemmi agrees with every B and M
//      value here except Pt (1.75).
//  F = 2.0 A where nothing is published: Rf-Og (gemmi has 1.00 placeholders there) and
//      unknown atoms (Z = 0).
// Covalent radii: Cordero et al. 2008 (C sp3 0.76; Mn, Fe, Co low spin).
// Colors: Jmol CPK palette (sRGB hex).
const ElementInfo kRaw[kMaxAtomicNumber + 1] = {
    {"X", F, kNoCov, hex(kNoColor), kUnknown},
    {"H", 1.20f, 0.31f, hex(0xFFFFFF), kBondi},
    {"He", 1.40f, 0.28f, hex(0xD9FFFF), kBondi},
    {"Li", 1.82f, 1.28f, hex(0xCC80FF), kBondi},
    {"Be", 1.53f, 0.96f, hex(0xC2FF00), kMantina},
    {"B", 1.92f, 0.84f, hex(0xFFB5B5), kMantina},
    {"C", 1.70f, 0.76f, hex(0x909090), kBondi},
    {"N", 1.55f, 0.71f, hex(0x3050F8), kBondi},
    {"O", 1.52f, 0.66f, hex(0xFF0D0D), kBondi},
    {"F", 1.47f, 0.57f, hex(0x90E050), kBondi},
    {"Ne", 1.54f, 0.58f, hex(0xB3E3F5), kBondi},
    {"Na", 2.27f, 1.66f, hex(0xAB5CF2), kBondi},
    {"Mg", 1.73f, 1.41f, hex(0x8AFF00), kBondi},
    {"Al", 1.84f, 1.21f, hex(0xBFA6A6), kMantina},
    {"Si", 2.10f, 1.11f, hex(0xF0C8A0), kBondi},
    {"P", 1.80f, 1.07f, hex(0xFF8000), kBondi},
    {"S", 1.80f, 1.05f, hex(0xFFFF30), kBondi},
    {"Cl", 1.75f, 1.02f, hex(0x1FF01F), kBondi},
    {"Ar", 1.88f, 1.06f, hex(0x80D1E3), kBondi},
    {"K", 2.75f, 2.03f, hex(0x8F40D4), kBondi},
    {"Ca", 2.31f, 1.76f, hex(0x3DFF00), kMantina},
    {"Sc", G, 1.70f, hex(0xE6E6E6), kGemmi},
    {"Ti", G, 1.60f, hex(0xBFC2C7), kGemmi},
    {"V", G, 1.53f, hex(0xA6A6AB), kGemmi},
    {"Cr", G, 1.39f, hex(0x8A99C7), kGemmi},
    {"Mn", G, 1.39f, hex(0x9C7AC7), kGemmi},
    {"Fe", G, 1.32f, hex(0xE06633), kGemmi},
    {"Co", G, 1.26f, hex(0xF090A0), kGemmi},
    {"Ni", 1.63f, 1.24f, hex(0x50D050), kBondi},
    {"Cu", 1.40f, 1.32f, hex(0xC88033), kBondi},
    {"Zn", 1.39f, 1.22f, hex(0x7D80B0), kBondi},
    {"Ga", 1.87f, 1.22f, hex(0xC28F8F), kBondi},
    {"Ge", 2.11f, 1.20f, hex(0x668F8F), kMantina},
    {"As", 1.85f, 1.19f, hex(0xBD80E3), kBondi},
    {"Se", 1.90f, 1.20f, hex(0xFFA100), kBondi},
    {"Br", 1.85f, 1.20f, hex(0xA62929), kBondi},
    {"Kr", 2.02f, 1.16f, hex(0x5CB8D1), kBondi},
    {"Rb", 3.03f, 2.20f, hex(0x702EB0), kMantina},
    {"Sr", 2.49f, 1.95f, hex(0x00FF00), kMantina},
    {"Y", G, 1.90f, hex(0x94FFFF), kGemmi},
    {"Zr", G, 1.75f, hex(0x94E0E0), kGemmi},
    {"Nb", G, 1.64f, hex(0x73C2C9), kGemmi},
    {"Mo", G, 1.54f, hex(0x54B5B5), kGemmi},
    {"Tc", G, 1.47f, hex(0x3B9E9E), kGemmi},
    {"Ru", G, 1.46f, hex(0x248F8F), kGemmi},
    {"Rh", G, 1.42f, hex(0x0A7D8C), kGemmi},
    {"Pd", 1.63f, 1.39f, hex(0x006985), kBondi},
    {"Ag", 1.72f, 1.45f, hex(0xC0C0C0), kBondi},
    {"Cd", 1.58f, 1.44f, hex(0xFFD98F), kBondi},
    {"In", 1.93f, 1.42f, hex(0xA67573), kBondi},
    {"Sn", 2.17f, 1.39f, hex(0x668080), kBondi},
    {"Sb", 2.06f, 1.39f, hex(0x9E63B5), kMantina},
    {"Te", 2.06f, 1.38f, hex(0xD47A00), kBondi},
    {"I", 1.98f, 1.39f, hex(0x940094), kBondi},
    {"Xe", 2.16f, 1.40f, hex(0x429EB0), kBondi},
    {"Cs", 3.43f, 2.44f, hex(0x57178F), kMantina},
    {"Ba", 2.68f, 2.15f, hex(0x00C900), kMantina},
    {"La", G, 2.07f, hex(0x70D4FF), kGemmi},
    {"Ce", G, 2.04f, hex(0xFFFFC7), kGemmi},
    {"Pr", G, 2.03f, hex(0xD9FFC7), kGemmi},
    {"Nd", G, 2.01f, hex(0xC7FFC7), kGemmi},
    {"Pm", G, 1.99f, hex(0xA3FFC7), kGemmi},
    {"Sm", G, 1.98f, hex(0x8FFFC7), kGemmi},
    {"Eu", G, 1.98f, hex(0x61FFC7), kGemmi},
    {"Gd", G, 1.96f, hex(0x45FFC7), kGemmi},
    {"Tb", G, 1.94f, hex(0x30FFC7), kGemmi},
    {"Dy", G, 1.92f, hex(0x1FFFC7), kGemmi},
    {"Ho", G, 1.92f, hex(0x00FF9C), kGemmi},
    {"Er", G, 1.89f, hex(0x00E675), kGemmi},
    {"Tm", G, 1.90f, hex(0x00D452), kGemmi},
    {"Yb", G, 1.87f, hex(0x00BF38), kGemmi},
    {"Lu", G, 1.87f, hex(0x00AB24), kGemmi},
    {"Hf", G, 1.75f, hex(0x4DC2FF), kGemmi},
    {"Ta", G, 1.70f, hex(0x4DA6FF), kGemmi},
    {"W", G, 1.62f, hex(0x2194D6), kGemmi},
    {"Re", G, 1.51f, hex(0x267DAB), kGemmi},
    {"Os", G, 1.44f, hex(0x266696), kGemmi},
    {"Ir", G, 1.41f, hex(0x175487), kGemmi},
    {"Pt", 1.72f, 1.36f, hex(0xD0D0E0), kBondi},
    {"Au", 1.66f, 1.36f, hex(0xFFD123), kBondi},
    {"Hg", 1.55f, 1.32f, hex(0xB8B8D0), kBondi},
    {"Tl", 1.96f, 1.45f, hex(0xA6544D), kBondi},
    {"Pb", 2.02f, 1.46f, hex(0x575961), kBondi},
    {"Bi", 2.07f, 1.48f, hex(0x9E4FB5), kMantina},
    {"Po", 1.97f, 1.40f, hex(0xAB5C00), kMantina},
    {"At", 2.02f, 1.50f, hex(0x754F45), kMantina},
    {"Rn", 2.20f, 1.50f, hex(0x428296), kMantina},
    {"Fr", 3.48f, 2.60f, hex(0x420066), kMantina},
    {"Ra", 2.83f, 2.21f, hex(0x007D00), kMantina},
    {"Ac", G, 2.15f, hex(0x70ABFA), kGemmi},
    {"Th", G, 2.06f, hex(0x00BAFF), kGemmi},
    {"Pa", G, 2.00f, hex(0x00A1FF), kGemmi},
    {"U", 1.86f, 1.96f, hex(0x008FFF), kBondi},
    {"Np", G, 1.90f, hex(0x0080FF), kGemmi},
    {"Pu", G, 1.87f, hex(0x006BFF), kGemmi},
    {"Am", G, 1.80f, hex(0x545CF2), kGemmi},
    {"Cm", G, 1.69f, hex(0x785CE3), kGemmi},
    {"Bk", G, kNoCov, hex(0x8A4FE3), kGemmi},
    {"Cf", G, kNoCov, hex(0xA136D4), kGemmi},
    {"Es", G, kNoCov, hex(0xB31FD4), kGemmi},
    {"Fm", G, kNoCov, hex(0xB31FBA), kGemmi},
    {"Md", G, kNoCov, hex(0xB30DA6), kGemmi},
    {"No", G, kNoCov, hex(0xBD0D87), kGemmi},
    {"Lr", G, kNoCov, hex(0xC70066), kGemmi},
    {"Rf", F, kNoCov, hex(0xCC0059), kNoValue},
    {"Db", F, kNoCov, hex(0xD1004F), kNoValue},
    {"Sg", F, kNoCov, hex(0xD90045), kNoValue},
    {"Bh", F, kNoCov, hex(0xE00038), kNoValue},
    {"Hs", F, kNoCov, hex(0xE6002E), kNoValue},
    {"Mt", F, kNoCov, hex(0xEB0026), kNoValue},
    {"Ds", F, kNoCov, hex(kNoColor), kNoValue},
    {"Rg", F, kNoCov, hex(kNoColor), kNoValue},
    {"Cn", F, kNoCov, hex(kNoColor), kNoValue},
    {"Nh", F, kNoCov, hex(kNoColor), kNoValue},
    {"Fl", F, kNoCov, hex(kNoColor), kNoValue},
    {"Mc", F, kNoCov, hex(kNoColor), kNoValue},
    {"Lv", F, kNoCov, hex(kNoColor), kNoValue},
    {"Ts", F, kNoCov, hex(kNoColor), kNoValue},
    {"Og", F, kNoCov, hex(kNoColor), kNoValue},
};

// The table with the G entries resolved through gemmi (built on first use, so that no
// static initializer elsewhere can see it half made).
const std::array<ElementInfo, kMaxAtomicNumber + 1>& table() {
  static const std::array<ElementInfo, kMaxAtomicNumber + 1> t = [] {
    std::array<ElementInfo, kMaxAtomicNumber + 1> t{};
    for (int z = 0; z <= kMaxAtomicNumber; ++z) {
      t[z] = kRaw[z];
      if (t[z].vdw_radius_A == G) t[z].vdw_radius_A = gemmi::vdw_radius(static_cast<gemmi::El>(z));
    }
    return t;
  }();
  return t;
}

}  // namespace

const ElementInfo& element_info(int atomic_number) {
  if (atomic_number < 0 || atomic_number > kMaxAtomicNumber) return table()[0];
  return table()[atomic_number];
}

int element_from_symbol(const std::string& symbol) {
  size_t b = 0, e = symbol.size();
  while (b < e && std::isspace(static_cast<unsigned char>(symbol[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(symbol[e - 1]))) --e;
  if (e - b == 0 || e - b > 2) return 0;
  char s[3] = {0, 0, 0};
  s[0] = char(std::toupper(static_cast<unsigned char>(symbol[b])));
  if (e - b == 2) s[1] = char(std::tolower(static_cast<unsigned char>(symbol[b + 1])));
  if (s[0] == 'D' && s[1] == 0) return 1;  // deuterium
  for (int z = 1; z <= kMaxAtomicNumber; ++z) {
    const char* t = kRaw[z].symbol;
    if (t[0] == s[0] && t[1] == s[1]) return z;
  }
  return 0;
}

}  // namespace ocular
