# Tests that cross modules or run the osr program.
osr_add_test(cli_test
  SOURCES cli_test.cpp stereo_cli_test.cpp
  DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE OSR_PROGRAM="$<TARGET_FILE:osr_cli>")
add_dependencies(cli_test osr_cli)

osr_add_test(urg_cli_test
  SOURCES urg_cli_test.cpp
  DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(urg_cli_test PRIVATE OSR_PROGRAM="$<TARGET_FILE:osr_cli>")
add_dependencies(urg_cli_test osr_cli)

# find_package(osr) after cmake --install; sanitizer builds skip it (the consumer would need
# the same sanitizer flags).
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME install_test
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
                   ${OSR_SOURCE_ROOT} ${CMAKE_CURRENT_BINARY_DIR}/install_test)
  set_tests_properties(install_test PROPERTIES TIMEOUT 300)
endif()

osr_add_test(sim_cli_test
  SOURCES sim_cli_test.cpp
  DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(sim_cli_test PRIVATE OSR_PROGRAM="$<TARGET_FILE:osr_cli>")
add_dependencies(sim_cli_test osr_cli)

# osr train / detect / eval detect (issue 5).
osr_add_test(cli_vision_test
  SOURCES cli_vision_test.cpp
  DEPS osr_vision osr_synthetic nlohmann_json::nlohmann_json opencv_imgcodecs)
target_compile_definitions(cli_vision_test PRIVATE OSR_PROGRAM="$<TARGET_FILE:osr_cli>")
add_dependencies(cli_vision_test osr_cli)
osr_add_test(scan_cli_test
  SOURCES scan_cli_test.cpp
  DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(scan_cli_test PRIVATE OSR_PROGRAM="$<TARGET_FILE:osr_cli>")
add_dependencies(scan_cli_test osr_cli)

# osr demo --replay's robot body (tools/osr, issue 17).
osr_add_test(replay_body_test
  SOURCES replay_body_test.cpp ${OSR_SOURCE_ROOT}/tools/osr/replay_body.cpp
  DEPS osr_robot osr_head osr_io)
target_include_directories(replay_body_test PRIVATE ${OSR_SOURCE_ROOT}/tools/osr)

# osr ros --pipeline's state lines and markers (tools/osr, issue 17).
if(TARGET osr_ros)
  osr_add_test(ros_pipeline_test
    SOURCES ros_pipeline_test.cpp ${OSR_SOURCE_ROOT}/tools/osr/ros_pipeline.cpp
    DEPS osr_pipeline osr_io nlohmann_json::nlohmann_json)
  target_include_directories(ros_pipeline_test PRIVATE ${OSR_SOURCE_ROOT}/tools/osr)
endif()
