# Tests that cross modules or run the osr program.
osr_add_test(cli_test
  SOURCES cli_test.cpp
  DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE OSR_PROGRAM="$<TARGET_FILE:osr_cli>")
add_dependencies(cli_test osr_cli)

osr_add_test(urg_cli_test
  SOURCES urg_cli_test.cpp
  DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(urg_cli_test PRIVATE OSR_PROGRAM="$<TARGET_FILE:osr_cli>")
add_dependencies(urg_cli_test osr_cli)
