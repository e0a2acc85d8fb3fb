# Validation harness (ocular validate / compare): arrives with its own issue.
add_library(ocular_validate INTERFACE)  # sources arrive with the validation issue
target_link_libraries(ocular_validate INTERFACE ocular_cpu_ref ocular_gpu)
