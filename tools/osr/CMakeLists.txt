add_executable(osr_cli
  main.cpp
  cmd_demo.cpp
  cmd_project.cpp
  head_options.cpp
  cmd_urg.cpp
  cmd_urg_emulator.cpp
  cmd_bench_lrf.cpp)
set_target_properties(osr_cli PROPERTIES OUTPUT_NAME osr)
target_link_libraries(osr_cli PRIVATE osr_app osr_io osr_geometry osr_lrf CLI11::CLI11
                      nlohmann_json::nlohmann_json opencv_imgcodecs)
target_compile_definitions(osr_cli PRIVATE OSR_VERSION="${PROJECT_VERSION}")
osr_set_target_options(osr_cli)
target_link_libraries(osr_cli PRIVATE osr_urg_emulator)
target_sources(osr_cli PRIVATE cmd_sim.cpp cmd_bench_sim.cpp)
target_link_libraries(osr_cli PRIVATE osr_sim)

# Eigenspace bottle detection (issue 5).
target_sources(osr_cli PRIVATE cmd_train.cpp cmd_detect.cpp cmd_eval_detect.cpp
               cmd_bench_detect.cpp template_sources.cpp)
target_link_libraries(osr_cli PRIVATE osr_vision ${OSR_FFTW3F_LIBRARY} Threads::Threads)
target_include_directories(osr_cli PRIVATE ${OSR_FFTW3_INCLUDE_DIR})
