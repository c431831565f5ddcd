# The public headers include the standard library and qmcrad's headers only: a program that
# uses the package needs no other library's headers (README, "Use it as a library").
file(GLOB_RECURSE headers ${ROOT}/lib*/include/qmcrad/*.hpp)
set(failures "")
foreach(h IN LISTS headers)
  file(STRINGS ${h} lines REGEX "^[ \t]*#[ \t]*include")
  foreach(l IN LISTS lines)
    if(l MATCHES "#[ \t]*include[ \t]*\"qmcrad/")
      continue()  # qmcrad's own
    elseif(l MATCHES "#[ \t]*include[ \t]*<([a-z_]+)>")
      continue()  # <vector>, <cstdint>, ...: the standard library's names have no dot or slash
    endif()
    string(APPEND failures "${h}: ${l}\n")
  endforeach()
endforeach()
list(LENGTH headers n)
if(n LESS 30)
  message(FATAL_ERROR "only ${n} public headers under ${ROOT}/lib*/include: the glob is wrong")
endif()
if(failures)
  message(FATAL_ERROR "a public header includes another library's header:\n${failures}")
endif()
message(STATUS "${n} public headers include only the standard library and qmcrad")
