set(default_head_yaml "${OSR_SOURCE_ROOT}/config/sensor_head.yaml")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${default_head_yaml}")
file(READ "${default_head_yaml}" OSR_DEFAULT_HEAD_YAML)
configure_file(default_head_config.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/default_head_config.cpp" @ONLY)

osr_add_library(io
  SOURCES
    config_error.cpp
    detail/yaml_reader.cpp
    head_config.cpp
    atomic_file.cpp
    detail/lzf.cpp
    pcd.cpp
    ply.cpp
    point_cloud_file.cpp
    scan_raw.cpp
    output_path.cpp
    read_file.cpp
    "${CMAKE_CURRENT_BINARY_DIR}/default_head_config.cpp"
  DEPS osr_geometry osr_cloud osr_lrf
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json)

osr_add_test(io_test
  SOURCES atomic_file_test.cpp read_file_test.cpp output_path_test.cpp head_config_test.cpp pcd_test.cpp ply_test.cpp scan_raw_test.cpp
    cloud_file_test.cpp
  DEPS osr_io osr_synthetic)

# Eigenspace model file, image folders and Pascal-VOC annotations (issue 5, vision).
target_sources(osr_io PRIVATE eigen_model_file.cpp image_files.cpp template_folder.cpp
               voc_annotation.cpp)
target_link_libraries(osr_io PUBLIC osr_vision opencv_core PRIVATE opencv_imgcodecs
                      tinyxml2::tinyxml2)
# JPEG and PNG checked by their decoders before OpenCV reads them (issue 18): warnings are ours.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
target_sources(osr_io PRIVATE detail/image_check.cpp)
target_link_libraries(osr_io PRIVATE PNG::PNG JPEG::JPEG)
osr_add_test(io_vision_test
  SOURCES eigen_model_file_test.cpp voc_annotation_test.cpp image_files_test.cpp
  DEPS osr_io osr_synthetic)

# The litter cascade's model file (issue 11).
target_sources(osr_io PRIVATE cascade_model_file.cpp)
target_link_libraries(osr_io PRIVATE nlohmann_json::nlohmann_json)
if(OSR_BUILD_TESTS)
  target_sources(io_vision_test PRIVATE cascade_model_file_test.cpp)
endif()

# Frames of a video or an image folder and OTB ground truth (issue 12, tracking).
target_sources(osr_io PRIVATE frame_reader.cpp)
target_link_libraries(osr_io PRIVATE opencv_videoio opencv_imgproc)
if(OSR_BUILD_TESTS)
  target_sources(io_vision_test PRIVATE otb_groundtruth_test.cpp)
endif()

# Fuzz targets of every reader (issue 18): their entry points in the library build, replayed
# with mutations by io_test (the smoke mode `make test` runs); libFuzzer executables with the
# `fuzz` preset (docs/fuzzing.md).
if(OSR_BUILD_TESTS)
  target_sources(io_test PRIVATE fuzz/fuzz_targets.cpp fuzz/fuzz_smoke_test.cpp)
endif()
if(OSR_BUILD_FUZZERS)
  foreach(reader pcd ply scan_raw head_config robot_config eigen_model voc_annotation templates_json)
    add_executable(${reader}_fuzzer fuzz/${reader}_fuzzer.cpp fuzz/fuzz_targets.cpp)
    target_link_libraries(${reader}_fuzzer PRIVATE osr_io)
    target_compile_options(${reader}_fuzzer PRIVATE -fsanitize=fuzzer,address)
    target_link_options(${reader}_fuzzer PRIVATE -fsanitize=fuzzer,address)
    osr_set_target_options(${reader}_fuzzer)
    # Smoke mode: the seeds, then 2 s of fuzzing from them (a copy: the seeds stay as committed).
    add_test(NAME ${reader}_fuzzer_smoke
             COMMAND sh -c "rm -rf \"$1\" && cp -r \"$2\" \"$1\" && \"$3\" -max_total_time=2 -timeout=5 -rss_limit_mb=1024 \"$1\""
                     sh ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus_${reader}
                     ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${reader} $<TARGET_FILE:${reader}_fuzzer>)
  endforeach()
endif()

# The `hardware:` section of the head config: the real head's devices (issue 16).
target_sources(osr_io PRIVATE hardware_config.cpp)
if(OSR_BUILD_TESTS)
  target_sources(io_test PRIVATE hardware_config_test.cpp)
endif()
# The OSR-02 robot configuration (issue 14): config/osr02.yaml, embedded as the default.
set(default_robot_yaml "${OSR_SOURCE_ROOT}/config/osr02.yaml")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${default_robot_yaml}")
file(READ "${default_robot_yaml}" OSR_DEFAULT_ROBOT_YAML)
configure_file(default_robot_config.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/default_robot_config.cpp"
               @ONLY)
target_sources(osr_io PRIVATE robot_config.cpp "${CMAKE_CURRENT_BINARY_DIR}/default_robot_config.cpp")
target_link_libraries(osr_io PUBLIC osr_robot)
if(OSR_BUILD_TESTS)
  target_sources(io_test PRIVATE robot_config_test.cpp)
endif()
