// FreeSASA (Debian `freesasa`, Lee–Richards) as the external peer of the exact union-of-
// spheres area: the atoms are written to a PDB file with their radii in the occupancy
// column (two decimals) and read back with --radius-from-occupancy. FreeSASA 2.1.2 refuses
// a probe of exactly 0: the van der Waals surface runs with 1e-6 A (its "probe_A").
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/base/vec3.h"

namespace ocular::validate {

// {"name": "freesasa", "method": "lee-richards", "slices", "area_A2", "probe_A", "time_s"},
// or null with `note` saying why (not installed, failed, unreadable output).
// `radii_rounded_A`: the radii as FreeSASA will read them (0.01 A).
nlohmann::json freesasa_area(const std::vector<Vec3d>& centers, const std::vector<double>& radii_rounded_A,
                             const std::vector<std::string>& elements, double probe_A, int slices, std::string* note);

}  // namespace ocular::validate
