add_executable(ocular
  main.cpp
  render_command.cpp
  info_command.cpp
  progress_bar.cpp
)
target_link_libraries(ocular PRIVATE ocular_cpu_ref ocular_common CLI11::CLI11)
