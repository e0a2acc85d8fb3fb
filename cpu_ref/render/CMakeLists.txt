# The renderer's internals; the library ocular_ref (cpu_ref/CMakeLists.txt) is them plus
# the one door, cpu_ref/ref_backend.h.
set(OCULAR_REF_RENDER_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/ao_estimator.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/embree_scene.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hemisphere_sampling.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/quartic_roots.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ray_cylinder.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ray_sphere.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ray_triangle.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reference_renderer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ses_patch_geometry.cpp
  PARENT_SCOPE)
