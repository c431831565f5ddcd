# libimage
