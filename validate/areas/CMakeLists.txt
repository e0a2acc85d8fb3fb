# Every surface measured by every method (surface_measure.h), the report's "areas" section,
# and the external peers (FreeSASA, PyMOL). Scripts run in the peers (scripts/) are
# embedded like the kernels. The rt mesher is used when the real-time backend is built.
set(_scripts_gen ${CMAKE_CURRENT_BINARY_DIR}/embedded_scripts.cpp)
ocular_embed_sources(${_scripts_gen} ocular::validate script_source ${CMAKE_CURRENT_SOURCE_DIR}/scripts pymol_ses.py)
# ocular_exact_areas: the exact half without OpenVDB or rt (what the `ocular area` module
# links for vdw, sas and ses); ocular_areas adds the level sets and the Gaussian meshes.
add_library(ocular_exact_areas STATIC ${_scripts_gen} freesasa_peer.cpp pymol_peer.cpp exact_surface_measure.cpp)
target_link_libraries(ocular_exact_areas PUBLIC ocular_exact ocular_scene nlohmann_json::nlohmann_json)
add_library(ocular_areas STATIC surface_areas.cpp surface_measure.cpp)
target_link_libraries(ocular_areas PUBLIC ocular_exact_areas ocular_grids ocular_scene nlohmann_json::nlohmann_json)
if(OCULAR_WITH_RT)
  target_link_libraries(ocular_areas PRIVATE ocular_rt)
  target_compile_definitions(ocular_areas PRIVATE OCULAR_WITH_RT=1)
endif()
