# The Python module qmcrad (pybind11): python/qmcrad/__init__.py over the extension
# _qmcrad (qmcrad_python.cpp), linked with the four libraries. Built when pybind11 and
# Python's headers are found (Debian: pybind11-dev, python3-dev; numpy at run time:
# python3-numpy). In the build it is build/python/qmcrad (PYTHONPATH=build/python);
# installed, it goes to QMCRAD_PYTHON_DIR under the prefix.
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "qmcrad's Python module is not built: it needs pybind11 and Python's headers "
                 "(apt-get install pybind11-dev python3-dev python3-numpy)")
  set(QMCRAD_PYTHON_BUILT OFF CACHE INTERNAL "")
  return()
endif()
set(QMCRAD_PYTHON_BUILT ON CACHE INTERNAL "")

# Where Python looks under the prefix: Debian's python3 reads /usr/lib/python3/dist-packages
# and /usr/local/lib/python3.X/dist-packages; any other prefix is put on PYTHONPATH.
set(_pyver python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR})
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_pydir lib/python3/dist-packages)
elseif(CMAKE_INSTALL_PREFIX STREQUAL "/usr/local")
  set(_pydir lib/${_pyver}/dist-packages)
else()
  set(_pydir lib/${_pyver}/site-packages)
endif()
set(QMCRAD_PYTHON_DIR ${_pydir} CACHE STRING "Where the Python package qmcrad is installed, under the prefix")

set(_out ${PROJECT_BINARY_DIR}/python/qmcrad)
pybind11_add_module(qmcrad_python MODULE qmcrad_python.cpp)
target_link_libraries(qmcrad_python PRIVATE qmcrad::solver qmcrad::image qmcrad::version qmcrad::warnings)
set_target_properties(qmcrad_python PROPERTIES OUTPUT_NAME _qmcrad LIBRARY_OUTPUT_DIRECTORY ${_out})
# pybind11's headers trip the project's stricter warnings; they are not ours to fix.
target_compile_options(qmcrad_python PRIVATE -Wno-shadow -Wno-conversion -Wno-sign-conversion -Wno-old-style-cast
                       -Wno-double-promotion)
if(BUILD_SHARED_LIBS AND NOT CMAKE_INSTALL_FULL_LIBDIR IN_LIST CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES)
  file(RELATIVE_PATH _lib ${CMAKE_INSTALL_PREFIX}/${QMCRAD_PYTHON_DIR}/qmcrad ${CMAKE_INSTALL_FULL_LIBDIR})
  set_target_properties(qmcrad_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_lib}")
endif()
add_custom_command(TARGET qmcrad_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/qmcrad/__init__.py ${_out}/__init__.py)
install(TARGETS qmcrad_python LIBRARY DESTINATION ${QMCRAD_PYTHON_DIR}/qmcrad COMPONENT python)
install(FILES qmcrad/__init__.py DESTINATION ${QMCRAD_PYTHON_DIR}/qmcrad COMPONENT python)
