#pragma once
// What the glTF reader's parts share (internal; io/gltf/): the document tinygltf read, the
// file's path, and what it is read into. Every problem is named by its JSON pointer
// (/meshes/2/primitives/0/indices), the way the Khronos validator names them: glTF has no
// lines worth naming (a .glb is binary, and exporters write a .gltf's JSON on one line).
//   reader.cpp     the scene graph: nodes and their transforms, meshes and primitives
//   document.cpp   what is refused before reading: required extensions, missing buffers
//   accessors.cpp  the buffers' numbers: accessors, quantisation, sparse substitutions
//   materials.cpp  materials and their textures
//   punctual.cpp   cameras and KHR_lights_punctual lights
//   rewrite.cpp    what tinygltf cannot read as written, rewritten before it reads the
//                  file: buffers cut to their byteLength, the decoders below
//   draco.cpp      KHR_draco_mesh_compression's primitives decoded
//   meshopt.cpp    EXT_meshopt_compression's buffer views decoded
//   glb.cpp        the GLB container (the reader's and the export's)
//   export.cpp     the writer: a scene or a solution as a .glb
// A glTF extension lands in the file of what it extends; one that changes what the buffers
// hold is decoded before tinygltf reads them, as Draco and meshopt are.

#include <string>

#include <tiny_gltf.h>

#include "qmcrad/scene/import.hpp"

#include "../../text.hpp"

namespace qmcrad::scene::detail {

struct GltfRead {
  std::string path;
  const tinygltf::Model& model;
  bool quantized;  // KHR_mesh_quantization in extensionsUsed: integer positions and normals
  MeshData& mesh;  // what the file is read into

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw invalid({path, 0}, where + ": " + what);
  }
  void warn(const std::string& what) const { mesh.warnings.push_back({{path, 0}, what}); }
};

// The JSON pointer of an element of a top-level array: /array/index.
inline std::string pointer(const std::string& array, int index) { return "/" + array + "/" + std::to_string(index); }

}  // namespace qmcrad::scene::detail
