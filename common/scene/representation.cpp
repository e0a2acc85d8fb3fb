#include "common/scene/representation.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/chem/bonds.h"
#include "common/chem/protor_radii.h"
#include "common/scene/color_scheme.h"
#include "common/scene/value_checks.h"
#include "common/base/error.h"
#include "common/chem/selection.h"
#include "common/chem/structure_io.h"

namespace ocular {

namespace {


void check_positive(double v, const char* what, size_t repr_index) {
  if (!(v > 0) || !std::isfinite(v))
    throw InputError("representation " + std::to_string(repr_index) + ": " + what + " must be positive and finite");
}

void add_sticks(const Structure& s, const std::vector<Bond>& bonds, const std::vector<uint8_t>& mask,
                const std::vector<Rgb>& colors, double radius, int32_t id_offset, SceneGeometry* g,
                std::vector<uint8_t>* bonded) {
  for (const Bond& b : bonds) {
    uint32_t i = b[0], j = b[1];
    if (!mask[i] || !mask[j]) continue;
    const Vec3d& a = s.position[i];
    const Vec3d& c = s.position[j];
    Vec3d mid = (a + c) * 0.5;
    // Two open half cylinders, each in its atom's color; the joints are closed by spheres.
    g->cylinders.push_back({a, mid, radius, colors[i], id_offset + int32_t(i), false, false});
    g->cylinders.push_back({mid, c, radius, colors[j], id_offset + int32_t(j), false, false});
    (*bonded)[i] = (*bonded)[j] = 1;
  }
}

}  // namespace

std::vector<double> representation_radii_A(const Representation& rep, const Structure& s,
                                           std::vector<uint8_t>* fallback) {
  if (rep.radii == "element") {
    if (fallback) *fallback = std::vector<uint8_t>(s.atom_count(), 0);
    return std::vector<double>(s.vdw_radius_A.begin(), s.vdw_radius_A.end());
  }
  AtomRadii a;
  if (rep.radii == "protor") {
    a = assign_protor_radii(s);
  } else if (rep.radii == "bondi") {
    a = assign_element_radii(s);
  } else {
    a = assign_table_radii(s, load_radii_table(rep.radii));
  }
  if (fallback) *fallback = std::move(a.from_fallback);
  return std::move(a.radius_A);
}

std::vector<int32_t> atom_id_offsets(const Scene& scene) {
  std::vector<int32_t> off(scene.structures.size() + 1, 0);
  for (size_t k = 0; k < scene.structures.size(); ++k) {
    size_t n = scene.structures[k].data ? scene.structures[k].data->atom_count() : 0;
    off[k + 1] = off[k] + int32_t(n);
  }
  return off;
}

void load_scene_structures(Scene& scene) {
  for (StructureSource& src : scene.structures) {
    if (src.data) continue;
    LoadOptions opt;
    opt.model = src.model;
    src.data = std::make_shared<const Structure>(load_structure(src.path, opt));
  }
}

SceneGeometry build_geometry(const Scene& scene, GeometryStats* stats) {
  GeometryStats local;
  GeometryStats& st = stats ? *stats : local;
  SceneGeometry g;
  const std::vector<int32_t> offsets = atom_id_offsets(scene);
  std::vector<std::unique_ptr<std::vector<Bond>>> bond_cache(scene.structures.size());

  for (size_t r = 0; r < scene.representations.size(); ++r) {
    const Representation& rep = scene.representations[r];
    if (rep.structure < 0 || size_t(rep.structure) >= scene.structures.size())
      throw InputError("representation " + std::to_string(r) + ": structure index " + std::to_string(rep.structure) +
                       " does not exist");
    const StructureSource& src = scene.structures[size_t(rep.structure)];
    if (!src.data) throw InputError("representation " + std::to_string(r) + ": structure not loaded: " + src.path);
    const Structure& s = *src.data;
    if (!s.has_coordinates)
      throw InputError(src.path + ": a topology without coordinates (PSF): give a trajectory after it "
                                  "(ocular render TOPOLOGY TRAJECTORY)");
    const std::vector<uint8_t> mask = evaluate_selection(s, rep.selection);
    size_t selected = size_t(std::count(mask.begin(), mask.end(), uint8_t(1)));
    st.atoms_selected += selected;
    if (selected == 0) {
      st.warnings.push_back("representation " + std::to_string(r) + " (" + to_string(rep.type) + "): selection \"" +
                            rep.selection + "\" matches no atom");
      continue;
    }
    const std::vector<Rgb> colors = atom_colors(s, mask, rep.color);
    const std::vector<double> vdw = representation_radii_A(rep, s);
    const int32_t id0 = offsets[size_t(rep.structure)];

    switch (rep.type) {
      case ReprType::Spacefill:
      case ReprType::Sas: {
        check_positive(rep.radius_scale, "radius_scale", r);
        double probe = 0;
        if (rep.type == ReprType::Sas) {
          check_probe_radius_A(rep.probe_radius_A, "representation " + std::to_string(r) + ": probe_radius_A");
          probe = rep.probe_radius_A;
        }
        for (size_t i = 0; i < s.atom_count(); ++i)
          if (mask[i]) g.spheres.push_back({s.position[i], rep.radius_scale * vdw[i] + probe, colors[i],
                                            id0 + int32_t(i)});
        break;
      }
      case ReprType::Sticks:
      case ReprType::BallAndStick: {
        check_positive(rep.stick_radius_A, "stick_radius_A", r);
        auto& bonds = bond_cache[size_t(rep.structure)];
        if (!bonds) {
          bonds = std::make_unique<std::vector<Bond>>(detect_bonds(s));
          st.bonds += bonds->size();
          st.bonds_computed = true;
        }
        std::vector<uint8_t> bonded(s.atom_count(), 0);
        add_sticks(s, *bonds, mask, colors, rep.stick_radius_A, id0, &g, &bonded);
        if (rep.type == ReprType::Sticks) {
          // Joint spheres close the open cylinder ends; unbonded atoms (ions, waters)
          // get a sphere twice the stick radius so they stay visible.
          for (size_t i = 0; i < s.atom_count(); ++i)
            if (mask[i])
              g.spheres.push_back({s.position[i], bonded[i] ? rep.stick_radius_A : 2.0 * rep.stick_radius_A, colors[i],
                                   id0 + int32_t(i)});
        } else {
          check_positive(rep.ball_scale, "ball_scale", r);
          for (size_t i = 0; i < s.atom_count(); ++i)
            if (mask[i]) {
              // A ball never thinner than the stick, so it always closes the stick ends.
              double radius = std::max(rep.ball_scale * vdw[i], rep.stick_radius_A);
              g.spheres.push_back({s.position[i], radius, colors[i], id0 + int32_t(i)});
            }
        }
        break;
      }
      case ReprType::Gaussian: {
        check_positive(rep.radius_scale, "radius_scale", r);
        check_positive(rep.grid_spacing_A, "grid_spacing_A", r);
        check_positive(rep.cutoff_sigmas, "cutoff_sigmas", r);
        if (!std::isfinite(rep.isovalue))
          throw InputError("representation " + std::to_string(r) + ": isovalue must be a finite number");
        if (!(rep.isovalue > 0)) {
          st.warnings.push_back("representation " + std::to_string(r) + " (gaussian): isovalue " +
                                std::to_string(rep.isovalue) + " <= 0: the surface is empty (D > 0 everywhere)");
          break;
        }
        GaussianSurfacePrim surf;
        surf.isovalue = rep.isovalue;
        surf.grid_spacing_A = rep.grid_spacing_A;
        surf.cutoff_sigmas = rep.cutoff_sigmas;
        for (size_t i = 0; i < s.atom_count(); ++i)
          if (mask[i]) surf.atoms.push_back({s.position[i], rep.radius_scale * vdw[i], colors[i], id0 + int32_t(i)});
        g.gaussian_surfaces.push_back(std::move(surf));
        break;
      }
      case ReprType::Ses: {
        check_positive(rep.radius_scale, "radius_scale", r);
        check_probe_radius_A(rep.probe_radius_A, "representation " + std::to_string(r) + ": probe_radius_A");
        SesSurfacePrim surf;
        surf.probe_A = rep.probe_radius_A;
        for (size_t i = 0; i < s.atom_count(); ++i)
          if (mask[i]) surf.atoms.push_back({s.position[i], rep.radius_scale * vdw[i], colors[i], id0 + int32_t(i)});
        if (!surf.atoms.empty()) g.ses_surfaces.push_back(std::move(surf));
        break;
      }
    }
  }
  return g;
}

}  // namespace ocular
