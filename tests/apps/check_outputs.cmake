# Outputs unchanged: the solutions' radiance (CSV, %.17g), the PLY export and a render of
# fixed runs must be the bytes and pixels recorded in golden/outputs.sha256 and
# golden/renders/. A refactoring that keeps behaviour keeps them; a change that
# means to alter results regenerates them on purpose (-DUPDATE=ON, below) and says why.
#   QMCRAD_EMBREE_ISA=sse4.2 cmake -DPRE=... -DRENDER=... -DCMP=... -DS=data/scenes
#         -DG=tests/apps/golden -DOUT=dir [-DUPDATE=ON] -P check_outputs.cmake
# (the instruction set pinned: Embree's kernels for each round hits differently).
file(MAKE_DIRECTORY ${OUT})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}\n${err}")
  endif()
endfunction()

set(names "")
# One value per triangle (--refine none), on the hand-split Cornell box: default settings
# otherwise, then every export.
run(${PRE} --cluster off ${S}/cornell-box-8x8/scene.toml -o ${OUT}/cornell.sol --paths 20000 --threads 2 --refine none
    --export-csv ${OUT}/cornell.csv --export-ply ${OUT}/cornell.ply)
list(APPEND names cornell.csv cornell.ply)
# The runs here pin each piece's own estimate (--cluster off); this one, the clusters
# (cluster.hpp) the default makes of the 8x8 box's cells at a few paths.
run(${PRE} ${S}/cornell-box-8x8/scene.toml -o ${OUT}/x.sol --paths 3000 --threads 2 --refine none
    --export-csv ${OUT}/cornell-clustered.csv)
list(APPEND names cornell-clustered.csv)
# The demo's scene, the published box, refined by default (a pilot of 5000 paths, then
# the rest on the elements), and its element exports.
run(${PRE} --cluster off ${S}/cornell-box/scene.toml -o ${OUT}/cornell-auto.sol --paths 20000 --threads 2 --refine-paths 5000
    --export-csv ${OUT}/cornell-auto.csv --export-ply ${OUT}/cornell-auto.ply --export-gltf ${OUT}/cornell-auto.glb)
list(APPEND names cornell-auto.csv cornell-auto.ply cornell-auto.glb)
# Every sequence family and randomisation, roulette, and padding (sobol past its 3667
# dimensions), on small runs.
# The paper's truncated walks (the default until #16) on each; roulette, hybrid and discrete.
set(T --termination truncated)
foreach(spec "office;halton-perm;--seed;3;${T}" "office;halton-owen;--seed;3;${T}" "office;faure-perm;--seed;2;${T}"
             "office;faure-owen;--seed;2;${T}" "office;sobol-shift;--seed;5;${T}" "office;sobol-owen;--seed;5;--termination;roulette"
             "office;random;--seed;7;${T}" "office;icg;${T}" "office;lcg;--seed;9;${T}" "office;hammersley;${T}" "office;faure;${T}"
             "cube;sobol;--analytic;--bounces;2000;${T}" "teapot-box;sobol;--analytic;--bounces;29;${T}"
             "office;halton;--termination;hybrid" "cornell-box-8x8;sobol;--termination;discrete"
             # The element layout (array-RQMC per element): roulette on two-sided surfaces, truncated.
             "teapot-box;sobol-owen;--seed;4;--layout;element" "cornell-box-8x8;halton;--layout;element;${T}")
  list(POP_FRONT spec scene sequence)
  set(name ${scene}-${sequence}.csv)
  run(${PRE} --cluster off ${S}/${scene}/scene.toml -o ${OUT}/x.sol --paths 3000 --threads 2 --refine none --sequence ${sequence} ${spec}
      --export-csv ${OUT}/${name})
  list(APPEND names ${name})
endforeach()
# The gather pass, in each light-selection rule: the paper's permutation (the Cornell box's
# light by the pixel permutation, LS <= OS; the office's 4 lights strided over a pixel's
# samples, LS <= 4 OS; the living room's 44 by power), every light at every sample, the
# default local choice, the stratified one, and adaptive oversampling (all shaded flat);
# the teapot with its default shading normals.
run(${PRE} --cluster off ${S}/office/scene.toml -o ${OUT}/office.sol --paths 3000 --threads 2 --refine none)
run(${PRE} --cluster off ${S}/living-room/scene.toml -o ${OUT}/living.sol --paths 3000 --threads 2 --refine none)
run(${PRE} --cluster off ${S}/teapot-box/scene.toml -o ${OUT}/teapot.sol --paths 3000 --threads 2 --refine none)
set(renders "")
foreach(spec "cornell_48;cornell-box-8x8;cornell;--width;48;--height;48;--spp;4;--gather;8;--light-choice;permutation;--flat"
             "office_strided;office;office;--width;32;--height;24;--spp;2;--gather;4;--light-choice;permutation;--flat"
             "living_power;living-room;living;--width;32;--height;24;--spp;4;--gather;4;--light-choice;permutation;--flat"
             "cornell_auto_48;cornell-box;cornell-auto;--width;48;--height;48;--spp;4;--gather;8;--light-choice;permutation;--flat"
             "cornell_all_lights;cornell-box-8x8;cornell;--width;24;--height;24;--spp;2;--gather;2;--all-lights;--light-samples;3;--no-neighbours;--flat"
             "cornell_local_48;cornell-box;cornell-auto;--width;48;--height;48;--spp;4;--gather;8;--flat"
             "living_local;living-room;living;--width;32;--height;24;--spp;4;--gather;4;--light-samples;2;--flat"
             "office_stratified;office;office;--width;32;--height;24;--spp;2;--gather;4;--light-choice;stratified;--flat"
             "cornell_adaptive;cornell-box;cornell-auto;--width;32;--height;32;--spp;2;--max-spp;32;--gather;4;--pixel-error;0.05;--flat"
             "teapot_smooth;teapot-box;teapot;--width;32;--height;24;--spp;2;--gather;4")
  list(POP_FRONT spec name scene solution)
  run(${RENDER} ${S}/${scene}/scene.toml ${OUT}/${solution}.sol -o ${OUT}/${name}.exr --threads 2 ${spec})
  list(APPEND renders ${name})
endforeach()

# Every kind of light source, mirrors and textures (golden/scenes): the particle pass with
# elements and without, in both layouts; renders in two light choices, smooth, of
# irradiance, and the work plane's grid (irradiance_at).
set(L ${G}/scenes/lights.toml)
set(X ${G}/scenes/textured.toml)
run(${PRE} --cluster off ${L} -o ${OUT}/lights.sol --paths 20000 --threads 2 --refine-paths 5000 --export-csv ${OUT}/lights.csv)
run(${PRE} --cluster off ${L} -o ${OUT}/x.sol --paths 3000 --threads 2 --refine none --layout element --termination truncated
    --export-csv ${OUT}/lights-element.csv)
run(${PRE} --cluster off ${L} -o ${OUT}/x.sol --paths 3000 --threads 2 --refine none --termination hybrid --export-csv ${OUT}/lights-hybrid.csv)
run(${PRE} --cluster off ${X} -o ${OUT}/textured.sol --paths 20000 --threads 2 --refine-paths 5000 --export-csv ${OUT}/textured.csv)
run(${PRE} --cluster off ${X} -o ${OUT}/x.sol --paths 3000 --threads 2 --refine none --export-csv ${OUT}/textured-triangles.csv)
run(${RENDER} ${L} ${OUT}/lights.sol --grids ${OUT}/grids --threads 2 --spp 8)
file(COPY_FILE ${OUT}/grids/floor.csv ${OUT}/lights-grid.csv)
list(APPEND names lights.csv lights-element.csv lights-hybrid.csv textured.csv textured-triangles.csv lights-grid.csv)
foreach(spec "lights_all;${L};lights;--spp;4;--gather;4"
             "lights_local;${L};lights;--spp;4;--gather;4;--light-choice;local;--light-samples;2;--smooth"
             "lights_irradiance;${L};lights;--spp;2;--gather;4;--quantity;illuminance"
             "lights_stratified;${L};lights;--spp;2;--gather;4;--light-choice;stratified;--max-spp;8"
             "textured;${X};textured;--spp;4;--gather;4"
             "textured_smooth;${X};textured;--spp;2;--gather;4;--smooth;--light-choice;permutation")
  list(POP_FRONT spec name scene solution)
  run(${RENDER} ${scene} ${OUT}/${solution}.sol -o ${OUT}/${name}.exr --threads 2 ${spec})
  list(APPEND renders ${name})
endforeach()

set(lines "")
foreach(n ${names})
  file(SHA256 ${OUT}/${n} h)
  string(APPEND lines "${h}  ${n}\n")
endforeach()
# The solution file's bytes but its run time and the checksum over it: format 3 puts the
# seconds (8 bytes) at offset 121 + the length of the sequence's name ("sobol": 126), and
# the checksum in the last 8 bytes.
file(READ ${OUT}/cornell.sol hex HEX)
string(LENGTH "${hex}" size)
math(EXPR tail "${size} - 268 - 16")
string(SUBSTRING "${hex}" 0 252 before)
string(SUBSTRING "${hex}" 268 ${tail} after)
string(SHA256 h "${before}${after}")
string(APPEND lines "${h}  cornell.sol (without its seconds and checksum)\n")
if(UPDATE)
  file(WRITE ${G}/outputs.sha256 "${lines}")
  foreach(r ${renders})
    file(COPY ${OUT}/${r}.exr DESTINATION ${G}/renders)
  endforeach()
  message(STATUS "wrote ${G}/outputs.sha256 and ${G}/renders/")
  return()
endif()
file(READ ${G}/outputs.sha256 expected)
if(NOT lines STREQUAL expected)
  message(FATAL_ERROR "outputs changed:\nexpected\n${expected}\ngot\n${lines}")
endif()
# Pixels exactly equal (the EXR's metadata holds seconds, so not its bytes).
foreach(r ${renders})
  execute_process(COMMAND ${CMP} ${OUT}/${r}.exr ${G}/renders/${r}.exr --fail 0 --warn 0 --failpercent 0 --warnpercent 0
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the render ${r} changed:\n${out}")
  endif()
endforeach()
