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
# The libraries static (the default: the tools as fast as one program) or shared (a
# package for others to link needs nothing but them then). Either way they install as one
# CMake package (cmake/QmcradInstall.cmake).
option(BUILD_SHARED_LIBS "Build the four libraries as shared libraries" OFF)
option(QMCRAD_FUZZ "libFuzzer harnesses of the readers under ASan and UBSan (needs clang; fuzz/)" OFF)
if(QMCRAD_FUZZ)
  # Every object instrumented for coverage and the sanitizers; the harnesses add libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(QmcradWarnings)
# Installed tools find shared libraries beside them wherever the prefix is moved ($ORIGIN),
# unless the library directory is the system's own (a Debian package: no RPATH there).
if(BUILD_SHARED_LIBS AND NOT CMAKE_INSTALL_FULL_LIBDIR IN_LIST CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES)
  file(RELATIVE_PATH _lib_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
  set(CMAKE_INSTALL_RPATH "$ORIGIN/${_lib_from_bin}")
endif()

# Debian's python3 (whose python3-numpy the module and the tests use), not another one
# first on PATH; -DPython3_EXECUTABLE=... chooses any other.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python 3 interpreter")
endif()
option(QMCRAD_PYTHON "Build the Python module qmcrad when pybind11 is found (python/)" ON)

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

# qmcrad/version.hpp, from the project's VERSION: qmcrad::version (header only).
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/qmcrad/version.hpp @ONLY)
add_library(qmcrad_version INTERFACE)
add_library(qmcrad::version ALIAS qmcrad_version)
target_include_directories(qmcrad_version INTERFACE $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

add_subdirectory(libqmc)
add_subdirectory(libscene)
add_subdirectory(libimage)
add_subdirectory(libsolver)
add_subdirectory(apps)
if(QMCRAD_PYTHON)
  add_subdirectory(python)
endif()

include(QmcradInstall)
include(QmcradDocs)
include(QmcradPackage)

if(QMCRAD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(QMCRAD_BUILD_TESTS OR QMCRAD_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()
if(QMCRAD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
