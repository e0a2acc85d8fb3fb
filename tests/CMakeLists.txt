find_package(GTest REQUIRED)
include(GoogleTest)
# One executable per *_test.cpp file.
file(GLOB OCULAR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${OCULAR_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} test_paths.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ocular_validate ocular_cpu_ref ocular_gpu ocular_common GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::OIIO)
  target_compile_definitions(${name} PRIVATE
    OCULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OCULAR_BINARY="$<TARGET_FILE:ocular>")
  add_dependencies(${name} ocular)
  # *_gpu_test.cpp need OpenCL and/or EGL (PoCL and Mesa llvmpipe in CI): label "gpu";
  # *_slow_test.cpp: label "slow"; the rest: "fast".
  if(name MATCHES "_gpu_test$")
    set(label gpu)
  elseif(name MATCHES "_slow_test$")
    set(label slow)
  else()
    set(label fast)
  endif()
  # The validation-suite tests share a reference cache in the build folder: one at a time.
  if(name STREQUAL "validation_suite_gpu_test")
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} RESOURCE_LOCK validation_ref_cache DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()
