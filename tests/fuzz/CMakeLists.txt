# libFuzzer targets (README.md here): one executable per fuzz_<thing>.cpp, each with a
# short CTest run (label "fuzz") over its seeds and regression inputs.
set(OCULAR_FUZZ_TARGETS fuzz_pdb fuzz_mmcif fuzz_scene_json fuzz_selection fuzz_radii_table fuzz_exr fuzz_trajectory)

add_library(ocular_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(ocular_fuzz_support PUBLIC ocular_chem)

foreach(t ${OCULAR_FUZZ_TARGETS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE ocular_render ocular_traj ocular_fuzz_support)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)

  # <target>.options ([libfuzzer] "key = value" lines, as OSS-Fuzz writes them: max_len,
  # malloc_limit_mb) and <target>.dict, as the campaign runner scripts/fuzz.sh reads them.
  set(_args -runs=20000 -max_total_time=5 -rss_limit_mb=2048 -timeout=10 -detect_leaks=1 -print_final_stats=1
            -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/short-artifacts/${t}/)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.options _options REGEX "^[a-z_]+ *= *[^ ]+")
  foreach(o ${_options})
    string(REGEX REPLACE "^([a-z_]+) *= *([^ ]+).*" "-\\1=\\2" o "${o}")
    list(APPEND _args ${o})
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.options)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.dict)
    list(APPEND _args -dict=${CMAKE_CURRENT_SOURCE_DIR}/${t}.dict)
  endif()
  # New corpus entries go to a build-folder directory emptied on each run; the seeds and
  # the regression inputs of the git tree are only read.
  add_test(NAME ${t}_short
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_short.sh $<TARGET_FILE:${t}>
            ${CMAKE_CURRENT_BINARY_DIR}/short-corpus/${t}
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t}
            ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}
            ${_args})
  set_tests_properties(${t}_short PROPERTIES LABELS fuzz TIMEOUT 120
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0;UBSAN_OPTIONS=print_stacktrace=1")
endforeach()
