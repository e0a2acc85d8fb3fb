# Validation harness (ocular validate / compare): arrives with its own issue.
add_library(ocular_validate INTERFACE)
target_link_libraries(ocular_validate INTERFACE ocular_cpu_ref ocular_gpu)
