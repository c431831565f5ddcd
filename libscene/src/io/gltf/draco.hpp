#pragma once
// KHR_draco_mesh_compression (internal): Debian's tinygltf 2.7 is built without Draco and
// refuses a compressed primitive's accessors (they have no buffer view), so the file is
// decoded before tinygltf reads it (rewrite.hpp): every compressed primitive's geometry is
// decoded with libdraco into floats and indices appended to the merged buffer, its
// accessors pointed at them, and the extension dropped from the document.

#include <string>

#include <nlohmann/json.hpp>

namespace qmcrad::scene::detail {

inline constexpr const char* kDraco = "KHR_draco_mesh_compression";

/// Decodes every Draco-compressed primitive of doc, whose buffer views all lie in bin
/// (buffer 0). Throws SceneError (Invalid, naming the JSON pointer) for one that does not
/// decode to what the primitive names.
void decode_draco_primitives(nlohmann::json& doc, std::string& bin, const std::string& path);

}  // namespace qmcrad::scene::detail
