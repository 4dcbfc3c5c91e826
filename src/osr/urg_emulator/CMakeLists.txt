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
