# libsolver
