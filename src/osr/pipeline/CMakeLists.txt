osr_add_library(pipeline
  SOURCES
    pipeline_state.cpp
    target_geometry.cpp
    pipeline.cpp
  DEPS osr_vision osr_stereo osr_cloud osr_head osr_lrf osr_geometry)
if(TARGET osr_robot)
  target_link_libraries(osr_pipeline PUBLIC osr_robot)
endif()

osr_add_test(pipeline_test
  SOURCES
    pipeline_state_test.cpp
    pipeline_bad_options_test.cpp
    pipeline_test.cpp
  DEPS osr_pipeline osr_sim)
