# The real-time backend ("rt"): OpenCL compute + OpenGL 4.5 through EGL.
#   layout/   device data layouts shared by the host code, the kernels and the shaders
#   compute/  OpenCL host code, kernels/ beside it (AO volume, Gaussian density and
#             marching cubes, SES Contour-Buildup)
#   raster/   EGL context and the GL passes, shaders/ beside them
#   rt_backend.h: the one door (ocular::rt::Backend) the rest of Ocular uses
find_package(OpenCL REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
add_subdirectory(layout)
add_subdirectory(compute)
add_subdirectory(raster)
add_library(ocular_rt STATIC rt_backend.cpp)
target_link_libraries(ocular_rt PUBLIC ocular_rt_raster ocular_rt_compute)
