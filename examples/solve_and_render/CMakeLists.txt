# A program of your own over an installed qmcrad:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<qmcrad's prefix> && cmake --build build
#   build/solve_and_render SCENE OUT.exr [PATHS] [SPP]
cmake_minimum_required(VERSION 3.25)
project(solve_and_render LANGUAGES CXX)

find_package(qmcrad 0.1 CONFIG REQUIRED)

add_executable(solve_and_render main.cpp)
# qmcrad::solver brings qmcrad::qmc and qmcrad::scene; qmcrad::image writes the file.
target_link_libraries(solve_and_render PRIVATE qmcrad::solver qmcrad::image)
