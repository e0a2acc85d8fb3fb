# Validation harness:
#   metrics/  image metrics between two Frames (coverage, depth, normals, AO, PSNR, SSIM, FLIP)
#   report/   report.json, index.html and the AOV images in it
#   areas/    every surface measured by every method (exact, level set, mesh, FreeSASA, PyMOL)
#   scene_validation: both backends per scene against the scene's expected bounds (needs rt)
add_subdirectory(metrics)
add_subdirectory(report)
add_subdirectory(areas)
if(OCULAR_WITH_RT)
  add_library(ocular_validate STATIC
    reference_cache.cpp
    scene_validation.cpp
    trade_sweep.cpp
  )
  target_link_libraries(ocular_validate
    PUBLIC ocular_areas ocular_report ocular_metrics ocular_ref ocular_rt nlohmann_json::nlohmann_json
    PRIVATE ${CMAKE_DL_LIBS})
endif()
