# One place for the compile settings of every osr target.
set(OSR_SOURCE_ROOT "${CMAKE_CURRENT_LIST_DIR}/..")

function(osr_set_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()
