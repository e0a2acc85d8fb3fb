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

// Linear color of the chain with this index (Structure::chains order): a 10-color
// qualitative palette, then golden-angle hues in OKLCH; no two chains share a color.
Rgb chain_color(size_t chain_index);

// Rainbow blue -> green -> red for t in [0, 1], linear RGB.
Rgb rainbow(double t);

}  // namespace ocular
