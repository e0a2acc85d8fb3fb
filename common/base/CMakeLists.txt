# Base types and utilities: vectors, errors, colors, hashing, atomic files, triangle meshes.
add_library(ocular_base STATIC
  atomic_file.cpp
  color.cpp
  input_file.cpp
  interrupt_cleanup.cpp
  mesh_io.cpp
  resource_limits.cpp
  svg_line_plot.cpp
  temporary_folder.cpp
  triangle_mesh.cpp
)
target_include_directories(ocular_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ocular_base PUBLIC Threads::Threads)
