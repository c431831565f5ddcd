# Fuzzing of libscene's readers (fuzz_readers.cpp), one executable a format, seeded from
# the test fixtures (the broken ones included). With QMCRAD_FUZZ (clang): libFuzzer under
# the address and undefined-behaviour sanitizers, QMCRAD_FUZZ_RUNS inputs a format as the
# tests fuzz.FORMAT (scripts/test.sh runs them when clang is present). Otherwise: the
# replay drivers, which run the seeds through the same harnesses (fuzz_replay.FORMAT).
set(QMCRAD_FUZZ_RUNS 30000 CACHE STRING "Inputs each fuzz.FORMAT test runs")
set(fixtures ${PROJECT_SOURCE_DIR}/tests/scene/fixtures)
add_custom_target(qmcrad-fuzz)
foreach(format obj mtl ply off stl gltf scene ies ldt)
  if(format STREQUAL "gltf")
    file(GLOB_RECURSE seeds ${fixtures}/*.gltf ${fixtures}/*.glb)
  elseif(format STREQUAL "scene")
    file(GLOB_RECURSE seeds ${fixtures}/*.toml)
  else()
    file(GLOB_RECURSE seeds ${fixtures}/*.${format})
  endif()
  if(QMCRAD_FUZZ)
    set(target qmcrad-fuzz-${format})
    add_executable(${target} fuzz_readers.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(qmcrad-fuzz ${target})
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/seeds/${format})
    file(MAKE_DIRECTORY ${corpus})
    file(COPY ${seeds} DESTINATION ${corpus})
    # New inputs go to a fresh directory; the seeds stay as they are.
    set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${format})
    add_test(NAME fuzz.${format}
             COMMAND sh -c "rm -rf '${work}' && mkdir -p '${work}' && exec '$<TARGET_FILE:${target}>' -runs=${QMCRAD_FUZZ_RUNS} -max_len=65536 -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 '${work}' '${corpus}'")
    set_tests_properties(fuzz.${format} PROPERTIES LABELS fuzz TIMEOUT 900)
  else()
    set(target qmcrad-fuzz-replay-${format})
    add_executable(${target} fuzz_readers.cpp replay.cpp)
    add_test(NAME fuzz_replay.${format} COMMAND ${target} ${seeds})
  endif()
  target_compile_definitions(${target} PRIVATE QMCRAD_FUZZ_FORMAT="${format}")
  target_link_libraries(${target} PRIVATE qmcrad::scene qmcrad::warnings)
endforeach()
