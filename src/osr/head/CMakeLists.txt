osr_add_library(head
  SOURCES
    sensor_head.cpp
  DEPS osr_geometry osr_lrf opencv_core)
