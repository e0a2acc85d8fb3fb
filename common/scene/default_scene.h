// The scenes `ocular render` uses without a scene file.
#pragma once
#include <string>

#include "common/scene/scene.h"

namespace ocular {

// Crambin (1CRN, embedded in the binary), spacefill colored by element, with AO.
Scene default_scene();

// A structure file rendered with the default settings (auto-framed, AO) and the given
// representation, colored by element.
Scene scene_for_structure(const std::string& path, ReprType repr);

}  // namespace ocular
