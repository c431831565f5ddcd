include(GoogleTest)

# qmcrad_test(NAME SOURCES... LINKS ...): one GoogleTest executable per library area.
function(qmcrad_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINKS} GTest::gtest GTest::gtest_main qmcrad::warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

qmcrad_test(qmc_tests
  SOURCES
    qmc/radical_inverse_test.cpp
    qmc/sequence_test.cpp
    qmc/net_test.cpp
    qmc/generators_test.cpp
    qmc/discrepancy_test.cpp
  LINKS qmcrad::qmc Boost::headers)

add_subdirectory(apps)
