# qmcrad-view: a Python script (the standard library's HTTP server) that serves the
# viewer's page from the build and a solution. The page (viewer/) and three.js, copied
# from the npm modules of viewer/package-lock.json (scripts/test.sh installs them into
# build/viewer/node_modules), go to build/viewer/www. Without the modules the script is
# still made and says what is missing.
set(QMCRAD_VIEWER_WWW ${PROJECT_BINARY_DIR}/viewer/www)
# The npm modules (three.js): the build's own, or another build's (scripts/package.sh).
set(QMCRAD_VIEWER_MODULES ${PROJECT_BINARY_DIR}/viewer/node_modules CACHE PATH "The viewer's npm modules (three.js)")
set(QMCRAD_THREE ${QMCRAD_VIEWER_MODULES}/three)
set(_exec OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
# The script in the build serves the build's page; the installed one the installed page,
# found from where the script is (QMCRAD_VIEW_WWW relative).
set(QMCRAD_VIEW_WWW ${QMCRAD_VIEWER_WWW})
configure_file(qmcrad-view.py.in ${CMAKE_CURRENT_BINARY_DIR}/qmcrad-view FILE_PERMISSIONS ${_exec} @ONLY)
file(RELATIVE_PATH QMCRAD_VIEW_WWW ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/qmcrad/viewer)
configure_file(qmcrad-view.py.in ${CMAKE_CURRENT_BINARY_DIR}/install/qmcrad-view FILE_PERMISSIONS ${_exec} @ONLY)
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/install/qmcrad-view DESTINATION ${CMAKE_INSTALL_BINDIR})
if(EXISTS ${QMCRAD_THREE}/build/three.module.js)
  set(files
    ${PROJECT_SOURCE_DIR}/viewer/index.html ${PROJECT_SOURCE_DIR}/viewer/viewer.js
    ${QMCRAD_THREE}/build/three.module.js ${QMCRAD_THREE}/build/three.core.js
    ${QMCRAD_THREE}/examples/jsm/loaders/GLTFLoader.js ${QMCRAD_THREE}/examples/jsm/controls/OrbitControls.js
    ${QMCRAD_THREE}/examples/jsm/utils/BufferGeometryUtils.js ${QMCRAD_THREE}/examples/jsm/utils/SkeletonUtils.js
    ${QMCRAD_THREE}/LICENSE)
  set(outputs)
  foreach(f ${files})
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/viewer ${f})
    if(rel MATCHES "^\\.\\.")  # a three.js file: under www/three/ as in its package
      file(RELATIVE_PATH rel ${QMCRAD_THREE} ${f})
      set(rel three/${rel})
    endif()
    add_custom_command(OUTPUT ${QMCRAD_VIEWER_WWW}/${rel} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${QMCRAD_VIEWER_WWW}/${rel}
                       DEPENDS ${f} VERBATIM)
    list(APPEND outputs ${QMCRAD_VIEWER_WWW}/${rel})
  endforeach()
  add_custom_target(qmcrad-viewer-www ALL DEPENDS ${outputs})
  install(DIRECTORY ${QMCRAD_VIEWER_WWW}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/qmcrad/viewer)
  set(QMCRAD_VIEWER_BUILT ON CACHE INTERNAL "the viewer page is in build/viewer/www")
else()
  message(STATUS "qmcrad-view: no three.js in ${PROJECT_BINARY_DIR}/viewer/node_modules (scripts/test.sh runs npm ci there): the viewer's page is not built")
  set(QMCRAD_VIEWER_BUILT OFF CACHE INTERNAL "the viewer page is in build/viewer/www")
endif()
