# The command line: `ocular` is a launcher (launcher.cpp) that links no library; each
# subcommand is a module ocular-SUB.so (module_main.cpp + SUB_command.cpp + the libraries
# it needs) that the launcher loads with dlopen, so that a subcommand pays the start-up of
# its own libraries only and `ocular --help` pays none (README, "Start-up").
add_executable(ocular launcher.cpp)
target_compile_definitions(ocular PRIVATE OCULAR_VERSION="${PROJECT_VERSION}")
target_link_libraries(ocular PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(ocular PROPERTIES INSTALL_RPATH "")

# ocular_cli_module(SUB SOURCES... LIBS ... [COMMAND NAME] [DEFINES ...]): the module of
# subcommand SUB (or a second module of subcommand NAME that SUB's loads: sibling_module.h).
function(ocular_cli_module sub)
  cmake_parse_arguments(M "" "COMMAND" "SOURCES;LIBS;DEFINES" ${ARGN})
  if(NOT M_COMMAND)
    set(M_COMMAND ${sub})
  endif()
  set(target ocular_cli_${sub})
  add_library(${target} MODULE module_main.cpp ${M_SOURCES} cli_util.h commands.h sibling_module.h)
  set_target_properties(${target} PROPERTIES OUTPUT_NAME "ocular-${sub}" PREFIX "" SUFFIX ".so"
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE OCULAR_VERSION="${PROJECT_VERSION}"
                             OCULAR_ADD_COMMAND=add_${M_COMMAND}_command ${M_DEFINES})
  if(OCULAR_WITH_RT)
    target_compile_definitions(${target} PRIVATE OCULAR_WITH_RT=1)
  endif()
  # No undefined symbols left for the launcher to provide.
  target_link_options(${target} PRIVATE -Wl,--no-undefined)
  target_link_libraries(${target} PRIVATE ${M_LIBS} CLI11::CLI11 nlohmann_json::nlohmann_json)
  add_dependencies(ocular ${target})
  install(TARGETS ${target} LIBRARY DESTINATION lib/ocular)
endfunction()

set(_render_libs ocular_ref)
if(OCULAR_WITH_RT)
  list(APPEND _render_libs ocular_rt)
endif()
set(_frames_sources trajectory_frames.cpp frame_distributor.cpp sibling_module.cpp)
ocular_cli_module(render SOURCES render_command.cpp progress_bar.cpp progress_bar.h movie_encoder.cpp movie_encoder.h
                  ${_frames_sources}
                  LIBS ${_render_libs} ocular_traj ${CMAKE_DL_LIBS})
ocular_cli_module(info SOURCES info_command.cpp LIBS ocular_chem)
ocular_cli_module(compare SOURCES compare_command.cpp report_folder.cpp report_folder.h LIBS ocular_report ocular_metrics)
# `ocular area`: vdw, sas and ses exactly, without OpenVDB or rt (50 ms and 30 MiB of
# start-up less); --surface gaussian runs in ocular-area-grids.so, loaded only then.
ocular_cli_module(area SOURCES area_command.cpp ${_frames_sources} LIBS ocular_exact_areas ocular_traj ${CMAKE_DL_LIBS})
ocular_cli_module(area-grids COMMAND area SOURCES area_command.cpp ${_frames_sources}
                  LIBS ocular_areas ocular_grids ocular_traj ${CMAKE_DL_LIBS}
                  DEFINES OCULAR_AREA_GRIDS=1)
if(OCULAR_WITH_RT)
  ocular_cli_module(validate SOURCES validate_command.cpp progress_bar.cpp report_folder.cpp ${_frames_sources}
                    LIBS ocular_validate ocular_report ocular_metrics ocular_traj ${CMAKE_DL_LIBS})
endif()

# Frames over MPI ranks (cli/frame_distributor.h): ocular-mpi.so, the only code that links
# Open MPI, loaded by render and area only under mpirun with more than one rank.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_library(ocular_mpi MODULE mpi/mpi_frames.cpp mpi/mpi_frames.h)
  set_target_properties(ocular_mpi PROPERTIES OUTPUT_NAME "ocular-mpi" PREFIX "" SUFFIX ".so"
                        CXX_VISIBILITY_PRESET default)
  target_include_directories(ocular_mpi PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(ocular_mpi PRIVATE MPI::MPI_CXX Threads::Threads ${CMAKE_DL_LIBS})
  target_link_options(ocular_mpi PRIVATE -Wl,--no-undefined)
  add_dependencies(ocular ocular_mpi)
  install(TARGETS ocular_mpi LIBRARY DESTINATION lib/ocular)
else()
  message(STATUS "Ocular: MPI (Open MPI, libopenmpi-dev) not found: no distributed frames (ocular-mpi.so)")
endif()

# `cmake --install build` puts `ocular` on PATH (CMAKE_INSTALL_PREFIX/bin, /usr/local/bin by
# default) and its modules in CMAKE_INSTALL_PREFIX/lib/ocular, where the launcher looks
# (beside itself first, as in the build tree); kernels and tables are embedded.
install(TARGETS ocular RUNTIME DESTINATION bin)

# The Python module `ocular` (pybind11, Debian's python3): build/python/ocular*.so;
# docs/python.md. Skipped with a message when pybind11 or the Python headers are missing,
# and in sanitizer builds (an ASan extension needs the runtime preloaded into python).
option(OCULAR_WITH_PYTHON "Build the Python module (pybind11)" ON)
if(OCULAR_WITH_PYTHON AND NOT OCULAR_SANITIZE)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, with python3-numpy (not a pyenv one)
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(Python_FOUND AND pybind11_FOUND)
    # NO_EXTRAS: no LTO (its serial-LTRANS warning) and no strip; symbols hidden as pybind11 wants.
    pybind11_add_module(ocular_python MODULE NO_EXTRAS python/ocular_python.cpp)
    set_target_properties(ocular_python PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
    set_target_properties(ocular_python PROPERTIES OUTPUT_NAME ocular
                          LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
    target_include_directories(ocular_python PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(ocular_python PRIVATE ocular_ref ocular_areas)
    if(OCULAR_WITH_RT)
      target_link_libraries(ocular_python PRIVATE ocular_rt)
      target_compile_definitions(ocular_python PRIVATE OCULAR_WITH_RT=1)
    endif()
    set(OCULAR_PYTHON_MODULE_DIR ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)
    set(OCULAR_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
  else()
    message(STATUS "Ocular: the Python module is not built (pybind11-dev, python3-dev needed)")
  endif()
endif()
