# One place for the compile settings of every osr target.
set(OSR_SOURCE_ROOT "${CMAKE_CURRENT_LIST_DIR}/..")

# A fresh build (CI builds everything twice, on two cores) spends most of its time compiling the
# same headers and templates (GoogleTest, OpenCV, Eigen, nlohmann-json) once per source file.
# Unity builds compile each target's sources in batches, so those are compiled once per batch.
# A source that cannot share a batch sets SKIP_UNITY_BUILD_INCLUSION in its module's CMakeLists.
option(OSR_UNITY_BUILD "Compile each osr target's sources in batches (faster fresh builds)" ON)
set(OSR_UNITY_BATCH_SIZE 8 CACHE STRING "Sources per batch when OSR_UNITY_BUILD is on")

# lld links the many test programs several times faster than ld.bfd (most of all with the
# sanitizer build's debug info).
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=lld OSR_HAVE_LLD)
option(OSR_USE_LLD "Link with lld when the compiler can" ON)
if(OSR_USE_LLD AND OSR_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

function(osr_set_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  if(OSR_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON
                          UNITY_BUILD_BATCH_SIZE ${OSR_UNITY_BATCH_SIZE})
  endif()
endfunction()

# osr_add_library(NAME module SOURCES ... DEPS ...): the library osr_<module>, exported as
# osr::<module>, with include root src/ so headers read #include "osr/<module>/x.hpp".
function(osr_add_library module)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target osr_${module})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(osr::${module} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${module})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${OSR_SOURCE_ROOT}/src>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  osr_set_target_options(${target})
  set_property(GLOBAL APPEND PROPERTY OSR_LIBRARIES ${target})
endfunction()

# osr_add_test(NAME name SOURCES ... DEPS ...): a GoogleTest program registered with ctest.
function(osr_add_test name)
  if(NOT OSR_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    OSR_SOURCE_DIR="${OSR_SOURCE_ROOT}" OSR_SHARED_DIR="${OSR_SOURCE_ROOT}/../shared")
  osr_set_target_options(${name})
  # A test program's own code (fixtures, assertions) gains nothing from -O3 but costs compile
  # time; the libraries it tests keep the build type's optimisation.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()
