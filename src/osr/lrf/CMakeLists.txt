osr_add_library(lrf
  SOURCES
    urg_parameters.cpp
  DEPS osr_geometry osr_cloud)

osr_add_test(lrf_test
  SOURCES
    urg_parameters_test.cpp
  DEPS osr_lrf)
