# The real-time backend ("rt"): OpenCL compute + OpenGL 4.5 through EGL.
# Its sources arrive with their own issue; the target exists so that the layout and the
# dependency direction (common <- gpu <- validate) are fixed now.
add_library(ocular_gpu INTERFACE)
target_link_libraries(ocular_gpu INTERFACE ocular_common)
