# A project of a user's: links osr from an installed prefix with find_package(osr).
cmake_minimum_required(VERSION 3.25)
project(osr_consumer LANGUAGES CXX)
find_package(osr 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE osr::osr)
