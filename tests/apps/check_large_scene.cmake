# scripts/make_large_scene.py: the hall it makes is closed and clean (qmcrad-mesh check
# exits 0 with "closed yes"), has about the triangles asked for, and the analytic furnace
# is exact on it: every particle stays inside (escaped fraction 0, no back-face hit).
# PYTHON, ROOT, MESH, PRE, OUT.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${PYTHON} ${ROOT}/scripts/make_large_scene.py --triangles 20000 ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE count ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "make_large_scene.py: exit ${rc}\n${err}")
endif()
string(STRIP "${count}" count)
if(count LESS 15000 OR count GREATER 25000)
  message(FATAL_ERROR "asked for 20000 triangles, got ${count}")
endif()
execute_process(COMMAND ${MESH} check ${OUT}/scene.toml RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "closed +yes")
  message(FATAL_ERROR "qmcrad-mesh check: exit ${rc}\n${out}\n${err}")
endif()
execute_process(COMMAND ${PRE} ${OUT}/scene.toml --analytic -o ${OUT}/furnace.sol --paths 20000 --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "qmcrad-preprocess: exit ${rc}\n${err}")
endif()
string(JSON escaped GET "${out}" escaped_fraction)
string(JSON back GET "${out}" back_face_hits)
string(JSON triangles GET "${out}" triangles)
if(NOT escaped EQUAL 0 OR NOT back EQUAL 0 OR NOT triangles EQUAL count)
  message(FATAL_ERROR "furnace on the hall: escaped ${escaped}, back-face hits ${back}, ${triangles} triangles\n${out}")
endif()
