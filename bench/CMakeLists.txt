# The reference backend's speed/accuracy benchmark, side by side with Tachyon when it is
# installed (see README.md in this folder).
add_executable(ocular_render_bench render_bench.cpp tachyon_scene.cpp)
target_link_libraries(ocular_render_bench PRIVATE ocular_cpu_ref ocular_common embree TBB::tbb
                      nlohmann_json::nlohmann_json)
# Default structure paths (scenes/structures/...) are tried relative to the working
# directory first, then to the source tree.
target_compile_definitions(ocular_render_bench PRIVATE OCULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
