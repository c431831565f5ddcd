#pragma once
// glTF cameras and KHR_lights_punctual lights (internal; punctual.cpp), placed by their
// node's world transform.

#include <string>

#include "gltf_read.hpp"
#include "transform.hpp"

namespace qmcrad::scene::detail {

// Camera index of a node at node_where as a pinhole appended to r.mesh (perspective ones;
// another is skipped with a warning): it looks down the node's -z with +y up.
void add_camera(const GltfRead& r, int index, const Mat4& world, const std::string& node_where);

// A KHR_lights_punctual light of a node appended to r.mesh: point and spot in candela,
// directional in lux, its colour (linear) the hue; it shines down the node's -z (from its
// origin). A black light or one of intensity 0 is skipped with a warning.
void add_light(const GltfRead& r, int index, const Mat4& world, const std::string& node_where);

}  // namespace qmcrad::scene::detail
