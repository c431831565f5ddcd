# qmcrad-preprocess under mpirun against one process: the solutions' radiance (CSV, %.17g)
# must be identical, bit for bit, for 2 and 3 ranks and other thread counts, with a fixed
# N, adaptive termination, a replicated run and --resume; a failing rank must end the job
# with a non-zero exit, a message naming it, and no solution file.
# EXE the tool, MPIEXEC mpirun, SCENE a scene file, OUT a scratch directory.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(MPI ${MPIEXEC} --allow-run-as-root --oversubscribe)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}\n${out}\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
endfunction()
function(same a b what)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${a} ${b} RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "${what}: ${a} and ${b} differ")
  endif()
endfunction()

# Fixed N, refined from a pilot of 5000 truncated paths (every rank traces the pilot, then its share).
set(P --refine-paths 5000 --termination truncated)  # truncated: 5000 paths deposit enough to split (the walk is not what is tested)
run(${EXE} ${SCENE} -o ${OUT}/one.sol --paths 30000 --threads 1 ${P} --export-csv ${OUT}/one.csv --json)
string(JSON elements GET "${last_out}" elements)
if(NOT elements GREATER 252)
  message(FATAL_ERROR "the office was not refined (${elements} elements)")
endif()
run(${MPI} -np 2 ${EXE} ${SCENE} -o ${OUT}/two.sol --paths 30000 --threads 1 ${P} --export-csv ${OUT}/two.csv --json)
string(JSON ranks GET "${last_out}" ranks)
if(NOT ranks EQUAL 2)
  message(FATAL_ERROR "2 ranks reported as ${ranks}")
endif()
run(${MPI} -np 3 ${EXE} ${SCENE} -o ${OUT}/three.sol --paths 30000 --threads 2 ${P} --export-csv ${OUT}/three.csv)
same(${OUT}/one.csv ${OUT}/two.csv "2 ranks")
same(${OUT}/one.csv ${OUT}/three.csv "3 ranks x 2 threads")

# Adaptive termination: all ranks stop at the same window.
run(${EXE} ${SCENE} -o ${OUT}/a1.sol --epsilon 0.003 --bounces 6 --export-csv ${OUT}/a1.csv --json)
string(JSON n1 GET "${last_out}" terminated_at)
run(${MPI} -np 3 ${EXE} ${SCENE} -o ${OUT}/a3.sol --epsilon 0.003 --bounces 6 --export-csv ${OUT}/a3.csv --json)
string(JSON n3 GET "${last_out}" terminated_at)
if(NOT n1 EQUAL n3)
  message(FATAL_ERROR "adaptive: one process stops at ${n1} paths, 3 ranks at ${n3}")
endif()
same(${OUT}/a1.csv ${OUT}/a3.csv "adaptive, 3 ranks")

# Replicates with a target error.
run(${EXE} ${SCENE} -o ${OUT}/rep1.sol --sequence sobol-owen --replicates 3 --paths 6000 --delta-n 2000
    --export-csv ${OUT}/rep1.csv)
run(${MPI} -np 2 ${EXE} ${SCENE} -o ${OUT}/rep2.sol --sequence sobol-owen --replicates 3 --paths 6000 --delta-n 2000
    --export-csv ${OUT}/rep2.csv)
same(${OUT}/rep1.csv ${OUT}/rep2.csv "replicates, 2 ranks")

# --resume: a one-process start continued by 2 ranks equals one run.
run(${EXE} ${SCENE} -o ${OUT}/part.sol --paths 10000 ${P})
run(${MPI} -np 2 ${EXE} ${SCENE} -o ${OUT}/resumed.sol --resume ${OUT}/part.sol --paths 30000 --threads 1 --termination truncated
    --export-csv ${OUT}/resumed.csv)
same(${OUT}/one.csv ${OUT}/resumed.csv "resume on 2 ranks")

# A failing rank.
execute_process(COMMAND ${MPI} -x QMCRAD_TEST_FAIL_RANK=1 -np 2 ${EXE} ${SCENE} -o ${OUT}/failed.sol --paths 200000 --refine none
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "qmcrad-preprocess: error: rank 1 of 2: failure injected")
  message(FATAL_ERROR "a failing rank: exit ${rc}\n${err}")
endif()
if(EXISTS ${OUT}/failed.sol)
  message(FATAL_ERROR "a failing rank left a solution file")
endif()

# Daylight coefficients: every function's tallies (their hash) the same on 2 ranks.
if(DAYLIGHT)
  run(${EXE} ${DAYLIGHT} -o ${OUT}/dc1.sol --daylight-coefficients --paths 20000 --refine uniform:1 --threads 1 --json)
  string(JSON h1 GET "${last_out}" daylight_coefficients tallies_hash)
  run(${MPI} -np 2 ${EXE} ${DAYLIGHT} -o ${OUT}/dc2.sol --daylight-coefficients --paths 20000 --refine uniform:1 --threads 2 --json)
  string(JSON h2 GET "${last_out}" daylight_coefficients tallies_hash)
  if(NOT h1 STREQUAL h2)
    message(FATAL_ERROR "daylight coefficients: one process's tallies hash to ${h1}, 2 ranks' to ${h2}")
  endif()
endif()
