cmake_minimum_required(VERSION 3.18)
project(arisim VERSION 0.1.0 LANGUAGES C CXX)

# C++17: Simbody 3.7's headers fail to compile under C++20 with GCC 12.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Simbody CONFIG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # JSON output (src/json)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)  # FFTs of the PSDs (src/analysis/fft.cpp)
find_package(GTest REQUIRED)
find_package(MPI COMPONENTS CXX)  # optional: arisim sweep over MPI ranks (src/study)
find_package(SUNDIALS CONFIG COMPONENTS cvode arkode nvecserial sunlinsoldense sunmatrixdense)

# --- Trap 1: Debian's libSimTK* were built without NDEBUG, and StateImpl.h
# changes class layout under it.  Every translation unit that sees Simbody
# headers links this target, which removes NDEBUG again (CMake's Release adds it).
add_library(arisim_simbody INTERFACE)
target_link_libraries(arisim_simbody INTERFACE SimTKsimbody SimTKmath SimTKcommon)
target_compile_options(arisim_simbody INTERFACE -UNDEBUG)
target_compile_definitions(arisim_simbody INTERFACE EIGEN_NO_DEBUG)

# Warnings for our own code only.
add_library(arisim_warnings INTERFACE)
target_compile_options(arisim_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter)

# Version and git commit, baked in at configure time.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE ARISIM_GIT_COMMIT
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ARISIM_GIT_COMMIT)
  set(ARISIM_GIT_COMMIT "unknown")
endif()
configure_file(cmake/version.hpp.in ${CMAKE_BINARY_DIR}/generated/arisim/version.hpp @ONLY)

add_subdirectory(src)
add_subdirectory(examples)  # build/examples/embed: the simulator embedded through arisim/arisim.hpp
add_subdirectory(python)    # build/python/arisim: the Python package (docs/python.md)

# libFuzzer targets for the scenario parser and the CSV reader (clang only, off by default).
option(ARISIM_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang++)" OFF)
if(ARISIM_FUZZ)
  add_subdirectory(fuzz)
endif()

enable_testing()
# README, docs, scenarios and --help sources cite nothing outside the clone (docs/references.md)
add_test(NAME docs.standalone COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check_docs.sh ${CMAKE_SOURCE_DIR})
add_subdirectory(tests)

find_package(benchmark QUIET)
if(benchmark_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
include(cmake/plot_python.cmake)  # the Python that `arisim plot` runs python/arisim/plot.py with
