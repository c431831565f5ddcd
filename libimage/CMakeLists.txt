# libimage: images, colour-managed output, comparison metrics. Knows no scene.
find_package(OpenImageIO 2.4 REQUIRED)
# Debian fault: OpenImageIO's target names /usr/include/opencv4, which does not exist.
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(_oiio_inc)
  list(FILTER _oiio_inc EXCLUDE REGEX "opencv4")
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_inc}")
endif()
# Debian fault: OpenColorIOConfig.cmake computes an empty prefix; pkg-config works.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)
qmcrad_library(image SOURCES src/image.cpp src/io.cpp src/compare.cpp src/falsecolor.cpp PRIVATE_LINKS OpenImageIO::OpenImageIO PkgConfig::OCIO)
