osr_add_library(cloud
  SOURCES
    point_grid.cpp
  DEPS osr_geometry)

osr_add_test(cloud_test
  SOURCES
    point_grid_test.cpp
  DEPS osr_cloud)
