// What the glTF reader refuses before it reads a document (internal; document.hpp).

#include "document.hpp"

#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "../../text.hpp"
#include "glb.hpp"

namespace qmcrad::scene::detail {

namespace {

// Geometry compression qmcrad does not decode (Draco and EXT_meshopt_compression it does:
// rewrite.hpp), whose accessors mean nothing without its decoder: KHR_meshopt_compression,
// the Khronos successor, whose newer codecs Debian's meshoptimizer 0.18 cannot read.
bool is_compression(const std::string& e) { return e == "KHR_meshopt_compression"; }

// The refusal of a required extension that qmcrad does not read, with a hint true of it.
std::string required_extension_error(const std::string& e) {
  std::string hint = "remove the requirement, or what the extension adds, with a glTF editor";
  if (is_compression(e)) hint = "its meshes are compressed: write it uncompressed with a tool that decodes " + e + " first";
  return "/extensionsRequired: the file requires " + e + ", which qmcrad does not read (" + hint + ")";
}

// The JSON of a .gltf, or of a .glb's first chunk (null when it is not JSON).
nlohmann::json document(const std::string& content, bool binary) {
  std::string_view text = content;
  if (binary) {
    const auto chunks = detail::glb_chunks(content);
    if (!chunks) return nullptr;
    text = chunks->json;
  }
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  return doc.is_object() ? doc : nlohmann::json(nullptr);
}

}  // namespace

// When tinygltf refuses a file, the reason a user can act on, named by its JSON pointer:
// a required compression (its accessors have no buffer view, which tinygltf 2.7 calls
// "invalid bufferView"), or a buffer whose file is not there (tinygltf's "File not
// found" names the file, not which buffer wants it).
// The refusal: invalid (a file's own fault) or unreadable (a file it names is missing).
std::optional<SceneError> refusal_reason(const std::string& content, bool binary, const std::string& dir,
                                         const std::string& path) {
  const nlohmann::json doc = document(content, binary);
  if (!doc.is_object()) return std::nullopt;
  if (doc.contains("extensionsRequired") && doc["extensionsRequired"].is_array())
    for (const auto& e : doc["extensionsRequired"])
      if (e.is_string() && is_compression(e.get<std::string>()))
        return invalid({path, 0}, required_extension_error(e.get<std::string>()));
  if (doc.contains("buffers") && doc["buffers"].is_array())
    for (std::size_t k = 0; k < doc["buffers"].size(); ++k) {
      const nlohmann::json& b = doc["buffers"][k];
      if (!b.is_object() || !b.contains("uri") || !b["uri"].is_string()) continue;
      const std::string uri = b["uri"].get<std::string>();
      if (uri.compare(0, 5, "data:") == 0) continue;
      const std::string file = detail::join_path(dir, uri);
      std::error_code ec;
      if (!std::filesystem::exists(file, ec))
        return unreadable({path, 0}, "/buffers/" + std::to_string(k) + ": its file '" + uri + "' is not there (" + file + ")");
    }
  return std::nullopt;
}

void check_required_extensions(const tinygltf::Model& model, const std::string& path) {
  // Geometry compression and quantisation change what the accessors hold; refuse them
  // by name rather than read numbers that mean something else.
  static const std::set<std::string> known{
      "KHR_materials_emissive_strength", "KHR_texture_transform", "KHR_materials_unlit", "KHR_lights_punctual",
      "KHR_mesh_quantization",           "EXT_lights_ies",        "EXT_texture_webp"};
  for (const std::string& e : model.extensionsRequired) {
    if (known.count(e)) continue;
    throw invalid({path, 0}, required_extension_error(e));
  }
}

}  // namespace qmcrad::scene::detail
