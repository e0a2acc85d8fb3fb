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
