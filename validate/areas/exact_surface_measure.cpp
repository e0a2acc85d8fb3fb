#include "validate/areas/surface_measure.h"

#include <cmath>

#include "common/base/error.h"
#include "common/base/timer.h"
#include "common/chem/element_data.h"
#include "common/chem/selection.h"
#include "common/scene/representation.h"
#include "cpu_ref/exact/sphere_union_area.h"
#include "validate/areas/freesasa_peer.h"
#include "validate/areas/pymol_peer.h"

// The exact half of the surface measures (no OpenVDB, no rt): what `ocular area` needs
// for vdw, sas and ses, kept apart so that its module loads none of the grid libraries.
namespace ocular::validate {

namespace {

// vdw and sas: the exact area of the spheres radius + probe; with FreeSASA the same atoms
// with the radii it reads (0.01 A).
void measure_sphere_union(const Structure& s, const MeasureOptions& opt, SurfaceMeasure* m) {
  std::vector<Vec3d> c;
  std::vector<double> r, r_rounded, r_rounded_expanded;
  std::vector<std::string> el;
  for (size_t k = 0; k < m->atoms.size(); ++k) {
    const uint32_t i = m->atoms[k];
    c.push_back(s.position[i]);
    r.push_back(m->radii_A[k] + m->probe_A);
    const double rounded = std::round(m->radii_A[k] * 100) / 100;
    r_rounded.push_back(rounded);
    r_rounded_expanded.push_back(rounded + m->probe_A);
    el.push_back(element_info(s.element[i]).symbol);
  }
  const Clock::time_point t0 = Clock::now();
  SphereUnionArea exact = sphere_union_area(c, r);
  m->exact_s = seconds_since(t0);
  m->exact_A2 = exact.total_A2;
  if (opt.per_atom) m->per_atom_A2 = std::move(exact.per_sphere_A2);
  if (opt.rounded_radii_area || opt.freesasa) m->exact_rounded_A2 = sphere_union_area(c, r_rounded_expanded).total_A2;
  if (!opt.freesasa || c.empty()) {
    m->peer_note = c.empty() ? "no atoms" : "not asked for";
    return;
  }
  m->peer = freesasa_area(c, r_rounded, el, m->probe_A, opt.freesasa_slices, &m->peer_note);
  if (!m->peer.is_null() && *m->exact_rounded_A2 > 0)
    m->peer["rel_diff"] = (m->peer["area_A2"].get<double>() - *m->exact_rounded_A2) / *m->exact_rounded_A2;
}

// ses: exact area and volume, PyMOL's mesh.
void measure_ses(const Structure& s, const MeasureOptions& opt, SurfaceMeasure* m) {
  std::vector<Vec3d> c;
  std::vector<std::string> el;
  for (uint32_t i : m->atoms) {
    c.push_back(s.position[i]);
    el.push_back(element_info(s.element[i]).symbol);
  }
  const Clock::time_point t0 = Clock::now();
  m->ses = ses_area(c, m->radii_A, m->probe_A);
  m->exact_s = seconds_since(t0);
  m->exact_A2 = m->ses.total_A2;
  if (opt.per_atom) m->per_atom_A2 = std::move(m->ses.per_atom_A2);
  m->ses.per_atom_A2.clear();
  if (!opt.pymol) {
    m->peer_note = "not asked for";
    return;
  }
  const PymolSesResult pm = pymol_ses_area(c, m->radii_A, el, m->probe_A, 0);
  if (!pm.ok) {
    m->peer_note = pm.note;
    return;
  }
  m->peer = {{"name", "pymol"}, {"method", "SES mesh (surface_solvent 0, surface_quality 0)"},
             {"version", pm.version}, {"area_A2", pm.mesh_area_A2}, {"triangles", pm.mesh_triangles},
             {"time_s", pm.mesh_time_s}, {"dots_vdw_area_A2", pm.dots_area_A2}};
  if (m->exact_A2 > 0) m->peer["rel_diff"] = (pm.mesh_area_A2 - m->exact_A2) / m->exact_A2;
}

}  // namespace

const char* to_string(SurfaceKind k) {
  switch (k) {
    case SurfaceKind::Vdw: return "vdw";
    case SurfaceKind::Sas: return "sas";
    case SurfaceKind::Ses: return "ses";
    default: return "gaussian";
  }
}

std::optional<SurfaceKind> surface_of(ReprType t) {
  switch (t) {
    case ReprType::Spacefill: return SurfaceKind::Vdw;
    case ReprType::Sas: return SurfaceKind::Sas;
    case ReprType::Ses: return SurfaceKind::Ses;
    case ReprType::Gaussian: return SurfaceKind::Gaussian;
    default: return std::nullopt;
  }
}

SurfaceMeasure measure_exact_surface(const Scene& scene, size_t representation, const MeasureOptions& opt) {
  const Representation& rep = scene.representations.at(representation);
  const std::optional<SurfaceKind> kind = surface_of(rep.type);
  if (!kind) throw InputError(std::string("surface areas: a ") + to_string(rep.type) + " representation "
                                                                                       "defines no surface");
  const StructureSource& src = scene.structures.at(size_t(rep.structure));
  if (!src.data) throw InputError("surface areas: structure not loaded: " + src.path);
  const Structure& s = *src.data;
  if (!s.has_coordinates)
    throw InputError(src.path + ": a topology without coordinates (PSF): give a trajectory after it "
                                "(ocular area TOPOLOGY TRAJECTORY)");

  SurfaceMeasure m;
  m.surface = *kind;
  m.structure_atoms = s.atom_count();
  m.probe_A = *kind == SurfaceKind::Sas || *kind == SurfaceKind::Ses ? rep.probe_radius_A : 0.0;
  const std::vector<uint8_t> mask = evaluate_selection(s, rep.selection);
  std::vector<uint8_t> fallback;
  const std::vector<double> vdw = representation_radii_A(rep, s, &fallback);
  for (size_t i = 0; i < s.atom_count(); ++i) {
    if (!mask[i]) continue;
    m.atoms.push_back(uint32_t(i));
    m.radii_A.push_back(rep.radius_scale * vdw[i]);
    m.fallback_radii += fallback[i];
  }
  switch (*kind) {
    case SurfaceKind::Vdw:
    case SurfaceKind::Sas: measure_sphere_union(s, opt, &m); break;
    case SurfaceKind::Ses: measure_ses(s, opt, &m); break;
    case SurfaceKind::Gaussian: break;  // no exact area: measure_surface meshes it
  }
  return m;
}

}  // namespace ocular::validate
