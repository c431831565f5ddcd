# Man pages for every tool, made from its own --help and --version by help2man (when it is
# found: Debian's help2man), with each tool's exit codes and a SEE ALSO; and bash
# completion (share/qmcrad-completion.bash, installed under every tool's name). Installed
# to share/man/man1 and share/bash-completion/completions.
find_program(QMCRAD_HELP2MAN help2man)

# tool | NAME line | EXIT STATUS (no semicolons: they would split the list)
set(_tools
  "qmcrad-seq|points of a low-discrepancy or pseudo-random sequence, or their discrepancy|0 success, 3 bad command line (including values the library refuses, such as more dimensions than a sequence has), 1 any other failure."
  "qmcrad-mesh|check and clean the mesh of a scene|0 clean, 1 warnings, 2 unusable (invalid contents, or no face with an area), 3 bad command line, 4 unreadable (missing, not text, truncated)."
  "qmcrad-preprocess|the particle pass of quasi-Monte Carlo radiosity: solve a scene|0 ok, 1 other failure, 3 bad command line, 4 unreadable or invalid input."
  "qmcrad-render|the gather pass: render an image of a scene from its solution|0 ok, 1 other failure, 3 bad command line, 4 unreadable or invalid input (scene, solution of another scene, corrupt solution)."
  "qmcrad-compare|compare an image with a reference, or a solution with the analytic one or a reference|As OpenImageIO's idiff: 0 pass, 1 warning, 2 failure (different sizes too), 4 file error, 3 bad command line. Solutions: 0 unless a file cannot be read (4)."
  "qmcrad-study|measure error against cost and reproduce the paper's tables|0 ok, 1 other failure, 3 bad command line, 4 unreadable or invalid scene."
  "qmcrad-view|serve the browser viewer of a solution on localhost|0 stopped by the user, 1 the viewer is not built or the port is taken, 3 a bad command line, 4 the solution cannot be read.")

set(_see_also "")
foreach(entry ${_tools})
  string(REPLACE "|" ";" f "${entry}")
  list(GET f 0 tool)
  string(APPEND _see_also "${tool}(1), ")
endforeach()
string(REGEX REPLACE ", $" "" _see_also "${_see_also}")

set(_man_dir ${PROJECT_BINARY_DIR}/man)
set(_pages)
if(NOT QMCRAD_HELP2MAN)
  message(STATUS "no help2man: the tools' man pages are not made (apt-get install help2man)")
endif()
foreach(entry ${_tools})
  string(REPLACE "|" ";" f "${entry}")
  list(GET f 0 tool)
  list(GET f 1 name)
  list(GET f 2 status)
  install(FILES ${PROJECT_SOURCE_DIR}/share/qmcrad-completion.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
          RENAME ${tool} COMPONENT tools)
  if(NOT QMCRAD_HELP2MAN)
    continue()
  endif()
  set(include ${_man_dir}/${tool}.h2m)
  file(CONFIGURE OUTPUT ${include} CONTENT "[EXIT STATUS]\n${status}\n[ENVIRONMENT]\nQMCRAD_EMBREE_ISA pins Embree's instruction set (sse4.2, avx, avx2, avx512); QMCRAD_IMAGE_MODULE names the image-file module.\n[SEE ALSO]\n${_see_also}. The README of qmcrad, installed in the package's documentation, has the scene file's keys and every option's rules.\n")
  if(tool STREQUAL "qmcrad-view")
    set(exe ${PROJECT_BINARY_DIR}/apps/qmcrad-view/qmcrad-view)
    set(deps ${exe})
  else()
    set(exe $<TARGET_FILE:${tool}>)
    set(deps ${tool})
  endif()
  # Compressed without a time stamp, as Debian's man pages are (gzip -n).
  add_custom_command(OUTPUT ${_man_dir}/${tool}.1.gz
    COMMAND ${QMCRAD_HELP2MAN} --no-info --no-discard-stderr --name=${name} --include=${include}
            --output=${_man_dir}/${tool}.1 ${exe}
    COMMAND gzip -9nf ${_man_dir}/${tool}.1
    DEPENDS ${deps} ${include} VERBATIM)
  list(APPEND _pages ${_man_dir}/${tool}.1.gz)
endforeach()
if(_pages)
  add_custom_target(qmcrad-man ALL DEPENDS ${_pages})
  install(FILES ${_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT tools)
endif()
set(QMCRAD_MAN_PAGES "${_pages}" CACHE INTERNAL "the man pages help2man makes")

install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/qmcrad/scenes COMPONENT tools)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT tools)
