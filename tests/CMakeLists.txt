find_package(GTest REQUIRED)
include(GoogleTest)
# One executable per *_test.cpp file; every test gets the label of its file's kind.
file(GLOB OCULAR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${OCULAR_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} test_paths.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ocular_cpu_ref ocular_common GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::OIIO)
  target_compile_definitions(${name} PRIVATE
    OCULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OCULAR_BINARY="$<TARGET_FILE:ocular>")
  add_dependencies(${name} ocular)
  gtest_discover_tests(${name} PROPERTIES LABELS fast DISCOVERY_TIMEOUT 60)
endforeach()
