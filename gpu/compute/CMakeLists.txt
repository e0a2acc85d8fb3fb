# Kernels are source files, embedded at build time with their #include lines resolved
# (cmake/embed_sources.cmake); looked up by their path under kernels/.
set(_cl_gen ${CMAKE_CURRENT_BINARY_DIR}/embedded_kernels.cpp)
ocular_embed_folder(${_cl_gen} ocular::rt kernel_source ${CMAKE_CURRENT_SOURCE_DIR}/kernels *.cl
                    DEPENDS_ON ${CMAKE_CURRENT_SOURCE_DIR}/../layout)
add_library(ocular_rt_compute STATIC
  ${_cl_gen}
  ao_volume_builder.cpp
  cl_context.cpp
  cl_program.cpp
  exclusive_scan.cpp
  gaussian_density.cpp
  gaussian_surface_mesher.cpp
  marching_cubes.cpp
  ses_contour_buildup_cl.cpp
)
target_compile_definitions(ocular_rt_compute PUBLIC CL_TARGET_OPENCL_VERSION=120 CL_HPP_TARGET_OPENCL_VERSION=120
                                                    CL_HPP_MINIMUM_OPENCL_VERSION=120 CL_HPP_ENABLE_EXCEPTIONS)
target_link_libraries(ocular_rt_compute PUBLIC ocular_rt_layout ocular_scene OpenCL::OpenCL)
