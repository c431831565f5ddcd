#pragma once
// glTF materials as radiosity materials (internal; materials.cpp).

#include <cstdint>
#include <string>
#include <vector>

#include "gltf_read.hpp"

namespace qmcrad::scene::detail {

// What the materials leave for the rest of the reader: per glTF material whether it is
// doubleSided and the warnings to give once a triangle uses it, and how many texture
// coordinate sets the maps read.
struct GltfMaterials {
  std::vector<std::uint8_t> double_sided;
  std::vector<std::vector<std::string>> warnings;
  std::uint32_t texcoord_sets = 0;
};

// Appends to r.mesh the default material (index 0), then every glTF material's (material
// k at k + 1), and their textures.
GltfMaterials read_materials(const GltfRead& r);

}  // namespace qmcrad::scene::detail
