add_executable(osr_cli
  main.cpp
  cmd_demo.cpp
  cmd_project.cpp
  head_options.cpp
  cmd_urg.cpp
  cmd_urg_emulator.cpp
  cmd_bench_lrf.cpp
  cmd_scan.cpp
  cmd_eval_scan.cpp
  cmd_bench_scan.cpp)
set_target_properties(osr_cli PROPERTIES OUTPUT_NAME osr)
target_link_libraries(osr_cli PRIVATE osr_eval osr_draw osr_synthetic osr_io osr_geometry osr_lrf CLI11::CLI11
                      nlohmann_json::nlohmann_json opencv_imgcodecs)
target_link_libraries(osr_cli PRIVATE osr_cloud opencv_imgproc)
target_compile_definitions(osr_cli PRIVATE OSR_VERSION="${PROJECT_VERSION}")
osr_set_target_options(osr_cli)
target_link_libraries(osr_cli PRIVATE osr_urg_emulator)
target_sources(osr_cli PRIVATE cmd_sim.cpp cmd_bench_sim.cpp)
target_link_libraries(osr_cli PRIVATE osr_sim)

# Eigenspace bottle detection (issue 5).
target_sources(osr_cli PRIVATE cmd_train.cpp cmd_detect.cpp cmd_eval_detect.cpp
               cmd_bench_detect.cpp)
target_link_libraries(osr_cli PRIVATE osr_vision)

# `osr bench scan`'s baseline, PCL's RANSAC plane segmentation: benchmark-only (make bench).
# Debian 12's PCL config fails on its VTK dependency unless VTK lookup is disabled.
if(OSR_BUILD_PCL_BENCH)
  set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
  find_package(PCL REQUIRED COMPONENTS common segmentation features search kdtree)
  add_library(osr_pcl_baseline STATIC pcl_ransac.cpp)
  target_include_directories(osr_pcl_baseline SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(osr_pcl_baseline PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(osr_pcl_baseline PUBLIC osr_cloud PRIVATE ${PCL_LIBRARIES})
  osr_set_target_options(osr_pcl_baseline)
  target_link_libraries(osr_cli PRIVATE osr_pcl_baseline)
  target_compile_definitions(osr_cli PRIVATE OSR_HAVE_PCL=1)
endif()

# Birchfield–Tomasi stereo (issue 13).
target_sources(osr_cli PRIVATE cmd_stereo.cpp cmd_eval_stereo.cpp cmd_bench_stereo.cpp)
target_link_libraries(osr_cli PRIVATE osr_stereo)

# The litter cascade: proposals and a trained verifier (issue 11).
target_sources(osr_cli PRIVATE cascade_commands.cpp)

# CAMSHIFT tracking and the detect → track loop (issue 12).
target_sources(osr_cli PRIVATE cmd_track.cpp cmd_eval_track.cpp cmd_bench_track.cpp)
target_link_libraries(osr_cli PRIVATE opencv_videoio)

# ROS 1 (issue 17): osr ros, osr record, and bags as input.
if(TARGET osr_ros)
  target_sources(osr_cli PRIVATE cmd_ros.cpp cmd_bench_ros.cpp ros_pipeline.cpp)
  target_link_libraries(osr_cli PRIVATE osr_ros)
  target_compile_definitions(osr_cli PRIVATE OSR_HAVE_ROS=1)
endif()

# Every subcommand includes CLI11 (header-only: each translation unit compiles the whole
# library) and nlohmann-json; building the subcommands in batches compiles them once per
# batch instead of once per file, which halves the tool's share of a fresh build.
set_target_properties(osr_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)

# osr run on the hardware head or emulated devices (issue 16).
target_sources(osr_cli PRIVATE cmd_run.cpp hardware_heads.cpp)
# The Fig. 3 pipeline: osr demo, osr eval pick, osr bench pipeline (issue 14).
target_sources(osr_cli PRIVATE pick_model.cpp cmd_eval_pick.cpp cmd_bench_pipeline.cpp
               replay_body.cpp)
target_link_libraries(osr_cli PRIVATE osr_pipeline)
