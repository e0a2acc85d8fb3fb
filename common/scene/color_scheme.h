// Per-atom colors for a representation's color scheme.
#pragma once
#include <cstdint>
#include <vector>

#include "common/base/color.h"
#include "common/scene/scene.h"
#include "common/chem/structure.h"

namespace ocular {

// Linear colors for every atom of `s` (atoms not in `mask` get a color too, but ranges
// such as the residue rainbow and the B-factor span are taken over the masked atoms).
std::vector<Rgb> atom_colors(const Structure& s, const std::vector<uint8_t>& mask, const ColorSpec& spec);

// Rainbow blue -> green -> red for t in [0, 1], linear RGB.
Rgb rainbow(double t);

}  // namespace ocular
