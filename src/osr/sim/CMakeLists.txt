osr_add_library(sim
  SOURCES
    camera_renderer.cpp
    detail/appearance.cpp
    litter_catalog.cpp
    lrf_simulator.cpp
    ray_cast.cpp
    scene.cpp
    simulated_head.cpp
    truth.cpp
  DEPS osr_geometry osr_lrf osr_cloud osr_head opencv_core opencv_imgproc
       nlohmann_json::nlohmann_json)
