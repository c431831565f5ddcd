# Command-line contract tests: run a tool, compare its exit code, its stdout with a golden
# file (or a line count), and its stderr with a pattern. See check_cli.cmake.
function(qmcrad_cli_test name)
  cmake_parse_arguments(ARG "" "EXIT;GOLDEN;STDERR;LINES" "ARGS" ${ARGN})
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:qmcrad-seq> "-DARGS=${ARG_ARGS}" -DEXIT=${ARG_EXIT}
            -DGOLDEN=${ARG_GOLDEN} -DSTDERR=${ARG_STDERR} -DLINES=${ARG_LINES}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
endfunction()

set(G ${CMAKE_CURRENT_SOURCE_DIR}/golden)
qmcrad_cli_test(seq_sobol EXIT 0 GOLDEN ${G}/seq_sobol.txt ARGS --sequence sobol --dims 3 --count 8)
qmcrad_cli_test(seq_faure EXIT 0 GOLDEN ${G}/seq_faure.txt ARGS --sequence faure --dims 3 --count 9)
qmcrad_cli_test(seq_halton_start EXIT 0 GOLDEN ${G}/seq_halton_start.txt ARGS --sequence halton --dims 2 --count 4 --start 4)
qmcrad_cli_test(seq_lcg EXIT 0 GOLDEN ${G}/seq_lcg.txt ARGS --sequence lcg --dims 1 --count 3)
qmcrad_cli_test(seq_star EXIT 0 GOLDEN ${G}/seq_star.txt ARGS --sequence sobol --dims 2 --count 16 --discrepancy star)
qmcrad_cli_test(seq_l2star EXIT 0 GOLDEN ${G}/seq_l2star.txt ARGS --sequence sobol --dims 2 --count 8 --discrepancy l2star)
qmcrad_cli_test(seq_list EXIT 0 LINES 13 ARGS --list)
qmcrad_cli_test(seq_every_name EXIT 0 LINES 5 ARGS --sequence sobol-owen --seed 4 --dims 64 --count 5)
qmcrad_cli_test(seq_hammersley EXIT 0 LINES 10 ARGS --sequence hammersley --dims 3 --count 10)
qmcrad_cli_test(seq_padding EXIT 0 LINES 2 ARGS --sequence sobol --dims 4000 --count 2 --padding scrambled-sobol)
qmcrad_cli_test(seq_bad_name EXIT 3 STDERR "qmcrad-seq: error: unknown sequence 'nope'" ARGS --sequence nope)
qmcrad_cli_test(seq_bad_dims EXIT 3 STDERR "qmcrad-seq: error: .*dims" ARGS --dims 0)
qmcrad_cli_test(seq_too_many_dims EXIT 3 STDERR "4000 dimensions requested, at most 3667" ARGS --sequence sobol --dims 4000)
qmcrad_cli_test(seq_bad_number EXIT 3 STDERR "qmcrad-seq: error:" ARGS --count abc)
qmcrad_cli_test(seq_unknown_option EXIT 3 STDERR "qmcrad-seq: error:" ARGS --frobnicate)
qmcrad_cli_test(seq_bad_discrepancy EXIT 3 STDERR "qmcrad-seq: error:" ARGS --discrepancy linf)
qmcrad_cli_test(seq_star_too_big EXIT 3 STDERR "budget" ARGS --dims 5 --count 2000 --discrepancy star)
qmcrad_cli_test(seq_lcg_period EXIT 3 STDERR "period" ARGS --sequence lcg --dims 62 --count 1 --start 100000000)
