#include "common/chem/element_data.h"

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
constexpr const char* kFallback = "fallback 2.0 A (no Bondi or Mantina value)";
constexpr const char* kUnknown = "fallback 2.0 A (unknown element)";
constexpr float F = kFallbackVdwRadiusA;
// Covalent radius where Cordero 2008 gives none (Z > 96, unknown atoms).
constexpr float kNoCov = 1.50f;
// Color of elements past meitnerium (109) and of unknown atoms: Jmol's catch-all pink.
constexpr unsigned kNoColor = 0xFF1493;

// Van der Waals radii:
//  B = Bondi 1964, Table I (nonmetals, incl. H 1.20) and his metal values (Li, Na, K,
//      Mg, Ni, Cu, Zn, Ga, Pd, Ag, Cd, In, Sn, Pt, Au, Hg, Tl, Pb, U). Pt is quoted as
//      1.72 in the 1964 tables (1.75 in some later compilations); Cd 1.58 and Hg 1.55
//      are the 1964 values (Bondi's 1966 note revised them to 1.62 and 1.70).
//  M = Mantina et al. 2009, Table 12, for the main-group elements Bondi lacks (Be, B,
//      Al, Ca, Ge, Rb, Sr, Sb, Cs, Ba, Bi, Po, At, Rn, Fr, Ra); Mantina's other entries
//      repeat Bondi's (except H 1.10 and Li 1.81, Br 1.83, where Bondi's are kept).
//  F = 2.0 A fallback for elements neither covers.
// Covalent radii: Cordero et al. 2008 (C sp3 0.76; Mn, Fe, Co low spin).
// Colors: Jmol CPK palette (sRGB hex).
const ElementInfo kTable[kMaxAtomicNumber + 1] = {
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
    {"Sc", F, 1.70f, hex(0xE6E6E6), kFallback},
    {"Ti", F, 1.60f, hex(0xBFC2C7), kFallback},
    {"V", F, 1.53f, hex(0xA6A6AB), kFallback},
    {"Cr", F, 1.39f, hex(0x8A99C7), kFallback},
    {"Mn", F, 1.39f, hex(0x9C7AC7), kFallback},
    {"Fe", F, 1.32f, hex(0xE06633), kFallback},
    {"Co", F, 1.26f, hex(0xF090A0), kFallback},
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
    {"Y", F, 1.90f, hex(0x94FFFF), kFallback},
    {"Zr", F, 1.75f, hex(0x94E0E0), kFallback},
    {"Nb", F, 1.64f, hex(0x73C2C9), kFallback},
    {"Mo", F, 1.54f, hex(0x54B5B5), kFallback},
    {"Tc", F, 1.47f, hex(0x3B9E9E), kFallback},
    {"Ru", F, 1.46f, hex(0x248F8F), kFallback},
    {"Rh", F, 1.42f, hex(0x0A7D8C), kFallback},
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
    {"La", F, 2.07f, hex(0x70D4FF), kFallback},
    {"Ce", F, 2.04f, hex(0xFFFFC7), kFallback},
    {"Pr", F, 2.03f, hex(0xD9FFC7), kFallback},
    {"Nd", F, 2.01f, hex(0xC7FFC7), kFallback},
    {"Pm", F, 1.99f, hex(0xA3FFC7), kFallback},
    {"Sm", F, 1.98f, hex(0x8FFFC7), kFallback},
    {"Eu", F, 1.98f, hex(0x61FFC7), kFallback},
    {"Gd", F, 1.96f, hex(0x45FFC7), kFallback},
    {"Tb", F, 1.94f, hex(0x30FFC7), kFallback},
    {"Dy", F, 1.92f, hex(0x1FFFC7), kFallback},
    {"Ho", F, 1.92f, hex(0x00FF9C), kFallback},
    {"Er", F, 1.89f, hex(0x00E675), kFallback},
    {"Tm", F, 1.90f, hex(0x00D452), kFallback},
    {"Yb", F, 1.87f, hex(0x00BF38), kFallback},
    {"Lu", F, 1.87f, hex(0x00AB24), kFallback},
    {"Hf", F, 1.75f, hex(0x4DC2FF), kFallback},
    {"Ta", F, 1.70f, hex(0x4DA6FF), kFallback},
    {"W", F, 1.62f, hex(0x2194D6), kFallback},
    {"Re", F, 1.51f, hex(0x267DAB), kFallback},
    {"Os", F, 1.44f, hex(0x266696), kFallback},
    {"Ir", F, 1.41f, hex(0x175487), kFallback},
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
    {"Ac", F, 2.15f, hex(0x70ABFA), kFallback},
    {"Th", F, 2.06f, hex(0x00BAFF), kFallback},
    {"Pa", F, 2.00f, hex(0x00A1FF), kFallback},
    {"U", 1.86f, 1.96f, hex(0x008FFF), kBondi},
    {"Np", F, 1.90f, hex(0x0080FF), kFallback},
    {"Pu", F, 1.87f, hex(0x006BFF), kFallback},
    {"Am", F, 1.80f, hex(0x545CF2), kFallback},
    {"Cm", F, 1.69f, hex(0x785CE3), kFallback},
    {"Bk", F, kNoCov, hex(0x8A4FE3), kFallback},
    {"Cf", F, kNoCov, hex(0xA136D4), kFallback},
    {"Es", F, kNoCov, hex(0xB31FD4), kFallback},
    {"Fm", F, kNoCov, hex(0xB31FBA), kFallback},
    {"Md", F, kNoCov, hex(0xB30DA6), kFallback},
    {"No", F, kNoCov, hex(0xBD0D87), kFallback},
    {"Lr", F, kNoCov, hex(0xC70066), kFallback},
    {"Rf", F, kNoCov, hex(0xCC0059), kFallback},
    {"Db", F, kNoCov, hex(0xD1004F), kFallback},
    {"Sg", F, kNoCov, hex(0xD90045), kFallback},
    {"Bh", F, kNoCov, hex(0xE00038), kFallback},
    {"Hs", F, kNoCov, hex(0xE6002E), kFallback},
    {"Mt", F, kNoCov, hex(0xEB0026), kFallback},
    {"Ds", F, kNoCov, hex(kNoColor), kFallback},
    {"Rg", F, kNoCov, hex(kNoColor), kFallback},
    {"Cn", F, kNoCov, hex(kNoColor), kFallback},
    {"Nh", F, kNoCov, hex(kNoColor), kFallback},
    {"Fl", F, kNoCov, hex(kNoColor), kFallback},
    {"Mc", F, kNoCov, hex(kNoColor), kFallback},
    {"Lv", F, kNoCov, hex(kNoColor), kFallback},
    {"Ts", F, kNoCov, hex(kNoColor), kFallback},
    {"Og", F, kNoCov, hex(kNoColor), kFallback},
};

}  // namespace

const ElementInfo& element_info(int atomic_number) {
  if (atomic_number < 0 || atomic_number > kMaxAtomicNumber) return kTable[0];
  return kTable[atomic_number];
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
    const char* t = kTable[z].symbol;
    if (t[0] == s[0] && t[1] == s[1]) return z;
  }
  return 0;
}

}  // namespace ocular
