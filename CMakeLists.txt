cmake_minimum_required(VERSION 3.22)
project(mrknee VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The Python module (python/) is a shared object that links the project's static
# libraries, so every object is compiled -fPIC. Given to every translation unit
# alike (not through POSITION_INDEPENDENT_CODE, which gives executables -fPIE),
# so that the one precompiled header matches them all.
add_compile_options(-fPIC)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # base_dir makes the cache shareable between checkouts at different paths (CI
  # clones afresh), and nohashdir keeps the build directory out of the hash of
  # -g builds (the sanitizer build), at the price of a stale compile directory
  # in their debug info; the sloppiness lets ccache cache compiles that use the
  # precompiled header, which it otherwise refuses (ccache manual, "Precompiled headers").
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${CCACHE_PROGRAM})
endif()

option(MRKNEE_TESTS "Build the test suite" ON)
option(MRKNEE_BENCH "Build the benchmarks" ON)
option(MRKNEE_FUZZ "Build the libFuzzer targets in fuzz/ (clang++; see .ci/sanitize)" OFF)

find_package(Simbody REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)

# Warnings for project code only (targets link this).
add_library(mrknee_warnings INTERFACE)
target_compile_options(mrknee_warnings INTERFACE -Wall -Wextra)

# docs/ARCHITECTURE.md, "Platform facts" 1: Simbody's State layout depends on NDEBUG, so every
# translation unit that sees Simbody headers must be compiled with NDEBUG as the
# library was, whatever mrknee's own build type: a mismatch crashes in
# realizeTopology(). Debian's libsimbody-dev was built without NDEBUG (CMake
# build type None, its imported configuration NONE); the Release Simbody that
# ./mrknee.sh builds from Debian's source (-DSimbody_DIR) with it (RELEASE).
# CMake's Release, RelWithDebInfo and MinSizeRel add -DNDEBUG, Debug and None do
# not, so the library's imported configuration says which it is.
# MRKNEE_SIMBODY_NDEBUG=ON/OFF overrides that for a Simbody built otherwise.
get_target_property(_simbody_configs SimTKcommon IMPORTED_CONFIGURATIONS)
set(_simbody_ndebug OFF)
if(_simbody_configs MATCHES "^(RELEASE|RELWITHDEBINFO|MINSIZEREL)(;.*)?$")
  set(_simbody_ndebug ON)
endif()
set(MRKNEE_SIMBODY_NDEBUG AUTO CACHE STRING "Simbody was built with NDEBUG: AUTO (from its imported configuration), ON or OFF")
if(NOT MRKNEE_SIMBODY_NDEBUG STREQUAL "AUTO")
  set(_simbody_ndebug ${MRKNEE_SIMBODY_NDEBUG})
endif()
add_library(mrknee_simbody INTERFACE)
target_link_libraries(mrknee_simbody INTERFACE SimTKsimbody SimTKmath SimTKcommon)
target_include_directories(mrknee_simbody SYSTEM INTERFACE ${Simbody_INCLUDE_DIR})
if(_simbody_ndebug)
  target_compile_options(mrknee_simbody INTERFACE -DNDEBUG)
  set(MRKNEE_SIMBODY_BUILD "NDEBUG")
else()
  target_compile_options(mrknee_simbody INTERFACE -UNDEBUG)
  set(MRKNEE_SIMBODY_BUILD "checked (without NDEBUG)")
endif()
message(STATUS "Simbody ${Simbody_VERSION} from ${Simbody_DIR}: ${MRKNEE_SIMBODY_BUILD} (imported ${_simbody_configs})")
# A Simbody outside the system's directories (the Release build in the cache) is
# found at run time through the RPATH that CMake gives the build tree's programs
# and the Python module; the tests run from there. cmake/install.cmake says how
# an install carries it.

# Simbody.h costs about 2 s a file; one precompiled header shared by every
# Simbody-using target (they must all compile with the same flags).
add_library(mrknee_pch OBJECT cmake/pch_dummy.cpp)
target_link_libraries(mrknee_pch PUBLIC mrknee_simbody Eigen3::Eigen mrknee_warnings)
target_precompile_headers(mrknee_pch PUBLIC <Simbody.h> <Eigen/Dense> <vector> <string> <cmath>)
set_target_properties(mrknee_pch PROPERTIES POSITION_INDEPENDENT_CODE OFF)

function(mrknee_use_pch target)
  target_precompile_headers(${target} REUSE_FROM mrknee_pch)
endfunction()

add_subdirectory(base)
add_subdirectory(geometry)
add_subdirectory(gaits)
add_subdirectory(actuators)
add_subdirectory(controllers)
add_subdirectory(biomech)
add_subdirectory(bound)
add_subdirectory(viz)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(studies)
add_subdirectory(api)
add_subdirectory(cli)
# The example C controller plugin (issue 26), which tests and the README's runs load.
add_subdirectory(examples/plugin)

# Debian's interpreter, whose dist-packages hold Debian's numpy, scipy and pandas
# (a python3 earlier on PATH, e.g. pyenv's, would not see them): the Python
# module is built for it, and the test suite's scripts run on it.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")

if(MRKNEE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MRKNEE_BENCH)
  add_subdirectory(bench)
endif()
if(MRKNEE_FUZZ)
  add_subdirectory(fuzz)
endif()
# The Python module `mrknee` (pybind11 and NumPy from Debian, for Debian's python3).
option(MRKNEE_PYTHON "Build the Python module" ON)
if(MRKNEE_PYTHON)
  add_subdirectory(python)
endif()
# cmake --install and the Debian package (issue 27).
include(cmake/install.cmake)
