osr_add_library(robot
  SOURCES
    approach_controller.cpp
    arm_kinematics.cpp
    body_frames.cpp
    grasp_plan.cpp
    grasp_sort_safety.cpp
    hand_eye_servo.cpp
    pose2d.cpp
    robot_config.cpp
  DEPS osr_core osr_geometry Eigen3::Eigen opencv_core)

osr_add_test(robot_test
  SOURCES
    robot_bad_options_test.cpp
    approach_controller_test.cpp
    arm_kinematics_test.cpp
    body_frames_test.cpp
    grasp_plan_test.cpp
    grasp_sort_safety_test.cpp
    hand_eye_servo_test.cpp
    pose2d_test.cpp
    robot_config_test.cpp
  DEPS osr_robot)
