add_library(ocular_exact STATIC
  cap_region.cpp
  gaussian_implicit.cpp
  ses_area.cpp
  ses_concave_clip.cpp
  ses_contour_buildup.cpp
  sphere_union_area.cpp
)
target_link_libraries(ocular_exact PUBLIC ocular_scene TBB::tbb)
