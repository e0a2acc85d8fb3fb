add_library(ocular_report STATIC aov_images.cpp html_report.cpp metrics_json.cpp png_data_uri.cpp trade_plot.cpp
  trajectory_summary.cpp html_scene_json.cpp)
target_link_libraries(ocular_report PUBLIC ocular_metrics nlohmann_json::nlohmann_json PRIVATE PkgConfig::OIIO)
