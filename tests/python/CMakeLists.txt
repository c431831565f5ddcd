# The Python module against the tools (test_qmcrad.py), when it is built.
if(QMCRAD_PYTHON_BUILT)
  add_test(NAME python.module COMMAND ${Python3_EXECUTABLE} -m unittest -v test_qmcrad
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.module PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;QMCRAD_SEQ=$<TARGET_FILE:qmcrad-seq>;QMCRAD_PREPROCESS=$<TARGET_FILE:qmcrad-preprocess>;QMCRAD_RENDER=$<TARGET_FILE:qmcrad-render>;QMCRAD_DATA=${PROJECT_SOURCE_DIR}/data;QMCRAD_FIXTURES=${PROJECT_SOURCE_DIR}/tests/scene/fixtures;PYTHONDONTWRITEBYTECODE=1")
else()
  qmcrad_skipped_test(python.module "needs the Python module (apt-get install pybind11-dev python3-dev python3-numpy)")
endif()

# examples/python/analytic_table.py reproduces RESULTS.md's first table: its N <= 10^4 rows
# against the committed qmcrad-study CSV, digit for digit.
if(QMCRAD_PYTHON_BUILT)
  add_test(NAME python.example_analytic_table
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/analytic_table.py --max-paths 10000
                   --check ${PROJECT_SOURCE_DIR}/docs/results/analytic/analytic.csv)
  set_tests_properties(python.example_analytic_table PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1"
                       PASS_REGULAR_EXPRESSION "12 of 12 equal")
endif()
