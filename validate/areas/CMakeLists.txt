# Scripts run in external peers (scripts/), embedded like the kernels.
set(_scripts_gen ${CMAKE_CURRENT_BINARY_DIR}/embedded_scripts.cpp)
ocular_embed_sources(${_scripts_gen} ocular::validate script_source ${CMAKE_CURRENT_SOURCE_DIR}/scripts pymol_ses.py)
add_library(ocular_areas STATIC ${_scripts_gen} pymol_peer.cpp surface_areas.cpp)
target_link_libraries(ocular_areas PUBLIC ocular_exact ocular_grids ocular_scene nlohmann_json::nlohmann_json)
if(OCULAR_WITH_RT)
  target_link_libraries(ocular_areas PUBLIC ocular_rt_compute)
  target_compile_definitions(ocular_areas PUBLIC OCULAR_WITH_RT=1)
endif()
