# Chemistry: structures (gemmi), selections, bonds, element data, radii.
add_library(ocular_chem STATIC
  bonds.cpp
  element_data.cpp
  element_guess.cpp
  freesasa_config.cpp
  gro_reader.cpp
  protor_radii.cpp
  psf_reader.cpp
  selection.cpp
  selection_lexer.cpp
  structure_info.cpp
  structure_io.cpp
  topology_builder.cpp
)
target_link_libraries(ocular_chem PUBLIC ocular_base PRIVATE ZLIB::ZLIB)
