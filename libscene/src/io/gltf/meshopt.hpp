#pragma once
// EXT_meshopt_compression (internal), which gltfpack and many web pipelines write: a buffer
// view's bytes compressed by meshoptimizer's codecs, the view itself pointing at a fallback
// buffer that usually holds nothing. Debian's tinygltf 2.7 cannot decode it, so the file is
// decoded before tinygltf reads it (rewrite.hpp) with libmeshoptimizer: each compressed
// view's bytes (attributes, triangles or an index sequence, then the octahedral,
// quaternion or exponential filter) are appended to the merged buffer and the view pointed
// at them. What the views then hold is what the accessors read as written, quantised or not
// (KHR_mesh_quantization: accessors.cpp).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace qmcrad::scene::detail {

inline constexpr const char* kMeshopt = "EXT_meshopt_compression";

/// Whether buffer k of doc is a meshopt fallback (its data only for readers without the
/// extension, usually none).
bool is_meshopt_fallback(const nlohmann::json& buffer);

/// Where a buffer's bytes lie in the merged binary.
struct BufferSpan {
  std::size_t offset = 0, size = 0;
};

/// Decodes every compressed buffer view of doc from bin, where buffer k's bytes are
/// spans[k]: the decoded bytes appended to bin, the view made {buffer 0, its offset in
/// bin} and marked in decoded (by view index). Throws SceneError (Invalid, naming the
/// JSON pointer) for a view that does not decode or whose sizes disagree.
void decode_meshopt_views(nlohmann::json& doc, std::string& bin, const std::vector<BufferSpan>& spans, std::vector<bool>& decoded,
                          const std::string& path);

}  // namespace qmcrad::scene::detail
