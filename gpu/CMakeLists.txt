# The real-time backend ("rt"): OpenCL compute + OpenGL 4.5 through EGL.
find_package(OpenCL REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

# Kernels and shaders are source files, embedded at build time with their #include
# lines resolved (cmake/embed_sources.cmake); looked up by their path under kernels/
# or shaders/.
file(GLOB OCULAR_CL_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/kernels
     ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cl)
file(GLOB OCULAR_GLSL_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/shaders
     ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl)
set(_cl_gen ${CMAKE_CURRENT_BINARY_DIR}/embedded_kernels.cpp)
set(_glsl_gen ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
ocular_embed_sources(${_cl_gen} ocular::gpu kernel_source ${CMAKE_CURRENT_SOURCE_DIR}/kernels ${OCULAR_CL_FILES})
ocular_embed_sources(${_glsl_gen} ocular::gpu shader_source ${CMAKE_CURRENT_SOURCE_DIR}/shaders ${OCULAR_GLSL_FILES})

# Source lists: the OpenCL side and the OpenGL side each keep their own.
include(${CMAKE_CURRENT_SOURCE_DIR}/cl_sources.cmake)   # sets OCULAR_GPU_CL_SOURCES
include(${CMAKE_CURRENT_SOURCE_DIR}/gl_sources.cmake)   # sets OCULAR_GPU_GL_SOURCES

add_library(ocular_gpu STATIC rt_backend.cpp ${OCULAR_GPU_CL_SOURCES} ${OCULAR_GPU_GL_SOURCES} ${_cl_gen} ${_glsl_gen})
target_include_directories(ocular_gpu PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(ocular_gpu PUBLIC CL_TARGET_OPENCL_VERSION=120 CL_HPP_TARGET_OPENCL_VERSION=120
                                             CL_HPP_MINIMUM_OPENCL_VERSION=120 CL_HPP_ENABLE_EXCEPTIONS)
target_link_libraries(ocular_gpu PUBLIC ocular_common OpenCL::OpenCL OpenGL::OpenGL OpenGL::EGL)
