add_library(ocular_ref STATIC
  ao_estimator.cpp
  embree_scene.cpp
  hemisphere_sampling.cpp
  quartic_roots.cpp
  ray_cylinder.cpp
  ray_sphere.cpp
  ray_triangle.cpp
  reference_renderer.cpp
  ses_patch_geometry.cpp
)
target_link_libraries(ocular_ref PUBLIC ocular_render ocular_exact embree TBB::tbb)
