cmake_minimum_required(VERSION 3.25)
project(ocular VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OCULAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OCULAR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OCULAR_BUILD_BENCH "Build the benchmarks" ON)
option(OCULAR_WITH_RT "Build the real-time backend (OpenCL + OpenGL/EGL) and the validation harness" ON)

add_compile_options(-Wall -Wextra)
# The libraries are linked into the subcommand modules (cli/CMakeLists.txt): shared objects.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(OCULAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(OcularEmbed)

# ---- dependencies (all Debian 12 packages; see README) ----
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# OpenImageIO via pkg-config: its CMake target names /usr/include/opencv4 (see README).
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(Threads REQUIRED)

# libFuzzer targets (tests/fuzz/README.md): with OCULAR_FUZZ=ON (clang only) the tree
# holds only the common libraries and the fuzz targets, all built with sanitizers.
option(OCULAR_FUZZ "Build only the common libraries and the libFuzzer targets (clang)" OFF)
if(OCULAR_FUZZ)
  include(${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/OcularFuzz.cmake)
  return()
endif()

add_subdirectory(common)
add_subdirectory(cpu_ref)
if(OCULAR_WITH_RT)
  add_subdirectory(gpu)
endif()
add_subdirectory(validate)
add_subdirectory(scenes)
add_subdirectory(cli)

if(OCULAR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OCULAR_BUILD_BENCH)
  add_subdirectory(bench)
endif()
