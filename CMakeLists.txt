cmake_minimum_required(VERSION 3.22)
project(cellfly VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Minimum-time trajectories for cellular-connected UAVs, with exact verification")

set(CELLFLY_IS_TOP_LEVEL OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(CELLFLY_IS_TOP_LEVEL ON)
endif()

option(CELLFLY_BUILD_TESTS "Build the test suite" ${CELLFLY_IS_TOP_LEVEL})
option(CELLFLY_BUILD_BENCH "Build the benchmarks" ${CELLFLY_IS_TOP_LEVEL})
option(CELLFLY_BUILD_CLI "Build the cellfly command" ON)
option(CELLFLY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CELLFLY_WERROR "Treat warnings as errors on cellfly's own targets" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CellflyTarget)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(geometry)
add_subdirectory(core)
add_subdirectory(verify)
if(CELLFLY_BUILD_CLI)
  add_subdirectory(cli)
endif()
if(CELLFLY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
