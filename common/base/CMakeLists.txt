# Base types and utilities: vectors, errors, colors, hashing, atomic files, triangle meshes.
add_library(ocular_base STATIC
  atomic_file.cpp
  color.cpp
  mesh_io.cpp
  triangle_mesh.cpp
)
target_include_directories(ocular_base PUBLIC ${PROJECT_SOURCE_DIR})
