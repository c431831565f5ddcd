# One interface target carries the project's warning flags and the sanitizer option.
# Every qmcrad target links it PRIVATE, so the flags never leak to users of the libraries.
add_library(qmcrad_warnings INTERFACE)
add_library(qmcrad::warnings ALIAS qmcrad_warnings)
target_compile_options(qmcrad_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
  -Wdouble-promotion -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wimplicit-fallthrough)
if(QMCRAD_WERROR)
  target_compile_options(qmcrad_warnings INTERFACE -Werror)
endif()

if(QMCRAD_SANITIZE)
  # Applied globally so that every object (tests, gtest main) shares the runtime.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# qmcrad_library(NAME SOURCES... [LINKS ...]) : a library with public headers under
# lib<NAME>/include/qmcrad/<NAME>/ and the alias qmcrad::<NAME>.
function(qmcrad_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LINKS;PRIVATE_LINKS" ${ARGN})
  add_library(qmcrad_${name} ${ARG_SOURCES})
  add_library(qmcrad::${name} ALIAS qmcrad_${name})
  # Installed, the headers are under <prefix>/include (cmake/QmcradInstall.cmake).
  target_include_directories(qmcrad_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(qmcrad_${name} PUBLIC ${ARG_PUBLIC_LINKS} PRIVATE qmcrad::warnings ${ARG_PRIVATE_LINKS})
  target_compile_features(qmcrad_${name} PUBLIC cxx_std_20)
  # EXPORT_NAME: qmcrad::<name> in the installed package as in the build. A shared library
  # is versioned (SONAME major.minor: no ABI promise before 1.0) and calls its own
  # functions directly, inlined as in a static one (-fno-semantic-interposition:
  # replacing a qmcrad symbol by another library's is not supported).
  set_target_properties(qmcrad_${name} PROPERTIES OUTPUT_NAME qmcrad_${name} EXPORT_NAME ${name}
                        POSITION_INDEPENDENT_CODE ON VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  if(BUILD_SHARED_LIBS)
    target_compile_options(qmcrad_${name} PRIVATE -fno-semantic-interposition)
  endif()
  set_property(GLOBAL APPEND PROPERTY QMCRAD_LIBRARIES qmcrad_${name})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
endfunction()
