// PyMOL (Debian `pymol`, run through its python3 module) as an external peer for the
// solvent excluded surface: the area of its SES mesh at a given surface_quality, with the
// same atoms and radii, and its time (validate/areas/scripts/pymol_ses.py, embedded at build time,
// says exactly what is measured). Used by the validation report (validate/areas/surface_areas.h)
// and by bench/area_bench.
#pragma once
#include <string>
#include <vector>

#include "common/base/vec3.h"

namespace ocular::validate {

struct PymolSesResult {
  bool ok = false;
  std::string note;             // why not, when !ok
  double mesh_area_A2 = 0;      // SES mesh (surface_solvent 0)
  size_t mesh_triangles = 0;
  double mesh_time_s = 0;       // surface computation + export, inside PyMOL
  double dots_area_A2 = 0;      // get_area with dot_solvent 0 (PyMOL's van der Waals dot area)
  double dots_time_s = 0;
  int quality = 0;
  std::string version;
};

// The python interpreter that can import pymol ("" when none): /usr/bin/python3 first
// (Debian's module lives there), then python3 on PATH.
std::string pymol_python();

// `quality`: PyMOL's surface_quality (0 is its default; 1, 2 finer). Never throws for a
// missing or failing PyMOL: the result says why.
PymolSesResult pymol_ses_area(const std::vector<Vec3d>& centers, const std::vector<double>& radii,
                              const std::vector<std::string>& elements, double probe_A, int quality = 0);

}  // namespace ocular::validate
