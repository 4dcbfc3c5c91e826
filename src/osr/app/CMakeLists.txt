osr_add_library(app
  SOURCES
    bench_harness.cpp
    geometry_demo.cpp
    scan_eval.cpp
  DEPS osr_geometry osr_lrf osr_cloud osr_head osr_sim opencv_core opencv_imgproc
       nlohmann_json::nlohmann_json)

osr_add_test(app_test
  SOURCES
    bench_harness_test.cpp
    geometry_demo_test.cpp
    scan_eval_test.cpp
  DEPS osr_app osr_io)
