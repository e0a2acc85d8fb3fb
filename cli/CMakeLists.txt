add_executable(ocular
  main.cpp
  render_command.cpp
  info_command.cpp
  compare_command.cpp
  area_command.cpp
  commands.h
  cli_util.h
  progress_bar.cpp
  progress_bar.h
)
target_include_directories(ocular PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ocular PRIVATE ocular_areas ocular_report ocular_metrics ocular_ref
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
if(OCULAR_WITH_RT)
  # `ocular validate` and `--backend rt` need the real-time backend.
  target_sources(ocular PRIVATE validate_command.cpp)
  target_link_libraries(ocular PRIVATE ocular_validate ocular_rt)
  target_compile_definitions(ocular PRIVATE OCULAR_WITH_RT=1)
endif()
