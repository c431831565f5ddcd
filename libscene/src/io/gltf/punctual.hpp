#pragma once
// glTF cameras, KHR_lights_punctual and EXT_lights_ies lights (internal; punctual.cpp),
// placed by their node's world transform.

#include <map>
#include <memory>
#include <string>

#include "qmcrad/scene/photometric.hpp"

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

// The light profiles of EXT_lights_ies read so far, by index (each read once).
using IesProfiles = std::map<int, std::shared_ptr<const PhotometricTable>>;

// An EXT_lights_ies light (node.extensions.EXT_lights_ies, ext) appended to r.mesh: a
// goniometric light of its profile (an IES file by uri, a data URI or a buffer view), its
// candela times multiplier and colour (a multiplier per channel, clamped to [0, 1], as the
// extension says), aimed down the node's -z with C = 0 (types B and A: the measured up)
// along its +x. Tilt data apply by the tilt from glTF's down (-y). A black light or one of
// multiplier 0 is skipped with a warning.
void add_ies_light(const GltfRead& r, const tinygltf::Value& ext, const Mat4& world, const std::string& node_where,
                   IesProfiles& profiles);

}  // namespace qmcrad::scene::detail
