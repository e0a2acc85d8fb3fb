// Names of the scene enums, as used in JSON and on the command line (see scene.h).
#include "common/scene/scene.h"

namespace ocular {

namespace {

struct ReprName {
  ReprType type;
  const char* name;
};
constexpr ReprName REPR_NAMES[] = {
    {ReprType::Spacefill, "spacefill"},
    {ReprType::Sas, "sas"},
    {ReprType::Sticks, "sticks"},
    {ReprType::BallAndStick, "ball-and-stick"},
    {ReprType::Gaussian, "gaussian"},
    {ReprType::Ses, "ses"},
};

struct SchemeName {
  ColorScheme scheme;
  const char* name;
};
constexpr SchemeName SCHEME_NAMES[] = {
    {ColorScheme::Element, "element"},      {ColorScheme::Chain, "chain"},
    {ColorScheme::ResidueIndex, "residue"}, {ColorScheme::BFactor, "bfactor"},
    {ColorScheme::Uniform, "uniform"},
};

}  // namespace

const char* to_string(ReprType t) {
  for (const auto& r : REPR_NAMES)
    if (r.type == t) return r.name;
  return "unknown";
}

const char* to_string(ColorScheme c) {
  for (const auto& s : SCHEME_NAMES)
    if (s.scheme == c) return s.name;
  return "unknown";
}

bool parse_repr_type(const std::string& s, ReprType* out) {
  for (const auto& r : REPR_NAMES) {
    if (s == r.name) {
      if (out) *out = r.type;
      return true;
    }
  }
  return false;
}

bool parse_color_scheme(const std::string& s, ColorScheme* out) {
  for (const auto& c : SCHEME_NAMES) {
    if (s == c.name) {
      if (out) *out = c.scheme;
      return true;
    }
  }
  return false;
}

}  // namespace ocular

namespace ocular {

namespace {
struct AoName {
  AoMethod method;
  const char* name;
};
constexpr AoName AO_NAMES[] = {{AoMethod::Ray, "ray"},
                               {AoMethod::Object, "object"},
                               {AoMethod::Screen, "screen"},
                               {AoMethod::Darkening, "darkening"},
                               {AoMethod::None, "none"}};
}  // namespace

const char* to_string(AoMethod m) {
  for (const auto& a : AO_NAMES)
    if (a.method == m) return a.name;
  return "unknown";
}

bool parse_ao_method(const std::string& s, AoMethod* out) {
  for (const auto& a : AO_NAMES)
    if (s == a.name) {
      if (out) *out = a.method;
      return true;
    }
  return false;
}

}  // namespace ocular
