#pragma once
// The document rewritten ahead of tinygltf (internal), as one GLB in memory, when Debian's
// tinygltf 2.7 cannot read it as written:
//  - a buffer whose file or data URI holds more bytes than its byteLength says (exporters
//    that pad; three.js and Blender read the first byteLength bytes, tinygltf refuses
//    "File size mismatch"): its first byteLength bytes, with a warning; one that holds
//    fewer is refused naming the buffer;
//  - EXT_meshopt_compression's buffer views decoded (meshopt.cpp), its fallback buffers
//    (placeholders that hold no data) dropped;
//  - KHR_draco_mesh_compression's primitives decoded (draco.cpp).
// The buffers are merged into one, each 4-byte aligned, and the buffer views renumbered
// into it; the decoders append what they decode to it.

#include <optional>
#include <string>
#include <vector>

namespace qmcrad::scene::detail {

struct Rewritten {
  std::vector<unsigned char> glb;
  std::vector<std::string> warnings;  // each naming its JSON pointer
};

/// The file's content (binary: a GLB) rewritten, or nothing when tinygltf reads it as it
/// is. dir: where its external buffers are. Throws SceneError naming the JSON pointer:
/// Invalid for data that does not decode or a buffer shorter than it says, Unreadable for
/// a buffer's file that cannot be read.
std::optional<Rewritten> rewrite_document(const std::string& content, bool binary, const std::string& dir,
                                          const std::string& path);

}  // namespace qmcrad::scene::detail
