# lsm — Local Safety Mapper. Top-level build.
cmake_minimum_required(VERSION 3.20)
project(lsm VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LSM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LSM_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

include(cmake/LsmHelpers.cmake)
include(cmake/LsmDependencies.cmake)

add_subdirectory(libs)
add_subdirectory(apps)

if(LSM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(LSM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
