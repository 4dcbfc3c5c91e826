osr_add_library(pipeline
  SOURCES
    pipeline_state.cpp
    target_geometry.cpp
    pipeline.cpp
    robot_methods.cpp
    stereo_check.cpp
  DEPS osr_vision osr_stereo osr_cloud osr_robot osr_head osr_lrf osr_geometry)

osr_add_test(pipeline_test
  SOURCES
    pipeline_state_test.cpp
    pipeline_bad_options_test.cpp
    pipeline_test.cpp
    stereo_check_test.cpp
  DEPS osr_pipeline osr_sim)
