# Shaders are source files, embedded at build time like the kernels; looked up by their
# path under shaders/.
set(_glsl_gen ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
ocular_embed_folder(${_glsl_gen} ocular::rt shader_source ${CMAKE_CURRENT_SOURCE_DIR}/shaders *.glsl
                    DEPENDS_ON ${CMAKE_CURRENT_SOURCE_DIR}/../layout)
add_library(ocular_rt_raster STATIC
  ${_glsl_gen}
  egl_context.cpp
  gl_program.cpp
  rt_ao_passes.cpp
  rt_gbuffer.cpp
  rt_mesh_pass.cpp
  rt_renderer.cpp
  rt_ses_pass.cpp
  rt_view.cpp
)
target_link_libraries(ocular_rt_raster PUBLIC ocular_rt_layout ocular_render OpenGL::OpenGL OpenGL::EGL)
