# The reference backend ("ref"): Embree 3 + TBB, exact geometry, Monte-Carlo AO.
add_library(ocular_cpu_ref STATIC
  ao_estimator.cpp
  embree_scene.cpp
  hemisphere_sampling.cpp
  ray_cylinder.cpp
  ray_sphere.cpp
  reference_renderer.cpp
)
target_include_directories(ocular_cpu_ref PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ocular_cpu_ref PUBLIC ocular_common embree TBB::tbb)
