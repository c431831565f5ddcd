#pragma once
// glTF accessors (internal): what the reader's parts read of a glTF document's buffers.

#include <string>
#include <vector>

#include "gltf_read.hpp"

namespace qmcrad::scene::detail {

// What an accessor is read for: its component types differ.
enum class Role { Indices, Position, Normal, TexCoord };

// An accessor's elements as doubles (components of each), checked against its buffer:
// its buffer view's elements (zeros without one, glTF 3.6.2.3), then its sparse
// substitutions (3.6.2.3). Integer components are read as they are or, for a normalized
// accessor, mapped to [0, 1] or [-1, 1] (3.11); positions and normals other than floats
// need KHR_mesh_quantization, whose node transforms then dequantise them.
std::vector<double> read_accessor(const GltfRead& r, int index, int want_type, const std::string& where, Role role);

}  // namespace qmcrad::scene::detail
