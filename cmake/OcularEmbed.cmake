# ocular_embed(<out_cpp> <symbol> <file>): generates <out_cpp> at build time, defining
#   extern const unsigned char <symbol>[]; extern const unsigned long <symbol>_size;
# with the bytes of <file>. Used for the default structure and, later, kernel sources.
set(OCULAR_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_file.cmake)
function(ocular_embed out_cpp symbol file)
  add_custom_command(
    OUTPUT ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -DIN=${file} -DOUT=${out_cpp} -DSYMBOL=${symbol} -P ${OCULAR_EMBED_SCRIPT}
    DEPENDS ${file} ${OCULAR_EMBED_SCRIPT}
    COMMENT "Embedding ${file}"
    VERBATIM)
endfunction()

# ocular_embed_sources(<out_cpp> <namespace> <function> <base_dir> <files...>): embeds
# kernel/shader sources (paths relative to base_dir) with their #include "..." lines
# resolved at build time; see cmake/embed_sources.cmake for the generated API.
set(OCULAR_EMBED_SOURCES_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_sources.cmake)
# ocular_embed_sources(out.cpp namespace function base file... [DEPENDS_ON folder...]):
# the files (paths relative to base) embedded with their #include lines resolved; every
# file in base and in the DEPENDS_ON folders (what the sources include from outside
# base, e.g. gpu/layout/) is a dependency.
function(ocular_embed_sources out_cpp ns fn base)
  cmake_parse_arguments(E "" "" "DEPENDS_ON" ${ARGN})
  set(files ${E_UNPARSED_ARGUMENTS})
  set(deps "")
  foreach(f ${files})
    list(APPEND deps ${base}/${f})
  endforeach()
  # Included files are dependencies too: depend on every file in the folders.
  file(GLOB_RECURSE all_in_base CONFIGURE_DEPENDS ${base}/*)
  foreach(d ${E_DEPENDS_ON})
    file(GLOB_RECURSE in_d CONFIGURE_DEPENDS ${d}/*)
    list(APPEND all_in_base ${in_d})
  endforeach()
  string(REPLACE ";" "|" files_arg "${files}")
  add_custom_command(
    OUTPUT ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} -DNAMESPACE=${ns} -DFUNCTION=${fn} -DBASE=${base}
            "-DFILES=${files_arg}" -P ${OCULAR_EMBED_SOURCES_SCRIPT}
    DEPENDS ${deps} ${all_in_base} ${OCULAR_EMBED_SOURCES_SCRIPT}
    COMMENT "Embedding sources from ${base}"
    VERBATIM)
endfunction()

# ocular_embed_folder(out.cpp namespace function folder glob [DEPENDS_ON folder...]):
# every file of `folder` matching `glob` (e.g. *.cl), looked up by its name in the folder.
function(ocular_embed_folder out_cpp ns fn folder glob)
  file(GLOB files CONFIGURE_DEPENDS RELATIVE ${folder} ${folder}/${glob})
  ocular_embed_sources(${out_cpp} ${ns} ${fn} ${folder} ${files} ${ARGN})
endfunction()
