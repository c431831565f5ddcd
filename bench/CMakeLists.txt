# Benchmarks are tools that print tables of ratios against a baseline measured in the
# same run; they are built with the project but never run by the tests.
find_package(embree 3.13 REQUIRED)  # the ceiling casts plain Embree rays (ceiling.hpp)
add_executable(qmcrad-bench-qmc bench_qmc.cpp)
target_link_libraries(qmcrad-bench-qmc PRIVATE qmcrad::qmc CLI11::CLI11 qmcrad::warnings)

add_executable(qmcrad-bench-rays bench_rays.cpp)
target_link_libraries(qmcrad-bench-rays PRIVATE qmcrad::scene CLI11::CLI11 qmcrad::warnings)
target_compile_definitions(qmcrad-bench-rays PRIVATE QMCRAD_DEFAULT_DATA="${PROJECT_SOURCE_DIR}/data")

add_executable(qmcrad-bench-particle bench_particle.cpp)
target_link_libraries(qmcrad-bench-particle PRIVATE qmcrad::solver qmcrad::scene qmcrad::qmc embree CLI11::CLI11 qmcrad::warnings)
target_compile_definitions(qmcrad-bench-particle PRIVATE QMCRAD_DEFAULT_DATA="${PROJECT_SOURCE_DIR}/data")

add_executable(qmcrad-bench-render bench_render.cpp)
target_link_libraries(qmcrad-bench-render PRIVATE qmcrad::solver qmcrad::scene qmcrad::qmc embree CLI11::CLI11 qmcrad::warnings)
target_compile_definitions(qmcrad-bench-render PRIVATE QMCRAD_DEFAULT_DATA="${PROJECT_SOURCE_DIR}/data")

# The 4 x 4 furnace cube's error for each layout of the quasi-random numbers (per path, per
# element as RenderPark's, array-RQMC), cast analytically: docs/RESULTS.md section 7.
add_executable(qmcrad-bench-local-walks bench_local_walks.cpp)
target_link_libraries(qmcrad-bench-local-walks PRIVATE qmcrad::qmc CLI11::CLI11 qmcrad::warnings)
