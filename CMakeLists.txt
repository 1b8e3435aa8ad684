cmake_minimum_required(VERSION 3.25)
project(tabvbench VERSION 0.1.0 LANGUAGES CXX C)

# Release by default: CI and users time whole episodes.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

option(TABV_BUILD_TESTS "Build unit tests and benchmarks" ON)
option(TABV_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; scripts/fuzz.sh)" OFF)

# Library CMake names measured on Debian 12: ../shared/notes/dependencies.md
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(octomap REQUIRED)
find_package(CGAL REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(PNG REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

# The build's identity, recorded in every manifest (CONTRACTS.md, sweep).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE TABV_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TABV_GIT_COMMIT)
  set(TABV_GIT_COMMIT "unknown")
endif()

# Warnings for our own code only.
function(tabv_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-deprecated-copy -Wno-missing-field-initializers)
endfunction()

# One library per top-level folder (ARCHITECTURE.md). Dependencies point one way:
# harness -> {algorithms, vehicle, scenarios}; vehicle -> scenarios; algorithms -> vehicle/model.hpp only.
add_subdirectory(scenarios)
add_subdirectory(vehicle)
add_subdirectory(algorithms)
add_subdirectory(harness)

if(TABV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(TABV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests)
endif()
