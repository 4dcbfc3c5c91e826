osr_add_library(sim
  SOURCES
    camera_renderer.cpp
    detail/appearance.cpp
    litter_catalog.cpp
    litter_wear.cpp
    lrf_simulator.cpp
    pedestrian_avoidance.cpp
    ray_cast.cpp
    scene.cpp
    sequence.cpp
    simulated_head.cpp
    simulated_robot.cpp
    templates.cpp
    truth.cpp
  DEPS osr_geometry osr_lrf osr_cloud osr_head osr_robot opencv_core opencv_imgproc
       nlohmann_json::nlohmann_json)

osr_add_test(sim_test
  SOURCES
    sim_bad_options_test.cpp
    camera_renderer_test.cpp
    litter_wear_test.cpp
    lrf_simulator_test.cpp
    ray_cast_test.cpp
    scene_test.cpp
    sequence_test.cpp
    simulated_head_test.cpp
    simulated_robot_test.cpp
    templates_test.cpp
    truth_test.cpp
  DEPS osr_sim osr_io)
