# The reference backend ("ref") and the exact geometry that is the ground truth:
#   exact/   closed-form and double-precision geometry (union-of-spheres area, SES
#            Contour-Buildup and area, the Gaussian implicit surface): free functions
#   grids/   OpenVDB grids (Gaussian density, SES level set): estimates to converge
#   render/  the Embree ray tracer with Monte-Carlo AO
add_subdirectory(exact)
add_subdirectory(grids)
add_subdirectory(render)
add_library(ocular_ref STATIC ref_backend.cpp ${OCULAR_REF_RENDER_SOURCES})
target_link_libraries(ocular_ref PUBLIC ocular_render ocular_exact embree TBB::tbb)
