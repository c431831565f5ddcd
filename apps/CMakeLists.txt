# Each tool is a thin program over the libraries: declared options (CLI11), library calls,
# printed results, documented exit codes (README.md, "Exit codes").
add_subdirectory(qmcrad-seq)
add_subdirectory(qmcrad-mesh)
add_subdirectory(qmcrad-preprocess)
add_subdirectory(qmcrad-render)
add_subdirectory(qmcrad-compare)
