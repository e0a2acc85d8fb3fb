// The Python module `ocular` (pybind11): load a structure (or take an MD frame's
// coordinates from numpy), render it with either backend into numpy arrays, and measure
// its exact surface areas, from a notebook or an MDAnalysis/mdtraj script. The same
// libraries as the command line; docs/python.md.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "common/base/color.h"
#include "common/base/error.h"
#include "common/chem/element_data.h"
#include "common/chem/selection.h"
#include "common/chem/structure_io.h"
#include "common/render/frame.h"
#include "common/render/frame_memory.h"
#include "common/render/framing.h"
#include "common/render/image_io.h"
#include "common/scene/representation.h"
#include "common/scene/scene_json.h"
#include "cpu_ref/ref_backend.h"
#include "validate/areas/surface_measure.h"
#if OCULAR_WITH_RT
#include "gpu/rt_backend.h"
#endif

namespace py = pybind11;

namespace ocular::python {
namespace {

using StructurePtr = std::shared_ptr<Structure>;  // pybind11 holders are non-const

StructurePtr load(const std::string& path, int model) {
  LoadOptions opt;
  opt.model = model;
  return std::make_shared<Structure>(load_structure(path, opt));
}

// A copy of `s` with other coordinates (an MD frame of the same atoms), N x 3 in A.
StructurePtr with_positions(const StructurePtr& s, py::array_t<double, py::array::c_style | py::array::forcecast> xyz) {
  if (xyz.ndim() != 2 || xyz.shape(1) != 3 || size_t(xyz.shape(0)) != s->atom_count())
    throw InputError("with_positions: expected an array of shape (" + std::to_string(s->atom_count()) +
                     ", 3) in Angstrom, got " + std::to_string(xyz.ndim()) + " dimensions");
  auto copy = std::make_shared<Structure>(*s);
  auto r = xyz.unchecked<2>();
  for (size_t i = 0; i < copy->atom_count(); ++i) {
    const Vec3d p{r(py::ssize_t(i), 0), r(py::ssize_t(i), 1), r(py::ssize_t(i), 2)};
    if (!is_finite(p) || std::fabs(p.x) > 1e7 || std::fabs(p.y) > 1e7 || std::fabs(p.z) > 1e7)
      throw InputError("with_positions: atom " + std::to_string(i) + " has a non-finite or absurd coordinate");
    copy->position[i] = p;
  }
  return copy;
}

template <typename T>
py::array_t<T> array(const std::vector<T>& v, std::vector<py::ssize_t> shape) {
  py::array_t<T> a(shape);
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::array_t<double> positions(const Structure& s) {
  py::array_t<double> a({py::ssize_t(s.atom_count()), py::ssize_t(3)});
  auto w = a.mutable_unchecked<2>();
  for (size_t i = 0; i < s.atom_count(); ++i) {
    w(py::ssize_t(i), 0) = s.position[i].x;
    w(py::ssize_t(i), 1) = s.position[i].y;
    w(py::ssize_t(i), 2) = s.position[i].z;
  }
  return a;
}

py::array_t<bool> select_atoms(const Structure& s, const std::string& expr) {
  const std::vector<uint8_t> m = evaluate_selection(s, expr);
  py::array_t<bool> a(py::ssize_t(m.size()));
  for (size_t i = 0; i < m.size(); ++i) a.mutable_data()[i] = m[i] != 0;
  return a;
}

// A scene of one loaded structure and the representation `r`.
Scene one_structure_scene(const StructurePtr& s, const Representation& r) {
  Scene scene;
  StructureSource src;
  src.path = s->source;
  src.data = s;
  scene.structures.push_back(src);
  scene.representations.push_back(r);
  return scene;
}

// The scene for one structure and one representation, as `ocular render FILE` makes it.
Scene structure_scene(const StructurePtr& s, const std::string& repr, const std::string& selection,
                      const std::string& color) {
  Representation r;
  if (!parse_repr_type(repr, &r.type))
    throw InputError("repr '" + repr + "': expected spacefill, sas, sticks, ball-and-stick, gaussian or ses");
  check_selection_syntax(selection);
  r.selection = selection;
  if (color != "uniform" && parse_color_scheme(color, &r.color.scheme)) {
  } else {
    r.color.scheme = ColorScheme::Uniform;
    r.color.uniform = parse_color(color, "color");
  }
  return one_structure_scene(s, r);
}

// A rendered Frame, its planes as numpy arrays (rows from the top).
struct PyFrame {
  Frame f;
};

py::object plane(const PyFrame& pf, const std::vector<float>& v, int channels) {
  if (v.empty()) return py::none();
  std::vector<py::ssize_t> shape{pf.f.height, pf.f.width};
  if (channels > 1) shape.push_back(channels);
  return array(v, shape);
}

PyFrame render(py::object source, const std::string& backend, py::object size, int spp, uint64_t seed,
               const std::string& repr, const std::string& selection, const std::string& color,
               const std::string& ao, const std::string& background) {
  Scene scene;
  if (py::isinstance<py::str>(source)) {
    const std::string path = source.cast<std::string>();
    if (path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0) {
      scene = load_scene_file(path);
      load_scene_structures(scene);
    } else {
      scene = structure_scene(load(path, 1), repr, selection, color);
    }
  } else {
    scene = structure_scene(source.cast<StructurePtr>(), repr, selection, color);
  }
  if (!size.is_none()) {
    const auto wh = size.cast<std::pair<int, int>>();
    if (wh.first < 1 || wh.second < 1 || wh.first > 16384 || wh.second > 16384)
      throw InputError("size: width and height must be in 1..16384");
    scene.image.width = wh.first, scene.image.height = wh.second;
  }
  if (spp < 1) throw InputError("spp must be at least 1");
  scene.render.spp = spp;
  scene.render.seed = seed;
  if (!background.empty()) {
    if (background == "transparent")
      set_transparent_background(&scene.image);
    else
      scene.image.background = parse_color(background, "background");
  }
  const bool rt = backend == "rt";
  if (!rt && backend != "ref") throw InputError("backend '" + backend + "': expected ref or rt");
  if (!ao.empty() && !parse_ao_method(ao, &scene.ao.method))
    throw InputError("ao '" + ao + "': expected ray, object, screen, darkening or none");
  check_frame_memory(scene.image.width, scene.image.height, "render");
  PyFrame out;
  {
    py::gil_scoped_release unlocked;
    const SceneGeometry geometry = build_geometry(scene);
    if (geometry.empty()) throw InputError("nothing to render: the selection matches no atom");
    const Camera camera = make_camera(scene, geometry);
    if (rt) {
#if OCULAR_WITH_RT
      rt::Backend b;
      Scene settings = scene;
      settings.ao.method = rt::realtime_ao_method(scene.ao.method);
      out.f = b.render(geometry, camera, settings, scene.render);
#else
      throw DeviceError("backend rt: built without the real-time backend");
#endif
    } else {
      if (scene.ao.method != AoMethod::Ray && scene.ao.method != AoMethod::None)
        throw InputError("ao '" + ao + "' is a real-time approximation: use backend='rt'");
      ref::Backend b;
      out.f = b.render(geometry, camera, scene, scene.render);
    }
    for (auto [m, p] : {std::pair{camera.world_to_camera_exr(), &out.f.world_to_camera},
                        std::pair{camera.world_to_ndc_exr(), &out.f.world_to_ndc}})
      p->assign(m.begin(), m.end());
  }
  return out;
}

py::dict area(py::object source, const std::string& surface, double probe_A, const std::string& radii,
              const std::string& selection, bool per_atom) {
  StructurePtr s = py::isinstance<py::str>(source) ? load(source.cast<std::string>(), 1) : source.cast<StructurePtr>();
  Representation r;
  if (surface == "vdw") r.type = ReprType::Spacefill, probe_A = 0;
  else if (surface == "sas") r.type = ReprType::Sas;
  else if (surface == "ses") r.type = ReprType::Ses;
  else throw InputError("surface '" + surface + "': expected vdw, sas or ses");
  if (!(probe_A >= 0 && probe_A <= 100)) throw InputError("probe_A must be in [0, 100] A");
  check_selection_syntax(selection);
  r.selection = selection;
  r.radii = radii;
  r.probe_radius_A = probe_A;
  const Scene scene = one_structure_scene(s, r);
  validate::MeasureOptions opt;
  opt.per_atom = per_atom;
  validate::SurfaceMeasure m;
  {
    py::gil_scoped_release unlocked;
    m = validate::measure_surface(scene, 0, opt);
  }
  if (!std::isfinite(m.exact_A2)) throw std::runtime_error("area: the computed area is not finite");
  py::dict d;
  d["surface"] = surface;
  d["probe_A"] = probe_A;
  d["total_area_A2"] = m.exact_A2;
  d["volume_A3"] = surface == "ses" ? py::object(py::float_(m.ses.volume_A3)) : py::object(py::none());
  d["atoms"] = array(m.atoms, {py::ssize_t(m.atoms.size())});
  d["fallback_radii"] = m.fallback_radii;
  if (per_atom) d["per_atom_A2"] = array(m.per_atom_A2, {py::ssize_t(m.per_atom_A2.size())});
  return d;
}

}  // namespace
}  // namespace ocular::python

PYBIND11_MODULE(ocular, m) {
  using namespace ocular;
  using namespace ocular::python;
  m.doc() = "Ocular: molecular rendering with a ground-truth reference (docs/python.md)";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<DeviceError>(m, "DeviceError", PyExc_RuntimeError);

  py::class_<Structure, StructurePtr>(m, "Structure", "One model of a structure file (read-only arrays are copies)")
      .def_property_readonly("source", [](const Structure& s) { return s.source; })
      .def("__len__", [](const Structure& s) { return s.atom_count(); })
      .def_property_readonly("positions", &positions, "atom coordinates, (N, 3) float64, Angstrom")
      .def_property_readonly("elements", [](const Structure& s) { return array(s.element, {py::ssize_t(s.element.size())}); },
                             "atomic numbers, (N,) uint8")
      .def_property_readonly("b_factors", [](const Structure& s) { return array(s.b_factor, {py::ssize_t(s.b_factor.size())}); })
      .def_property_readonly("atom_names", [](const Structure& s) { return s.atom_name; })
      .def_property_readonly("residue_names",
                             [](const Structure& s) {
                               std::vector<std::string> v;
                               for (uint32_t r : s.residue) v.push_back(s.residues[r].name);
                               return v;
                             })
      .def_property_readonly("residue_ids",
                             [](const Structure& s) {
                               std::vector<int32_t> v;
                               for (uint32_t r : s.residue) v.push_back(s.residues[r].seq_num);
                               return array(v, {py::ssize_t(v.size())});
                             })
      .def_property_readonly("chain_ids",
                             [](const Structure& s) {
                               std::vector<std::string> v;
                               for (uint32_t r : s.residue) v.push_back(s.chains[size_t(s.residues[r].chain)].name);
                               return v;
                             })
      .def("select", &select_atoms, py::arg("selection"), "boolean mask of the atoms (docs/selection-language.md)")
      .def("with_positions", &with_positions, py::arg("positions"),
           "a copy with other coordinates for the same atoms (an MD frame), (N, 3) Angstrom");

  m.def("load_structure", &load, py::arg("path"), py::arg("model") = 1, "read a PDB/mmCIF file (optionally gzipped)");

  py::class_<PyFrame>(m, "Frame", "A render: the EXR planes as numpy arrays, rows from the top")
      .def_property_readonly("width", [](const PyFrame& f) { return f.f.width; })
      .def_property_readonly("height", [](const PyFrame& f) { return f.f.height; })
      .def_property_readonly("rgba", [](const PyFrame& f) { return plane(f, f.f.rgba, 4); },
                             "linear RGB composited over the background, A = coverage; (H, W, 4) float32")
      .def_property_readonly("z", [](const PyFrame& f) { return plane(f, f.f.z, 1); }, "distance from the eye, A; inf = background")
      .def_property_readonly("normal", [](const PyFrame& f) { return plane(f, f.f.normal, 3); })
      .def_property_readonly("ao", [](const PyFrame& f) { return plane(f, f.f.ao, 1); })
      .def_property_readonly("ao_stderr", [](const PyFrame& f) { return plane(f, f.f.ao_stderr, 1); })
      .def_property_readonly("albedo", [](const PyFrame& f) { return plane(f, f.f.albedo, 3); })
      .def_property_readonly("atom_id",
                             [](const PyFrame& f) -> py::object {
                               if (f.f.atom_id.empty()) return py::none();
                               return array(f.f.atom_id, {f.f.height, f.f.width});
                             })
      .def_property_readonly("metadata", [](const PyFrame& f) { return f.f.metadata; })
      .def(
          "save",
          [](const PyFrame& f, const std::string& exr_path) {
            std::string png = exr_path;
            const size_t dot = png.find_last_of('.');
            png = (dot == std::string::npos ? png : png.substr(0, dot)) + ".png";
            FrameOutput(exr_path, png).write(f.f);
          },
          py::arg("exr_path"), "write OUT.exr and the PNG beside it, as `ocular render` does");

  m.def("render", &render, py::arg("source"), py::arg("backend") = "ref", py::arg("size") = py::none(),
        py::arg("spp") = 16, py::arg("seed") = 0, py::arg("repr") = "spacefill", py::arg("selection") = "not water",
        py::arg("color") = "element", py::arg("ao") = "", py::arg("background") = "",
        "render a Structure, a structure file or a scene .json with the reference (ref) or real-time (rt) backend");
  m.def("area", &area, py::arg("source"), py::arg("surface") = "sas", py::arg("probe_A") = 1.4,
        py::arg("radii") = "protor", py::arg("selection") = "not hetero and not hydrogen", py::arg("per_atom") = false,
        "exact surface area (vdw, sas, ses) of a Structure or structure file, in A^2; ses also gives the volume");
}
