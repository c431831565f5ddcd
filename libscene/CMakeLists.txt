# libscene: mesh import, validation, cleanup, ray casting. Knows no solver.
find_package(OpenMesh REQUIRED)  # no version: the Debian package ships no version file
find_package(tomlplusplus 3 REQUIRED)
find_package(embree 3.13 REQUIRED)
qmcrad_library(scene
  SOURCES
    src/geometry.cpp
    src/scene.cpp
    src/text.cpp
    src/triangulate.cpp
    src/obj.cpp
    src/openmesh_io.cpp
    src/scene_file.cpp
    src/ray_caster.cpp
  PRIVATE_LINKS OpenMeshCore tomlplusplus::tomlplusplus embree)
# OpenMesh's PropertyT::push_back() pushes an uninitialised VectorT (the "garbage colours"
# fault of DEPENDENCIES.md); g++ warns inside OpenMesh's headers. Our code initialises
# what it reads, so the warning is silenced for this one file.
set_source_files_properties(src/openmesh_io.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
