# What `cmake --install` puts in the prefix, and the package a program elsewhere finds with
# find_package(qmcrad CONFIG REQUIRED) or pkg-config:
#   bin/                           the tools (their install() in apps/), qmcrad-view
#   include/qmcrad/{qmc,scene,solver,image}/, include/qmcrad/version.hpp
#   lib/libqmcrad_{qmc,scene,solver,image}.{a,so}, lib/qmcrad/qmcrad_image_oiio.so
#   lib/cmake/qmcrad/              qmcradConfig.cmake, its version file, the targets
#   lib/pkgconfig/qmcrad.pc
#   share/qmcrad/viewer/           the viewer's page (when built)
#   lib/python3.../qmcrad/         the Python module (python/CMakeLists.txt says where)
# The libraries' public headers include only the standard library, so a shared build's
# package needs nothing else; a static one's users link the libraries' own dependencies,
# which qmcradConfig.cmake finds for them (not CGAL: its code's libraries are named alone).
include(CMakePackageConfigHelpers)

set(QMCRAD_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/qmcrad)
get_property(_libraries GLOBAL PROPERTY QMCRAD_LIBRARIES)
set_target_properties(qmcrad_version PROPERTIES EXPORT_NAME version)
set(_exported ${_libraries} qmcrad_version)
if(NOT BUILD_SHARED_LIBS)
  # A static library names its private links ($<LINK_ONLY:...>): the warning flags' target
  # is one (it adds nothing at link time).
  set_target_properties(qmcrad_warnings PROPERTIES EXPORT_NAME warnings)
  list(APPEND _exported qmcrad_warnings)
endif()
install(TARGETS ${_exported} EXPORT qmcradTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT libraries NAMELINK_COMPONENT dev
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT libraries
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/qmcrad/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/qmcrad COMPONENT dev)
install(EXPORT qmcradTargets NAMESPACE qmcrad:: DESTINATION ${QMCRAD_CMAKE_DIR} COMPONENT dev)

configure_package_config_file(cmake/qmcradConfig.cmake.in ${PROJECT_BINARY_DIR}/qmcradConfig.cmake
  INSTALL_DESTINATION ${QMCRAD_CMAKE_DIR})
# 0.x: a minor version may change the interface, so only the same minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/qmcradConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/qmcradConfig.cmake ${PROJECT_BINARY_DIR}/qmcradConfigVersion.cmake
  DESTINATION ${QMCRAD_CMAKE_DIR} COMPONENT dev)

# pkg-config: one module for the four libraries. A static build lists their dependencies
# (pkg-config --static); Embree has no .pc file, so it is named by its library.
if(BUILD_SHARED_LIBS)
  set(QMCRAD_PC_PRIVATE "")
else()
  set(QMCRAD_PC_PRIVATE "Requires.private: tomlplusplus tinygltf draco nlohmann_json tbb OpenColorIO libwebp gmp mpfr\nLibs.private: -lembree3 -lmeshoptimizer -l${CMAKE_DL_LIBS}")
endif()
# The prefix from where the file is (${pcfiledir}), so that an install moved with
# `cmake --install --prefix` or DESTDIR still names its own headers and libraries.
file(RELATIVE_PATH QMCRAD_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(cmake/qmcrad.pc.in ${PROJECT_BINARY_DIR}/qmcrad.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/qmcrad.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)
