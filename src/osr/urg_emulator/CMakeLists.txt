osr_add_library(urg_emulator
  SOURCES
    pty_emulator.cpp
    simulated_scene_source.cpp
    urg_protocol.cpp
  DEPS osr_lrf osr_sim)

osr_add_test(urg_emulator_test
  SOURCES
    urg_emulator_bad_options_test.cpp
    pty_emulator_test.cpp
    simulated_scene_source_test.cpp
    urg_protocol_test.cpp
  DEPS osr_urg_emulator osr_synthetic)

# The stepper board's emulator and every head device emulated together (issue 16).
target_sources(osr_urg_emulator PRIVATE pty.cpp detail/fault_list.cpp stepper_board.cpp motor_emulator.cpp
               emulated_head.cpp)
target_link_libraries(osr_urg_emulator PUBLIC osr_head PRIVATE opencv_imgcodecs)
if(OSR_BUILD_TESTS)
  target_sources(urg_emulator_test PRIVATE stepper_board_test.cpp emulated_head_test.cpp)
endif()
