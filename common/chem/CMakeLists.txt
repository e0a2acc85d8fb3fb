# Chemistry: structures (gemmi), selections, bonds, element data, radii.
add_library(ocular_chem STATIC
  bonds.cpp
  element_data.cpp
  freesasa_config.cpp
  protor_radii.cpp
  selection.cpp
  selection_lexer.cpp
  structure_info.cpp
  structure_io.cpp
)
target_link_libraries(ocular_chem PUBLIC ocular_base PRIVATE ZLIB::ZLIB)
