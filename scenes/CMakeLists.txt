# The embedded default scene's structure (crambin, 1CRN), so `ocular render` works
# without any file.
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/embedded_1crn.cpp)
ocular_embed(${_gen} ocular_embedded_1crn_pdb ${CMAKE_CURRENT_SOURCE_DIR}/structures/1crn.pdb)
add_library(ocular_scenes_embedded STATIC ${_gen})
