osr_add_library(lrf
  SOURCES
    scip_codec.cpp
    serial_port.cpp
    tilt_assembly.cpp
    urg_driver.cpp
    urg_parameters.cpp
  DEPS osr_geometry osr_cloud)

osr_add_test(lrf_test
  SOURCES
    scip_codec_test.cpp
    tilt_assembly_test.cpp
    urg_parameters_test.cpp
  DEPS osr_lrf)
