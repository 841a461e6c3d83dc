cmake_minimum_required(VERSION 3.25)

project(SplineCell
  VERSION 0.1.0
  DESCRIPTION "Robotic splined shaft-hole assembly: sensor calibration, simulated and serial cell, learning"
  HOMEPAGE_URL "https://splinecell.invalid"
  LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release or Debug)" FORCE)
endif()

option(SPLINECELL_WERROR "Treat warnings in SplineCell's own code as errors" ON)
option(SPLINECELL_BUILD_TESTS "Build the tests" ON)
option(SPLINECELL_BUILD_UI_TESTS "Build the widget tests (off for builds that run only unit, integration and fault tests)" ON)
option(SPLINECELL_COMPRESS_DEBUG_INFO "Compress the debug sections of SplineCell's objects and programs (-gz)" ON)
option(SPLINECELL_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
option(SPLINECELL_BUILD_BENCHMARKS "Build the Google Benchmark programs (label 'bench', not in the default ctest run)" ON)
set(SPLINECELL_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. 'address,undefined' or 'thread' (not both)")

include(GNUInstallDirs)
include(cmake/SplineCellTargets.cmake)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts SerialPort Sql Svg Test)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The experience store binds its per-assembly rows on the handle under the Qt connection.
find_package(SQLite3 REQUIRED)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

configure_file(cmake/Version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/splinecell/Version.h @ONLY)

add_subdirectory(calibration)
add_subdirectory(core)
add_subdirectory(resources)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(packaging)

if(SPLINECELL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPLINECELL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
