# libsolver: the particle pass, the solution file, the gather pass. Knows qmc and scene,
# writes no image files (no link to qmcrad::image).
qmcrad_library(solver SOURCES src/walk.cpp PUBLIC_LINKS qmcrad::qmc qmcrad::scene)
