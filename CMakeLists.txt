cmake_minimum_required(VERSION 3.25)
project(qmcrad VERSION 0.1.0 LANGUAGES CXX)

# C++20: g++ 12 serves it well (std::span, concepts, <bit>).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(QMCRAD_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(QMCRAD_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(QMCRAD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(QMCRAD_BUILD_BENCH "Build the benchmarks" ON)
option(QMCRAD_MPI "Distributed particle pass with MPI (qmcrad-preprocess under mpirun)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(QmcradWarnings)

find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
# MPI for the distributed particle pass (apps/qmcrad-preprocess/distributed.hpp).
set(QMCRAD_HAVE_MPI OFF)
if(QMCRAD_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(QMCRAD_HAVE_MPI ON)
  else()
    message(WARNING "QMCRAD_MPI is on but no MPI was found: qmcrad-preprocess runs as one process "
                    "(apt-get install libopenmpi-dev openmpi-bin)")
  endif()
endif()

add_subdirectory(libqmc)
add_subdirectory(libscene)
add_subdirectory(libimage)
add_subdirectory(libsolver)
add_subdirectory(apps)

if(QMCRAD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(QMCRAD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
