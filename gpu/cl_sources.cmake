# OpenCL side of the real-time backend.
set(OCULAR_GPU_CL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/ao_volume.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ao_volume_builder.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cl_context.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cl_program.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/exclusive_scan.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gaussian_density.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gaussian_surface_mesher.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/marching_cubes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ses_contour_buildup_cl.cpp
)
