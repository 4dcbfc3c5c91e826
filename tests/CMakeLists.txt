# Tests that cross modules or run the osr program.
osr_add_test(cli_test
  SOURCES cli_test.cpp
  DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE OSR_PROGRAM="$<TARGET_FILE:osr_cli>")
add_dependencies(cli_test osr_cli)

# osr train / detect / eval detect (issue 5).
osr_add_test(cli_vision_test
  SOURCES cli_vision_test.cpp
  DEPS osr_vision nlohmann_json::nlohmann_json opencv_imgcodecs)
target_compile_definitions(cli_vision_test PRIVATE OSR_PROGRAM="$<TARGET_FILE:osr_cli>")
add_dependencies(cli_vision_test osr_cli)
