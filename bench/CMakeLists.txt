# The reference backend's speed/accuracy benchmark, side by side with Tachyon when it is
# installed (see README.md in this folder).
add_executable(ocular_render_bench render_bench.cpp render_bench_options.cpp converged_reference.cpp
                                  tachyon_compare.cpp tachyon_scene.cpp)
target_link_libraries(ocular_render_bench PRIVATE ocular_ref embree TBB::tbb
                      nlohmann_json::nlohmann_json)
# Default structure paths (scenes/structures/...) are tried relative to the working
# directory first, then to the source tree.
target_compile_definitions(ocular_render_bench PRIVATE OCULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# CI smoke run (10-20 s on 2 cores; Tachyon's part is skipped when it is not installed).
if(OCULAR_BUILD_TESTS)
  add_test(NAME render_bench_quick COMMAND ocular_render_bench --quick --no-breakdown
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(render_bench_quick PROPERTIES LABELS bench TIMEOUT 300)
endif()

# Exact SAS against FreeSASA's Lee-Richards, same atoms, radii and probe (JSON lines).
add_executable(ocular_area_bench area_bench.cpp)
target_link_libraries(ocular_area_bench PRIVATE ocular_exact nlohmann_json::nlohmann_json)
target_compile_definitions(ocular_area_bench PRIVATE OCULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Ocular's own XTC/TRR readers: frames per second (JSON line); traj_read_bench.py runs it
# next to MDAnalysis and mdtraj on the same file.
add_executable(ocular_traj_read_bench traj_read_bench.cpp)
target_link_libraries(ocular_traj_read_bench PRIVATE ocular_traj nlohmann_json::nlohmann_json)

# The benchmarks below measure the real-time backend (and compare it with the reference).
if(OCULAR_WITH_RT)
  # The OpenCL AO density volume (gpu/compute/ao_volume_builder.h): JSON lines, see the file's header.
  add_executable(ocular_ao_volume_bench ao_volume_bench.cpp)
  target_link_libraries(ocular_ao_volume_bench PRIVATE ocular_rt nlohmann_json::nlohmann_json)
  target_compile_definitions(ocular_ao_volume_bench PRIVATE OCULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # Real-time backend frame times per stage (PoCL + llvmpipe here; a GPU elsewhere).
  add_executable(ocular_rt_frame_bench rt_frame_bench.cpp)
  target_link_libraries(ocular_rt_frame_bench PRIVATE ocular_rt nlohmann_json::nlohmann_json)

  # The Gaussian surface's speed/accuracy trade: mesh area vs exact SAS, image error vs the
  # exact implicit surface, and atoms-vs-time scaling (JSON lines; plot_gaussian.py plots them).
  add_executable(ocular_gaussian_bench gaussian_bench.cpp)
  target_link_libraries(ocular_gaussian_bench PRIVATE ocular_validate
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(ocular_gaussian_bench PRIVATE OCULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # The analytic SES: Contour-Buildup per backend vs atom count, PyMOL and the
  # OpenVDB level set side by side, frame times (JSON lines).
  add_executable(ocular_ses_bench ses_bench.cpp)
  target_link_libraries(ocular_ses_bench PRIVATE ocular_validate
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(ocular_ses_bench PRIVATE OCULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Whole-process start-up cost of `ocular` subcommands next to FreeSASA (JSON lines).
add_executable(ocular_startup_bench startup_bench.cpp)
target_compile_definitions(ocular_startup_bench PRIVATE OCULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           OCULAR_BINARY="$<TARGET_FILE:ocular>")
add_dependencies(ocular_startup_bench ocular)
if(OCULAR_BUILD_TESTS)
  add_test(NAME startup_bench_quick COMMAND ocular_startup_bench --runs 1)
  set_tests_properties(startup_bench_quick PROPERTIES LABELS bench TIMEOUT 120)
endif()
