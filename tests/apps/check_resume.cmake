# One run of 3000 paths against 1000 then --resume to 3000 on another thread count: the
# solutions' radiance (CSV, %.17g) must be identical, bit for bit. SCENE may carry options
# after the scene (e.g. "scene.toml;--analytic"), FIRST options of the two first runs (e.g.
# "--refine-paths;500": a refined solution resumed past its pilot equals one run).
file(MAKE_DIRECTORY ${OUT})
function(run)
  execute_process(COMMAND ${EXE} ${ARGN} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${EXE} ${ARGN}: exit ${rc}\n${err}")
  endif()
endfunction()
run(${SCENE} -o ${OUT}/full.sol --paths 3000 --bounces 6 --threads 2 --export-csv ${OUT}/full.csv ${FIRST})
run(${SCENE} -o ${OUT}/part.sol --paths 1000 --bounces 6 --threads 1 ${FIRST})
run(${SCENE} -o ${OUT}/resumed.sol --resume ${OUT}/part.sol --paths 3000 --bounces 6 --threads 3 --export-csv ${OUT}/resumed.csv)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/full.csv ${OUT}/resumed.csv RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "a resumed run differs from one run")
endif()
