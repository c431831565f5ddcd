# Outputs unchanged: the solutions' radiance (CSV, %.17g), the PLY export and a render of
# fixed runs must be the bytes and pixels recorded in golden/outputs.sha256 and
# golden/cornell_48.exr. A refactoring that keeps behaviour keeps them; a change that
# means to alter results regenerates them on purpose (-DUPDATE=ON, below) and says why.
#   cmake -DPRE=... -DRENDER=... -DCMP=... -DS=data/scenes -DG=tests/apps/golden -DOUT=dir
#         [-DUPDATE=ON] -P check_outputs.cmake
file(MAKE_DIRECTORY ${OUT})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}\n${err}")
  endif()
endfunction()

set(names "")
# The demo's scene: default settings, then every export.
run(${PRE} ${S}/cornell-box/scene.toml -o ${OUT}/cornell.sol --paths 20000 --threads 2
    --export-csv ${OUT}/cornell.csv --export-ply ${OUT}/cornell.ply)
list(APPEND names cornell.csv cornell.ply)
# Every sequence family and randomisation, roulette, and padding (sobol past its 3667
# dimensions), on small runs.
foreach(spec "office;halton-perm;--seed;3" "office;halton-owen;--seed;3" "office;faure-perm;--seed;2"
             "office;faure-owen;--seed;2" "office;sobol-shift;--seed;5" "office;sobol-owen;--seed;5;--termination;roulette"
             "office;random;--seed;7" "office;icg" "office;lcg;--seed;9" "office;hammersley" "office;faure"
             "cube;sobol;--analytic;--bounces;2000" "teapot-box;sobol;--analytic;--bounces;29")
  list(POP_FRONT spec scene sequence)
  set(name ${scene}-${sequence}.csv)
  run(${PRE} ${S}/${scene}/scene.toml -o ${OUT}/x.sol --paths 3000 --threads 2 --sequence ${sequence} ${spec}
      --export-csv ${OUT}/${name})
  list(APPEND names ${name})
endforeach()
# The gather pass of the first solution.
run(${RENDER} ${S}/cornell-box/scene.toml ${OUT}/cornell.sol -o ${OUT}/cornell_48.exr --width 48 --height 48
    --spp 4 --gather 8 --threads 2)

set(lines "")
foreach(n ${names})
  file(SHA256 ${OUT}/${n} h)
  string(APPEND lines "${h}  ${n}\n")
endforeach()
if(UPDATE)
  file(WRITE ${G}/outputs.sha256 "${lines}")
  file(COPY ${OUT}/cornell_48.exr DESTINATION ${G})
  message(STATUS "wrote ${G}/outputs.sha256 and ${G}/cornell_48.exr")
  return()
endif()
file(READ ${G}/outputs.sha256 expected)
if(NOT lines STREQUAL expected)
  message(FATAL_ERROR "outputs changed:\nexpected\n${expected}\ngot\n${lines}")
endif()
# Pixels exactly equal (the EXR's metadata holds seconds, so not its bytes).
execute_process(COMMAND ${CMP} ${OUT}/cornell_48.exr ${G}/cornell_48.exr --fail 0 --warn 0 --failpercent 0 --warnpercent 0
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the render changed:\n${out}")
endif()
