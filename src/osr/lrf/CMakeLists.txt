osr_add_library(lrf
  SOURCES
    scan_queue.cpp
    scip_codec.cpp
    serial_port.cpp
    tilt_assembly.cpp
    urg_driver.cpp
  DEPS osr_core osr_geometry)

osr_add_test(lrf_test
  SOURCES
    lrf_bad_options_test.cpp
    scan_queue_test.cpp
    scip_codec_test.cpp
    serial_port_test.cpp
    tilt_assembly_test.cpp
    urg_driver_test.cpp
  DEPS osr_lrf)

# libFuzzer target of the frame parser (preset `fuzz`: clang, the library built with
# -fsanitize=fuzzer-no-link,address). `scip_frame_fuzzer_corpus` runs it once over the seeds.
if(OSR_BUILD_FUZZERS)
  add_executable(scip_frame_fuzzer scip_frame_fuzzer.cpp)
  target_link_libraries(scip_frame_fuzzer PRIVATE osr_lrf)
  target_compile_options(scip_frame_fuzzer PRIVATE -fsanitize=fuzzer,address)
  target_link_options(scip_frame_fuzzer PRIVATE -fsanitize=fuzzer,address)
  osr_set_target_options(scip_frame_fuzzer)
  add_test(NAME scip_frame_fuzzer_corpus
           COMMAND scip_frame_fuzzer -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus)
endif()
