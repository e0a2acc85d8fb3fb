#include "common/scene/default_scene.h"

#include <memory>

#include "common/chem/structure_io.h"

extern const unsigned char ocular_embedded_1crn_pdb[];
extern const unsigned long ocular_embedded_1crn_pdb_size;

namespace ocular {

Scene scene_for_structure(const std::string& path, ReprType repr) {
  Scene scene;
  StructureSource src;
  src.path = path;
  scene.structures.push_back(src);
  Representation r;
  r.type = repr;
  r.color.scheme = ColorScheme::Element;
  scene.representations.push_back(r);
  return scene;
}

Scene default_scene() {
  Scene scene = scene_for_structure("embedded:1crn.pdb", ReprType::Spacefill);
  std::string text(reinterpret_cast<const char*>(ocular_embedded_1crn_pdb), ocular_embedded_1crn_pdb_size);
  scene.structures[0].data = std::make_shared<const Structure>(load_structure_from_memory(text, "embedded:1crn.pdb"));
  return scene;
}

}  // namespace ocular
