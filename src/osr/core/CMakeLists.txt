# The vocabulary every module shares, in namespace osr: the error policy, units, the organised
# point grid with its labels, and the URG-04LX's parameters and beam geometry.
osr_add_library(core
  SOURCES
    error.cpp
    label_colour.cpp
    point_grid.cpp
    urg_parameters.cpp
  DEPS Eigen3::Eigen)

osr_add_test(core_test
  SOURCES
    error_test.cpp
    point_grid_test.cpp
    urg_parameters_test.cpp
  DEPS osr_core)
