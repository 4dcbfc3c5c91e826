# Stereo measurement (ALGORITHMS.md §8): Birchfield–Tomasi matching, rectification, depth and
# the target's 3-D position.
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)

osr_add_library(stereo
  SOURCES
    bt_cost.cpp
    bt_matcher.cpp
    depth.cpp
    disparity_metrics.cpp
    rectification.cpp
    reliability_filter.cpp
    scanline_dp.cpp
    subpixel.cpp
    target_position.cpp
  DEPS osr_core osr_geometry Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d
  PRIVATE_DEPS Threads::Threads)

osr_add_test(stereo_test
  SOURCES
    bt_cost_test.cpp
    bt_matcher_test.cpp
    rectification_test.cpp
    scanline_dp_test.cpp
    scanline_reference.cpp
    stereo_bad_options_test.cpp
    subpixel_test.cpp
    stereo_test_util.cpp
    target_position_test.cpp
  DEPS osr_stereo osr_sim osr_io)
