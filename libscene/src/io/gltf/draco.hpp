#pragma once
// KHR_draco_mesh_compression (internal): Debian's tinygltf 2.7 is built without Draco and
// refuses a compressed primitive's accessors (they have no buffer view), so the file is
// decoded before tinygltf reads it: every compressed primitive's geometry is decoded with
// libdraco into a buffer of floats and indices, its accessors pointed at them, and the
// extension dropped from the document. The result is the same document as a GLB in memory.

#include <optional>
#include <string>
#include <vector>

namespace qmcrad::scene::detail {

/// The file's content with its Draco-compressed primitives decoded, as GLB bytes; nothing
/// when the file uses no Draco. dir: where its external buffers are. Throws SceneError
/// (Invalid, naming the JSON pointer) for a compressed primitive that does not decode, and
/// (Unreadable) for a buffer that cannot be read.
std::optional<std::vector<unsigned char>> decode_draco(const std::string& content, bool binary, const std::string& dir,
                                                       const std::string& path);

}  // namespace qmcrad::scene::detail
