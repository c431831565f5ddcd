# The installed package as a program elsewhere meets it.
#  - Every public header compiles alone (an object per header, built with the tests), and
#    includes only the standard library and qmcrad's own headers (package.public_includes).
#  - package.consumer: the build installed into a fresh prefix; examples/solve_and_render
#    configured against it (find_package) and built with pkg-config too; both programs and
#    the installed tools run on the Cornell box: the images must be identical. The
#    installed Python module imports from the prefix and renders the same image.

file(GLOB_RECURSE _headers RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lib*/include/qmcrad/*.hpp)
set(_sources)
foreach(h ${_headers})
  string(REGEX REPLACE "^lib[a-z]+/include/" "" inc ${h})
  string(MAKE_C_IDENTIFIER ${inc} id)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.cpp)
  file(CONFIGURE OUTPUT ${src} CONTENT "#include \"${inc}\"  // alone: it must bring what it uses\n")
  list(APPEND _sources ${src})
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/headers/qmcrad_version_hpp.cpp CONTENT "#include \"qmcrad/version.hpp\"\n")
add_library(qmcrad_headers_alone OBJECT ${_sources} ${CMAKE_CURRENT_BINARY_DIR}/headers/qmcrad_version_hpp.cpp)
# Only the four libraries' include directories (their usage requirements), nothing private.
target_include_directories(qmcrad_headers_alone PRIVATE
  $<TARGET_PROPERTY:qmcrad::qmc,INTERFACE_INCLUDE_DIRECTORIES> $<TARGET_PROPERTY:qmcrad::scene,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:qmcrad::solver,INTERFACE_INCLUDE_DIRECTORIES> $<TARGET_PROPERTY:qmcrad::image,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:qmcrad::version,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(qmcrad_headers_alone PRIVATE qmcrad::warnings)

add_test(NAME package.public_includes COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)

find_package(PkgConfig QUIET)
add_test(NAME package.consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
          -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER} -DPKG_CONFIG=${PKG_CONFIG_EXECUTABLE}
          -DPYTHON=$<$<BOOL:${QMCRAD_PYTHON_BUILT}>:${Python3_EXECUTABLE}> -DPYTHON_DIR=${QMCRAD_PYTHON_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_consumer.cmake)
# It installs the whole build: alone, so that no other test's outputs are half-written.
set_tests_properties(package.consumer PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)

# The man pages (help2man, cmake/QmcradDocs.cmake): each has its tool's options, exit status
# and SEE ALSO. Bash completion (share/qmcrad-completion.bash): options, listed values and
# sequence names come from the tools themselves.
if(QMCRAD_MAN_PAGES)
  add_test(NAME package.man_pages COMMAND ${CMAKE_COMMAND} "-DPAGES=${QMCRAD_MAN_PAGES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_man.cmake)
else()
  qmcrad_skipped_test(package.man_pages "needs help2man (apt-get install help2man)")
endif()
add_test(NAME package.bash_completion
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_completion.sh ${PROJECT_SOURCE_DIR}/share/qmcrad-completion.bash
          $<TARGET_FILE:qmcrad-preprocess> $<TARGET_FILE:qmcrad-render> $<TARGET_FILE_DIR:qmcrad-seq>)
