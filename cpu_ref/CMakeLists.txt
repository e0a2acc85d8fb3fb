# The reference backend ("ref"): Embree 3 + TBB, exact geometry, Monte-Carlo AO;
# OpenVDB for the sparse density grid of the Gaussian surface.
# Debian's libopenvdb-dev ships its Find module outside CMake's default module path.
list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
add_library(ocular_cpu_ref STATIC
  ao_estimator.cpp
  embree_scene.cpp
  gaussian_implicit.cpp
  hemisphere_sampling.cpp
  ray_cylinder.cpp
  ray_sphere.cpp
  quartic_roots.cpp
  ray_triangle.cpp
  reference_renderer.cpp
  ses_level_set.cpp
  ses_patch_geometry.cpp
  vdb_density.cpp
)
target_include_directories(ocular_cpu_ref PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ocular_cpu_ref PUBLIC ocular_common embree TBB::tbb OpenVDB::openvdb)
