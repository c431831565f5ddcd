# libscene: mesh import, validation, cleanup, ray casting. Knows no solver.
qmcrad_library(scene SOURCES src/geometry.cpp)
