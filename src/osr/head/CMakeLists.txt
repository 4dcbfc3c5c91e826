osr_add_library(head
  SOURCES
    sensor_head.cpp
  DEPS osr_geometry osr_lrf opencv_core)

# The hardware head (issue 16): cameras, the stepper board, the URG, and `osr run`'s loop.
target_sources(osr_head PRIVATE camera.cpp hardware_fault.cpp hardware_head.cpp head_run.cpp
               motor_protocol.cpp serial_motor_controller.cpp stereo_camera.cpp)
target_link_libraries(osr_head PRIVATE opencv_videoio opencv_imgcodecs opencv_imgproc)

osr_add_test(head_test SOURCES sensor_head_test.cpp motor_protocol_test.cpp head_bad_options_test.cpp
             stereo_camera_test.cpp DEPS osr_head)
