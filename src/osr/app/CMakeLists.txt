osr_add_library(app
  SOURCES
    geometry_demo.cpp
  DEPS osr_geometry osr_lrf opencv_core opencv_imgproc)

osr_add_test(app_test
  SOURCES geometry_demo_test.cpp
  DEPS osr_app)
