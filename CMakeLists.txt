cmake_minimum_required(VERSION 3.25)
project(osr VERSION 0.1.0 DESCRIPTION "Sensor head software for an outdoor litter-picking robot"
        LANGUAGES CXX)

option(OSR_BUILD_TESTS "Build the unit and integration tests" ON)
option(OSR_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(OSR_BUILD_PCL_BENCH "Build PCL's RANSAC as the baseline of osr bench scan (needs libpcl-dev)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(OsrTarget)
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
if(OSR_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()

add_subdirectory(src/osr/geometry)
add_subdirectory(src/osr/cloud)
add_subdirectory(src/osr/lrf)
add_subdirectory(src/osr/io)
add_subdirectory(src/osr/app)
add_subdirectory(tools/osr)
if(OSR_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# osr::osr: everything a C++ user links.
add_library(osr INTERFACE)
add_library(osr::osr ALIAS osr)
target_link_libraries(osr INTERFACE osr_geometry osr_cloud osr_lrf osr_io osr_app)

include(OsrInstall)
