add_executable(osr_cli
  main.cpp
  cmd_demo.cpp
  cmd_project.cpp
  head_options.cpp
  cmd_scan.cpp
  cmd_eval_scan.cpp
  scan_render.cpp)
set_target_properties(osr_cli PROPERTIES OUTPUT_NAME osr)
target_link_libraries(osr_cli PRIVATE osr_app osr_io osr_geometry osr_lrf CLI11::CLI11
                      nlohmann_json::nlohmann_json opencv_imgcodecs)
target_link_libraries(osr_cli PRIVATE osr_cloud opencv_imgproc)
target_compile_definitions(osr_cli PRIVATE OSR_VERSION="${PROJECT_VERSION}")
osr_set_target_options(osr_cli)
