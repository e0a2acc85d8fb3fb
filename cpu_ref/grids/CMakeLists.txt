# Debian's libopenvdb-dev ships its Find module outside CMake's default module path.
list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
add_library(ocular_grids STATIC
  ses_level_set.cpp
  vdb_density.cpp
)
target_link_libraries(ocular_grids PUBLIC ocular_exact OpenVDB::openvdb PRIVATE TBB::tbb)
