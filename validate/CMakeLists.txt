# Validation harness (ocular validate / compare): image metrics between two Frames, the
# scene-by-scene comparison of the backends, and the JSON/HTML reports.
add_library(ocular_validate STATIC
  aov_images.cpp
  expectations.cpp
  flip.cpp
  html_report.cpp
  image_metrics.cpp
  metrics_json.cpp
  png_data_uri.cpp
  reference_cache.cpp
  scene_validation.cpp
  surface_areas.cpp
)
target_include_directories(ocular_validate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ocular_validate
  PUBLIC ocular_cpu_ref ocular_gpu ocular_common nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::OIIO)
