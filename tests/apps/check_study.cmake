# qmcrad-study end to end, each mode on a tiny run, without gnuplot on PATH (it must run
# and say so), and cross-checked against the single tools:
#  - analytic: every (sequence, termination, N) row is in analytic.csv; the sobol
#    truncated run at N = 1000 has the delta sigma that qmcrad-preprocess --analytic and
#    qmcrad-compare --analytic give for the same run;
#  - termination: the paths to terminate equal qmcrad-preprocess --epsilon's terminated_at;
#  - render: one row per N x OS x SR and the reference image.
# STUDY, PRE and CMP are the three tools, S the scenes directory, OUT a scratch directory.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
function(run out_var)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PATH=${OUT}/no-gnuplot-here ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}\n${out}\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
  set(${out_var}_err "${err}" PARENT_SCOPE)
endfunction()
function(csv_lines file out_var)
  file(STRINGS ${file} lines)
  set(${out_var} "${lines}" PARENT_SCOPE)
endfunction()

# analytic: 2 sequences x 2 terminations x 3 N.
run(o ${STUDY} analytic --scenes ${S}/cube/scene.toml --sequences sobol,lcg --paths 100,1000,3000 --replicates 2
    --threads 2 -o ${OUT}/analytic)
if(NOT o_err MATCHES "gnuplot not found")
  message(FATAL_ERROR "no note that gnuplot is missing:\n${o_err}")
endif()
csv_lines(${OUT}/analytic/analytic.csv rows)
list(LENGTH rows n)
if(NOT n EQUAL 13)
  message(FATAL_ERROR "analytic.csv has ${n} lines, expected 1 + 12:\n${rows}")
endif()
list(GET rows 0 header)
if(NOT header MATCHES "^scene,triangles,sequence,termination,bounces,paths,replicates,delta_sigma,")
  message(FATAL_ERROR "analytic.csv header: ${header}")
endif()
set(study_ds "")
csv_lines(${OUT}/analytic/analytic-runs.csv runs)
foreach(line IN LISTS runs)
  # scene,triangles,sequence,termination,bounces,replicate,seed,paths,rays,seconds,delta_sigma,...
  if(line MATCHES "^cube,12,sobol,truncated,29,0,0,1000,[0-9]+,[^,]+,([^,]+),")
    set(study_ds ${CMAKE_MATCH_1})
  endif()
endforeach()
if(study_ds STREQUAL "")
  message(FATAL_ERROR "no sobol truncated N = 1000 run in analytic-runs.csv")
endif()
run(o ${PRE} ${S}/cube/scene.toml --analytic --sequence sobol --paths 1000 --bounces 29 --termination truncated -o ${OUT}/cube.sol)
run(o ${CMP} ${OUT}/cube.sol --analytic --json)
string(JSON tool_ds GET "${o}" delta_sigma)
# The study prints %.6g; the tools' value must round to the same six digits.
execute_process(COMMAND printf "%.6g" ${tool_ds} OUTPUT_VARIABLE tool_ds6)
if(NOT tool_ds6 STREQUAL study_ds)
  message(FATAL_ERROR "study delta sigma ${study_ds}, preprocess + compare ${tool_ds6} (${tool_ds})")
endif()
foreach(f analytic.md plots/analytic.gp plots/analytic-0.dat)
  if(NOT EXISTS ${OUT}/analytic/${f})
    message(FATAL_ERROR "analytic wrote no ${f}")
  endif()
endforeach()

# termination: the cube in the analytic setting, M = 6, sobol.
run(o ${STUDY} termination --scenes ${S}/cube/scene.toml --sequences sobol --bounces 6 --epsilons 0.01,0.003
    --max-paths 200000 -o ${OUT}/termination)
csv_lines(${OUT}/termination/termination.csv rows)
set(study_n "")
foreach(line IN LISTS rows)
  # scene,bounces,sequence,epsilon,replicates,not_terminated,paths,...
  if(line MATCHES "^cube,6,sobol,0.003,1,0,([0-9]+),")
    set(study_n ${CMAKE_MATCH_1})
  endif()
endforeach()
# The study's termination mode is the paper's, on the scene's triangles: --refine none.
run(o ${PRE} ${S}/cube/scene.toml --analytic --sequence sobol --bounces 6 --termination truncated --epsilon 0.003 --delta-n 1000 --window 2
    --refine none -o ${OUT}/cube_adaptive.sol --json)
string(JSON tool_n GET "${o}" terminated_at)
if(study_n STREQUAL "" OR NOT study_n EQUAL tool_n)
  message(FATAL_ERROR "study terminates at '${study_n}' paths, qmcrad-preprocess --epsilon at ${tool_n}:\n${rows}")
endif()

# render: 2 N x 2 OS x 1 SR on a tiny image.
run(o ${STUDY} render --scenes ${S}/cornell-box/scene.toml --paths 1000,3000 --spp 1,2 --gather 2 --width 12
    --reference-paths 20000 --reference-spp 4 --reference-gather 4 -o ${OUT}/render)
csv_lines(${OUT}/render/render.csv rows)
list(LENGTH rows n)
if(NOT n EQUAL 5)
  message(FATAL_ERROR "render.csv has ${n} lines, expected 1 + 4:\n${rows}")
endif()
if(NOT EXISTS ${OUT}/render/render-cornell-box-reference.exr)
  message(FATAL_ERROR "no reference image")
endif()

# refine: three element meshes on the published box (open: no furnace) and the closed
# office (furnace per element), tiny images; auto must refine the box.
run(o ${STUDY} refine --scenes ${S}/cornell-box/scene.toml,${S}/office/scene.toml --refines none,uniform:1,auto
    --paths 40000 --spp 1 --gather 2 --width 12 --reference-paths 20000 --reference-spp 2 --reference-gather 2
    --reference-level 1 -o ${OUT}/refine)
csv_lines(${OUT}/refine/refine.csv rows)
list(LENGTH rows n)
if(NOT n EQUAL 7)
  message(FATAL_ERROR "refine.csv has ${n} lines, expected 1 + 6:\n${rows}")
endif()
# scene,refine,paths,elements,...,relative_rmse,furnace_rmse
set(box_auto "")
foreach(line IN LISTS rows)
  if(line MATCHES "^cornell-box,auto,40000,([0-9]+),")
    set(box_auto ${CMAKE_MATCH_1})
  endif()
  if(line MATCHES "^cornell-box,uniform:1,40000,([0-9]+),")
    set(box_uniform ${CMAKE_MATCH_1})
  endif()
  if(line MATCHES "^office,none,40000,252,.*,([0-9.e-]+)$")
    set(office_furnace ${CMAKE_MATCH_1})
  endif()
endforeach()
if(NOT box_uniform EQUAL 184 OR box_auto STREQUAL "" OR NOT box_auto GREATER 46)
  message(FATAL_ERROR "refine: the box's uniform:1 has '${box_uniform}' elements (184), auto '${box_auto}' (> 46):\n${rows}")
endif()
if(office_furnace STREQUAL "" OR office_furnace GREATER 0.05)
  message(FATAL_ERROR "refine: the office's furnace RMSE is '${office_furnace}':\n${rows}")
endif()
