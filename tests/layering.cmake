# The layering of docs/ARCHITECTURE.md (Layers), checked on the sources: target links already make a
# wrong include fail to compile; this test names the offending file and line instead.
#   qmc, image, scene -> nothing of ours; solver -> qmc, scene.
set(rules
  "libqmc|scene|solver|image"
  "libimage|qmc|scene|solver"
  "libscene|qmc|solver|image"
  "libsolver|image")
set(failures "")
foreach(rule IN LISTS rules)
  string(REPLACE "|" ";" parts "${rule}")
  list(POP_FRONT parts lib)
  list(JOIN parts "|" forbidden)
  file(GLOB_RECURSE files "${ROOT}/${lib}/*.hpp" "${ROOT}/${lib}/*.cpp")
  foreach(f IN LISTS files)
    file(STRINGS "${f}" lines REGEX "#include [<\"]qmcrad/(${forbidden})/")
    foreach(l IN LISTS lines)
      string(APPEND failures "${f}: ${l}\n")
    endforeach()
  endforeach()
endforeach()
if(failures)
  message(FATAL_ERROR "layering violated:\n${failures}")
endif()
message(STATUS "layering holds")
