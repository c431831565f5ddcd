# The daylight factor through qmcrad-render (--points and --grids), where all the light is
# a sky: 100 E / E_h, E_h the sky's illuminance on an unobstructed horizontal plane.
#  - A black open floor under an overcast sky: 100% everywhere. At the defaults (4 samples
#    a point) its 64 grid points were measured within -0.27% and +0.6% of it; 1% allowed.
#  - A black room with a 1 x 1 m opening in its 3 m high roof under a uniform sky: below
#    the opening 100 times the configuration factor of the opening, 3.4129%. The opening
#    is a portal: at the defaults (4 samples a point, each with 128 directions through the
#    portal) measured 3.41290% (7e-4% off; without the portal: 0); 1% of it allowed, the
#    issue's floor. A second point off the opening's axis, 2.2 m below it at (1.3, 0.8,
#    -0.4): the factor of the opening's rectangle from its four corner rectangles (signed),
#    3.40894%, measured 3.40891%.
#  - With the sun (or any other light) there is no daylight factor: no column.
file(MAKE_DIRECTORY ${OUT})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
# The last column of row k (1: the first after the header) of a CSV, and its header's.
function(last_column csv k var header_var)
  file(STRINGS ${csv} rows)
  list(GET rows 0 header)
  list(GET rows ${k} row)
  string(REGEX REPLACE ".*," "" value "${row}")
  string(REGEX REPLACE ".*," "" name "${header}")
  set(${var} ${value} PARENT_SCOPE)
  set(${header_var} ${name} PARENT_SCOPE)
endfunction()

file(WRITE ${OUT}/points.csv "x,y,z,nx,ny,nz\n0.3,0.001,0.2,0,1,0\n-2.1,0.001,1.7,0,1,0\n")
run(${PRE} ${DAY}/open_floor.toml -o ${OUT}/open.sol --paths 20000)
run(${RENDER} ${DAY}/open_floor.toml ${OUT}/open.sol --points ${OUT}/points.csv -o ${OUT}/open.csv)
foreach(k 1 2)
  last_column(${OUT}/open.csv ${k} df name)
  if(NOT name STREQUAL "daylight_factor" OR df LESS 99 OR df GREATER 101)
    message(FATAL_ERROR "the open floor's daylight factor at point ${k}: ${name} ${df} (100 +- 1)")
  endif()
endforeach()
run(${RENDER} ${DAY}/open_floor.toml ${OUT}/open.sol --grids ${OUT}/grids --json)
string(JSON share GET "${out}" grids 0 daylight_factor share_at_or_above_target)
string(JSON mean GET "${out}" grids 0 daylight_factor mean)
string(JSON target GET "${out}" grids 0 daylight_factor target)
if(NOT share EQUAL 1 OR mean LESS 99 OR mean GREATER 101 OR NOT target EQUAL 99)
  message(FATAL_ERROR "the open floor's grid: share ${share}, mean ${mean}, target ${target}")
endif()
file(READ ${OUT}/grids/grids.md md)
if(NOT md MATCHES "DF median")
  message(FATAL_ERROR "grids.md has no daylight factor table:\n${md}")
endif()

file(WRITE ${OUT}/centre.csv "x,y,z,nx,ny,nz\n0,0.001,0,0,1,0\n1.3,0.8,-0.4,0,1,0\n")
run(${PRE} ${DAY}/roof_room.toml -o ${OUT}/roof.sol --paths 20000)
run(${RENDER} ${DAY}/roof_room.toml ${OUT}/roof.sol --points ${OUT}/centre.csv -o ${OUT}/roof.csv)
last_column(${OUT}/roof.csv 1 df name)
if(df LESS 3.3788 OR df GREATER 3.4470)  # 3.4129 +- 1%
  message(FATAL_ERROR "the daylight factor below the roof opening: ${df}% (3.4129% +- 1%)")
endif()
last_column(${OUT}/roof.csv 2 df name)
if(df LESS 3.3748 OR df GREATER 3.4430)  # 3.40894 +- 1%
  message(FATAL_ERROR "the daylight factor off the roof opening's axis: ${df}% (3.40894% +- 1%)")
endif()

run(${PRE} ${DAY}/clear.toml -o ${OUT}/clear.sol --paths 20000)
run(${RENDER} ${DAY}/clear.toml ${OUT}/clear.sol --points ${OUT}/points.csv -o ${OUT}/clear.csv)
last_column(${OUT}/clear.csv 1 df name)
if(name STREQUAL "daylight_factor")
  message(FATAL_ERROR "a daylight factor with the sun in the sky")
endif()
