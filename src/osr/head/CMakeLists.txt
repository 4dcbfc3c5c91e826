osr_add_library(head
  SOURCES
    sensor_head.cpp
  DEPS osr_geometry osr_lrf opencv_core)

osr_add_test(head_test SOURCES sensor_head_test.cpp DEPS osr_head)
