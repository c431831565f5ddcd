# package.consumer (see CMakeLists.txt). Inputs: BUILD, SOURCE, WORK, LIBDIR, GENERATOR, CXX,
# PKG_CONFIG (empty: the pkg-config build is skipped), PYTHON and PYTHON_DIR (empty: the
# module is not built).
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
foreach(f bin/qmcrad-preprocess bin/qmcrad-render bin/qmcrad-compare include/qmcrad/version.hpp
          include/qmcrad/solver/solve.hpp ${LIBDIR}/cmake/qmcrad/qmcradConfig.cmake ${LIBDIR}/pkgconfig/qmcrad.pc)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install has no ${f}")
  endif()
endforeach()

# A project elsewhere: find_package(qmcrad CONFIG REQUIRED) through CMAKE_PREFIX_PATH only.
file(COPY ${SOURCE}/examples/solve_and_render DESTINATION ${WORK})
run("configuring the example" ${CMAKE_COMMAND} -S ${WORK}/solve_and_render -B ${WORK}/example -G ${GENERATOR}
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=RelWithDebInfo)
run("building the example" ${CMAKE_COMMAND} --build ${WORK}/example)

set(scene ${SOURCE}/data/scenes/cornell-box/scene.toml)
# Every program reads the image module of the prefix, not of the build.
set(ENV{QMCRAD_IMAGE_MODULE} ${prefix}/${LIBDIR}/qmcrad/qmcrad_image_oiio.so)
run("the example" ${WORK}/example/solve_and_render ${scene} ${WORK}/example.exr 100000 4)
message(STATUS "the example printed:\n${out}")
if(NOT out MATCHES "elements [0-9]+" OR NOT out MATCHES "total power [0-9.e+-]+ [0-9.e+-]+ [0-9.e+-]+ W")
  message(FATAL_ERROR "the example printed no figures")
endif()
run("qmcrad-preprocess" ${prefix}/bin/qmcrad-preprocess ${scene} --paths 100000 -o ${WORK}/box.qrs --json)
string(JSON tool_elements GET "${out}" elements)
run("qmcrad-render" ${prefix}/bin/qmcrad-render ${scene} ${WORK}/box.qrs --spp 4 -o ${WORK}/tools.exr)
# Identical: no channel of any pixel may differ at all.
run("comparing the example's image with the tools'" ${prefix}/bin/qmcrad-compare ${WORK}/example.exr ${WORK}/tools.exr
    --fail 0 --warn 0)
message(STATUS "the example's image equals qmcrad-preprocess + qmcrad-render's (${tool_elements} elements)")

if(PKG_CONFIG)
  set(ENV{PKG_CONFIG_PATH} ${prefix}/${LIBDIR}/pkgconfig)
  run("pkg-config" ${PKG_CONFIG} --cflags --libs --static qmcrad)
  string(STRIP "${out}" flags)
  separate_arguments(flags UNIX_COMMAND "${flags}")
  # A shared install outside the loader's paths is found through the program's RPATH, as a
  # user would link it (a static one ignores it).
  run("building the example with pkg-config" ${CXX} -std=c++20 -O2 ${WORK}/solve_and_render/main.cpp -o ${WORK}/pc_example ${flags}
      -Wl,-rpath,${prefix}/${LIBDIR})
  run("the pkg-config example" ${WORK}/pc_example ${scene} ${WORK}/pc.exr 100000 4)
  run("comparing the pkg-config example's image" ${prefix}/bin/qmcrad-compare ${WORK}/pc.exr ${WORK}/tools.exr --fail 0 --warn 0)
  message(STATUS "the pkg-config build's image equals them too")
endif()

if(PYTHON)
  # The module from the prefix alone (not the build's), with the prefix's tools' image.
  set(ENV{PYTHONPATH} ${prefix}/${PYTHON_DIR})
  run("the installed Python module" ${PYTHON} -c "
import os, sys, numpy as np, qmcrad
assert qmcrad.__file__.startswith(os.path.realpath('${prefix}')) or qmcrad.__file__.startswith('${prefix}'), qmcrad.__file__
scene = qmcrad.load_scene('${scene}')
image, stats = qmcrad.render(scene, qmcrad.solve(scene, paths=100000), spp=4)
qmcrad.write_image(image, '${WORK}/python.exr')
print(qmcrad.__version__, qmcrad.__file__)
")
  message(STATUS "python: ${out}")
  run("comparing the Python module's image" ${prefix}/bin/qmcrad-compare ${WORK}/python.exr ${WORK}/tools.exr --fail 0 --warn 0)
  message(STATUS "the installed Python module's image equals them too")
endif()
