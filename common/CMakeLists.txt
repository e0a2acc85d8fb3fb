add_library(ocular_common STATIC
  atomic_file.cpp
  bonds.cpp
  camera.cpp
  color.cpp
  color_scheme.cpp
  default_scene.cpp
  element_data.cpp
  frame.cpp
  gaussian_surface.cpp
  image_io.cpp
  mesh_io.cpp
  metric_names.cpp
  protor_radii.cpp
  representation.cpp
  scene.cpp
  scene_json.cpp
  selection.cpp
  ses_area.cpp
  cap_region.cpp
  ses_contour_buildup.cpp
  sphere_union_area.cpp
  structure_info.cpp
  strict_json.cpp
  structure_io.cpp
  triangle_mesh.cpp
)
target_include_directories(ocular_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ocular_common
  PUBLIC TBB::tbb
  PRIVATE ZLIB::ZLIB nlohmann_json::nlohmann_json PkgConfig::OIIO ocular_scenes_embedded)
