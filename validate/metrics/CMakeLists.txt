add_library(ocular_metrics STATIC expectations.cpp flip.cpp image_metrics.cpp)
target_link_libraries(ocular_metrics PUBLIC ocular_render)
