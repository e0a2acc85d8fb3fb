# Validation harness (ocular validate / compare): image metrics between two Frames, the
# scene-by-scene comparison of the backends, and the JSON/HTML reports.
# Scripts run in external peers (validate/scripts/), embedded like the kernels.
set(_scripts_gen ${CMAKE_CURRENT_BINARY_DIR}/embedded_scripts.cpp)
ocular_embed_sources(${_scripts_gen} ocular::validate script_source ${CMAKE_CURRENT_SOURCE_DIR}/scripts pymol_ses.py)
add_library(ocular_validate STATIC
  ${_scripts_gen}
  aov_images.cpp
  expectations.cpp
  flip.cpp
  html_report.cpp
  image_metrics.cpp
  metrics_json.cpp
  png_data_uri.cpp
  pymol_peer.cpp
  reference_cache.cpp
  scene_validation.cpp
  surface_areas.cpp
)
target_include_directories(ocular_validate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ocular_validate
  PUBLIC ocular_cpu_ref ocular_gpu ocular_common nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::OIIO)
