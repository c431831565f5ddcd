# libimage: images, colour-managed output, comparison metrics. Knows no scene.
qmcrad_library(image SOURCES src/image.cpp)
