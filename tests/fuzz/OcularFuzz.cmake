# Included by the top-level CMakeLists.txt when OCULAR_FUZZ=ON, after the dependency
# finds: builds only the common libraries (ocular_base < ocular_chem < ocular_scene <
# ocular_render, plus the embedded default structure ocular_scene links) and the libFuzzer
# targets of tests/fuzz/, every translation unit instrumented for libFuzzer, ASan and
# UBSan. cpu_ref, gpu, validate, cli, tests and bench are not configured.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR
    "OCULAR_FUZZ=ON needs clang (libFuzzer), but the C++ compiler is "
    "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}. Configure a fresh build folder with "
    "-DCMAKE_CXX_COMPILER=clang++-14 (Debian: apt-get install clang-14 libclang-rt-14-dev).")
endif()
if(OCULAR_SANITIZE)
  message(FATAL_ERROR "OCULAR_FUZZ=ON already builds with ASan + UBSan: leave OCULAR_SANITIZE OFF")
endif()

# -O1 comes after CMAKE_CXX_FLAGS_<CONFIG> on the command line, so it wins over -O2.
# UBSan must abort (not print and go on) for libFuzzer to see a finding.
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                    -fno-omit-frame-pointer -g -O1)
# The ignore list turns off one check in third-party headers whose known UB is not ours
# (see the file); OFF reproduces those findings.
option(OCULAR_FUZZ_IGNORELIST "Apply tests/fuzz/ubsan_ignorelist.txt (known third-party UB)" ON)
if(OCULAR_FUZZ_IGNORELIST)
  add_compile_options(-fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/ubsan_ignorelist.txt)
endif()
add_link_options(-fsanitize=address,undefined)

add_subdirectory(common)
add_subdirectory(scenes)   # ocular_scenes_embedded (the default scene's 1crn.pdb)
enable_testing()
add_subdirectory(tests/fuzz)
