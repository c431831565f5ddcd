# Benchmarks are tools that print tables of ratios against a baseline measured in the
# same run; they are built with the project but never run by the tests.
add_executable(qmcrad-bench-qmc bench_qmc.cpp)
target_link_libraries(qmcrad-bench-qmc PRIVATE qmcrad::qmc CLI11::CLI11 qmcrad::warnings)
