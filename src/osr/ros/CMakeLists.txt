# osr on ROS 1 (issue 17, docs/ros.md): optional; the core never depends on it. Debian 12's ROS
# packages: see osr_ros_deps in the top CMakeLists.txt.
#
# ROS 1's message headers use std::allocator<void>::rebind, which C++20 removed, so the bridge
# compiles as C++17. It takes the osr libraries' include path and links them, but not their
# C++20 requirement ($<LINK_ONLY:…> passes no usage requirements); its public headers
# (stream_options, bag_record, bag_reader, bag_head, ros_node) include no ROS header, so C++20 code
# (tools/osr) includes them. The osr headers it includes are C++17-clean for that reason.
set(osr_ros_osr_deps osr_head osr_lrf osr_cloud osr_io osr_geometry osr_core)

function(osr_ros_cxx17 target)
  set_target_properties(${target} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                        CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_include_directories(${target} SYSTEM PRIVATE
    $<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES> ${OpenCV_INCLUDE_DIRS})
endfunction()

add_library(osr_ros STATIC
  ros_messages.cpp
  observed_head.cpp
  message_observer.cpp
  head_stream.cpp
  bag_writer.cpp
  bag_reader.cpp
  bag_record.cpp
  bag_head.cpp
  ros_node.cpp
  local_master.cpp
  bridge_bench.cpp
  message_memory.cpp)
add_library(osr::ros ALIAS osr_ros)
set_target_properties(osr_ros PROPERTIES EXPORT_NAME ros)
target_include_directories(osr_ros PUBLIC
  $<BUILD_INTERFACE:${OSR_SOURCE_ROOT}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
osr_ros_cxx17(osr_ros)
foreach(dep ${osr_ros_osr_deps})
  target_link_libraries(osr_ros PUBLIC $<LINK_ONLY:${dep}>)
endforeach()
target_link_libraries(osr_ros PUBLIC $<LINK_ONLY:osr_ros_deps> opencv_core PRIVATE opencv_imgproc)
target_link_libraries(osr_ros PRIVATE $<BUILD_INTERFACE:osr_ros_deps>)
set_property(GLOBAL APPEND PROPERTY OSR_LIBRARIES osr_ros)

if(OSR_BUILD_TESTS)
  add_executable(ros_test ros_messages_test.cpp bag_test.cpp node_test.cpp bag_head_test.cpp
                          replay_demo_test.cpp)
  osr_ros_cxx17(ros_test)
  target_link_libraries(ros_test PRIVATE osr_ros $<LINK_ONLY:osr_sim> $<LINK_ONLY:osr_ros_deps>
                        nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  # The tests write bags of their own (rosbag, pluginlib) as well as subscribe (roscpp).
  target_include_directories(ros_test SYSTEM PRIVATE
                             $<TARGET_PROPERTY:osr_ros_deps,INTERFACE_INCLUDE_DIRECTORIES>)
  # node_test runs the osr program against a master of its own.
  target_compile_definitions(ros_test PRIVATE OSR_PROGRAM="$<TARGET_FILE:osr_cli>"
                             OSR_SOURCE_DIR="${OSR_SOURCE_ROOT}")
  add_dependencies(ros_test osr_cli)
  gtest_discover_tests(ros_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
