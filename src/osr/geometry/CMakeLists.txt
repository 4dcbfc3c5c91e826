osr_add_library(geometry
  SOURCES
    distortion.cpp
    forward_scan.cpp
    frames.cpp
    head_geometry.cpp
    head_kinematics.cpp
    pinhole_camera.cpp
    rotation.cpp
    stereo_rig.cpp
    transform.cpp
  DEPS osr_core Eigen3::Eigen)

osr_add_test(geometry_test
  SOURCES
    geometry_bad_options_test.cpp
    distortion_test.cpp
    forward_scan_test.cpp
    frames_test.cpp
    head_geometry_test.cpp
    head_kinematics_test.cpp
    pinhole_camera_test.cpp
    rotation_test.cpp
    stereo_rig_test.cpp
    transform_test.cpp
  DEPS osr_geometry)
