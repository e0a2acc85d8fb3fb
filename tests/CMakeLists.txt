find_package(GTest REQUIRED)
include(GoogleTest)
# The tests mirror the rooms of the tree (tests/<room>/). Each room's *_test.cpp files are
# linked into one executable per label, <room>_<label>_tests, so the suite links a few
# executables instead of one per file:
#   *_gpu_test.cpp   need OpenCL and/or EGL (PoCL and Mesa llvmpipe in CI): label "gpu"
#   *_slow_test.cpp  label "slow"
#   the rest         label "fast"
add_library(ocular_test_support STATIC support/test_paths.cpp)
target_include_directories(ocular_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ocular_test_support PUBLIC GTest::gtest)
target_compile_definitions(ocular_test_support PUBLIC
  OCULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OCULAR_VERSION_FOR_TESTS="${PROJECT_VERSION}"
  OCULAR_BINARY="$<TARGET_FILE:ocular>")

# Libraries per room: what its tests exercise.
set(_core ocular_render)
set(OCULAR_TEST_LIBS_base ${_core})
set(OCULAR_TEST_LIBS_chem ${_core})
set(OCULAR_TEST_LIBS_scene ${_core})
set(OCULAR_TEST_LIBS_traj ocular_traj)
set(OCULAR_TEST_LIBS_render ${_core})
set(OCULAR_TEST_LIBS_exact ocular_ref ocular_areas)
set(OCULAR_TEST_LIBS_grids ocular_ref ocular_areas)
set(OCULAR_TEST_LIBS_ref ocular_ref ocular_areas ocular_metrics)
set(OCULAR_TEST_LIBS_rt ocular_rt ocular_ref ocular_metrics)
set(OCULAR_TEST_LIBS_validate ocular_validate)
set(OCULAR_TEST_LIBS_cli ocular_validate ZLIB::ZLIB nlohmann_json::nlohmann_json)
set(OCULAR_TEST_ROOMS base chem traj scene render exact grids ref validate cli)
if(OCULAR_WITH_RT)
  list(APPEND OCULAR_TEST_ROOMS rt)
else()
  # Without rt: the rooms whose tests need the real-time backend or the validation
  # harness are left out; the areas' tests run without the rt mesher.
  list(REMOVE_ITEM OCULAR_TEST_ROOMS cli)
  set(OCULAR_TEST_LIBS_validate ocular_areas ocular_report ocular_metrics)
endif()

foreach(room ${OCULAR_TEST_ROOMS})
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*_test.cpp)
  foreach(label fast gpu slow)
    set(_mine "")
    foreach(src ${_sources})
      get_filename_component(name ${src} NAME_WE)
      if(name MATCHES "_gpu_test$")
        set(l gpu)
      elseif(name MATCHES "_slow_test$")
        set(l slow)
      else()
        set(l fast)
      endif()
      if(NOT OCULAR_WITH_RT AND NOT l STREQUAL "fast" AND room STREQUAL "validate")
        continue()
      endif()
      if(NOT OCULAR_WITH_RT AND name STREQUAL "surface_areas_test")
        continue()
      endif()
      if(l STREQUAL label)
        list(APPEND _mine ${src})
      endif()
    endforeach()
    if(NOT _mine)
      continue()
    endif()
    set(exe ${room}_${label}_tests)
    add_executable(${exe} ${_mine})
    target_link_libraries(${exe} PRIVATE ${OCULAR_TEST_LIBS_${room}} ocular_test_support GTest::gtest_main
                          nlohmann_json::nlohmann_json PkgConfig::OIIO)
    if(room STREQUAL "cli" OR room STREQUAL "validate")
      add_dependencies(${exe} ocular)  # they run the ocular tool
    endif()
    if(exe STREQUAL "validate_gpu_tests")
      # The validation-suite tests share a reference cache in the build folder: one at a time.
      gtest_discover_tests(${exe} PROPERTIES LABELS ${label} RESOURCE_LOCK validation_ref_cache DISCOVERY_TIMEOUT 60)
    else()
      gtest_discover_tests(${exe} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
    endif()
  endforeach()
endforeach()

# The Python module (cli/python): unittest with Debian's python3, when it is built.
if(OCULAR_PYTHON_MODULE_DIR)
  add_test(NAME python_module COMMAND ${OCULAR_PYTHON_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/python -v)
  set_tests_properties(python_module PROPERTIES LABELS fast TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${OCULAR_PYTHON_MODULE_DIR};OCULAR_BINARY=$<TARGET_FILE:ocular>;OCULAR_SOURCE_DIR=${PROJECT_SOURCE_DIR};OCULAR_PYTHON=${OCULAR_PYTHON_EXECUTABLE}")
endif()
