# OpenGL side of the real-time backend.
set(OCULAR_GPU_GL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/egl_context.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gl_program.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rt_ao_passes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rt_gbuffer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rt_mesh_pass.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rt_renderer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rt_ses_pass.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rt_view.cpp
)
