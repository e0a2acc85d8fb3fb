add_executable(ocular
  main.cpp
  render_command.cpp
  info_command.cpp
  compare_command.cpp
  validate_command.cpp
  area_command.cpp
  commands.h
  cli_util.h
  progress_bar.cpp
  progress_bar.h
)
target_include_directories(ocular PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ocular PRIVATE ocular_validate ocular_areas ocular_report ocular_metrics ocular_ref ocular_rt
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
