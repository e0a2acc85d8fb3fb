# The scene model: scene JSON, the default scene, representations, color schemes and the
# backend-neutral geometry both backends lower.
add_library(ocular_scene STATIC
  color_scheme.cpp
  default_scene.cpp
  gaussian_surface.cpp
  metric_names.cpp
  representation.cpp
  scene.cpp
  scene_json.cpp
  value_checks.cpp
  strict_json.cpp
)
target_link_libraries(ocular_scene PUBLIC ocular_chem ocular_traj TBB::tbb PRIVATE nlohmann_json::nlohmann_json ocular_scenes_embedded)
