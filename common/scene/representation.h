// Representations turn structures into primitives (common/scene/geometry.h): the one place
// where spacefill, SAS, sticks and ball-and-stick are defined, for both backends.
#pragma once
#include <string>
#include <vector>

#include "common/scene/geometry.h"
#include "common/scene/scene.h"

namespace ocular {

struct GeometryStats {
  size_t atoms_selected = 0;
  size_t bonds = 0;              // bonds detected (0 when no representation needed them)
  bool bonds_computed = false;
  std::vector<std::string> warnings;  // e.g. a representation that selects no atom
};

// Loads every structure the scene names that is not loaded yet (InputError on failure).
void load_scene_structures(Scene& scene);

// Builds the primitives of all representations. Bonds are detected only when a
// representation needs them. atom_id = atom index + the atom counts of the structures
// before it in Scene::structures. Throws InputError for a bad selection or parameter.
SceneGeometry build_geometry(const Scene& scene, GeometryStats* stats = nullptr);

// The van der Waals radius (A) of every atom of `s` under the representation's radius set
// (Representation::radii; a radius file path as it stands), before radius_scale.
// `fallback` (optional) gets 1 where the element radius stood in. InputError for an
// unreadable or malformed radius file.
std::vector<double> representation_radii_A(const Representation& rep, const Structure& s,
                                           std::vector<uint8_t>* fallback = nullptr);

// Global atom id offset of each structure (size structures + 1).
std::vector<int32_t> atom_id_offsets(const Scene& scene);

}  // namespace ocular
