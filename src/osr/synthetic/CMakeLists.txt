# Test-scene generators with known truth: the geometric URG tilt-scan model, synthetic bottle
# templates and frames, the emulator's synthetic room. Tests, `osr eval` and `osr bench` use
# them; they are not part of the production library osr::osr.
osr_add_library(synthetic
  SOURCES
    synthetic_bottles.cpp
    synthetic_room.cpp
    synthetic_scene.cpp
  DEPS osr_core osr_geometry osr_urg_emulator opencv_core opencv_imgproc)

osr_add_test(synthetic_test
  SOURCES
    synthetic_room_test.cpp
    synthetic_scene_test.cpp
  DEPS osr_synthetic osr_cloud)
