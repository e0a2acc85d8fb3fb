# Validation harness (ocular validate / compare): image metrics between two Frames.
add_library(ocular_validate STATIC
  flip.cpp
  image_metrics.cpp
  metrics_json.cpp
)
target_include_directories(ocular_validate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ocular_validate
  PUBLIC ocular_common nlohmann_json::nlohmann_json)
