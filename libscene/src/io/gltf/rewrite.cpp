// The document rewritten ahead of tinygltf (rewrite.hpp): buffers merged and cut to their
// declared lengths, meshopt and Draco decoded.

#include "rewrite.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "../../text.hpp"
#include "draco.hpp"
#include "glb.hpp"
#include "json_fields.hpp"
#include "meshopt.hpp"

namespace qmcrad::scene::detail {

namespace {

using nlohmann::json;

bool uses(const json& doc, const char* extension) {
  const json used = doc.value("extensionsUsed", json::array());
  return used.is_array() && std::find(used.begin(), used.end(), extension) != used.end();
}

// Whether buffer k's external file holds a number of bytes other than its byteLength
// (tinygltf's "File size mismatch"), or is a Git LFS pointer; data URIs and GLB chunks
// tinygltf reads as they come.
bool external_size_differs(const json& b, const std::string& dir) {
  if (!b.is_object() || !b.contains("uri") || !b["uri"].is_string() || !b.contains("byteLength") ||
      !b["byteLength"].is_number_unsigned())
    return false;
  const std::string uri = b["uri"].get<std::string>();
  if (uri.compare(0, 5, "data:") == 0) return false;
  std::error_code ec;
  const std::string file = join_path(dir, uri);
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) return false;
  if (size != b["byteLength"].get<std::uint64_t>()) return true;
  // A Git LFS pointer (about 130 bytes) of a buffer that happens to be as long.
  if (size > 1024) return false;
  std::ifstream in(file, std::ios::binary);
  std::string head(40, '\0');
  in.read(head.data(), 40);
  return is_lfs_pointer(head);
}

// Every buffer's bytes one after another (each 4-byte aligned; buffer 0 of a GLB is its
// BIN chunk; a meshopt fallback holds nothing), each cut to its byteLength, with where
// each lies.
std::string merged_buffers(const json& doc, const std::string& bin, const std::string& dir, const std::string& path,
                           std::vector<BufferSpan>& spans, std::vector<std::string>& warnings) {
  std::string out;
  const json buffers = doc.value("buffers", json::array());
  for (std::size_t k = 0; k < buffers.size(); ++k) {
    while (out.size() % 4) out.push_back('\0');
    const std::string where = "/buffers/" + std::to_string(k);
    const json& b = buffers[k];
    spans.push_back({out.size(), 0});
    if (is_meshopt_fallback(b)) continue;
    std::string data, what = "its data";
    if (!b.contains("uri")) {
      if (k != 0) throw invalid({path, 0}, where + ": a buffer without a uri that is not a GLB's first");
      data = bin;
      what = "the GLB's BIN chunk";
    } else {
      const std::string uri = b["uri"].is_string() ? b["uri"].get<std::string>() : std::string{};
      if (uri.compare(0, 5, "data:") == 0) {
        const auto decoded = data_uri_bytes(uri);
        if (!decoded) throw invalid({path, 0}, where + ": its data URI is not base64");
        data = *decoded;
        what = "its data URI";
      } else {
        data = read_file(join_path(dir, uri));
        what = "its file '" + uri + "'";
      }
    }
    if (is_lfs_pointer(data))
      throw invalid({path, 0}, where + ": " + what + " is a Git LFS pointer, not the data (run git lfs pull where it came from)");
    const std::size_t declared = whole_field(b, "byteLength", 0, where, path);
    if (data.size() < declared)
      throw invalid({path, 0}, where + ": " + what + " holds " + std::to_string(data.size()) +
                                   " bytes, fewer than its byteLength " + std::to_string(declared));
    // A GLB's BIN chunk is padded to 4 bytes; anything else longer is said.
    if (data.size() > declared && (b.contains("uri") || data.size() - declared > 3))
      warnings.push_back(where + ": " + what + " holds " + std::to_string(data.size()) + " bytes, " +
                         std::to_string(data.size() - declared) + " more than its byteLength " + std::to_string(declared) +
                         "; the first " + std::to_string(declared) + " are read");
    data.resize(declared);
    spans.back().size = declared;
    out += data;
  }
  return out;
}

// The buffer views not decoded from meshopt, renumbered into the merged buffer.
void renumber_views(json& doc, const std::vector<BufferSpan>& spans, const std::vector<bool>& decoded, const std::string& path) {
  if (!doc.contains("bufferViews") || !doc["bufferViews"].is_array()) return;
  const json buffers = doc.value("buffers", json::array());
  for (std::size_t k = 0; k < doc["bufferViews"].size(); ++k) {
    json& v = doc["bufferViews"][k];
    if ((k < decoded.size() && decoded[k]) || !v.is_object()) continue;
    const std::string where = "/bufferViews/" + std::to_string(k);
    const auto b = whole_field(v, "buffer", 0, where, path);
    if (b >= spans.size()) continue;  // tinygltf names the bad index
    if (is_meshopt_fallback(buffers[b]))
      throw invalid({path, 0}, "/bufferViews/" + std::to_string(k) + ": it lies in buffer " + std::to_string(b) +
                                   ", a meshopt fallback that holds no data, and is not compressed");
    v["byteOffset"] = whole_field(v, "byteOffset", 0, where, path) + spans[b].offset;
    v["buffer"] = 0;
  }
}

std::optional<Rewritten> rewrite(const std::string& content, bool binary, const std::string& dir, const std::string& path) {
  std::string_view text = content, bin;
  if (binary) {
    const auto chunks = glb_chunks(content);
    if (!chunks) return std::nullopt;
    text = chunks->json;
    bin = chunks->bin;
  }
  json doc = json::parse(text, nullptr, false);
  if (!doc.is_object()) return std::nullopt;
  const bool draco = uses(doc, kDraco), meshopt = uses(doc, kMeshopt);
  const json buffers = doc.value("buffers", json::array());
  const bool sizes = buffers.is_array() &&
                     std::any_of(buffers.begin(), buffers.end(), [&](const json& b) { return external_size_differs(b, dir); });
  if (!draco && !meshopt && !sizes) return std::nullopt;
  Rewritten out;
  std::vector<BufferSpan> spans;
  std::string merged = merged_buffers(doc, std::string(bin), dir, path, spans, out.warnings);
  std::vector<bool> decoded;
  if (meshopt) decode_meshopt_views(doc, merged, spans, decoded, path);
  renumber_views(doc, spans, decoded, path);
  if (draco) decode_draco_primitives(doc, merged, path);
  for (const char* list : {"extensionsUsed", "extensionsRequired"})
    if (doc.contains(list) && doc[list].is_array()) {
      json& l = doc[list];
      l.erase(std::remove_if(l.begin(), l.end(), [](const json& e) { return e == kDraco || e == kMeshopt; }), l.end());
    }
  doc["buffers"] = json::array({{{"byteLength", merged.size()}}});
  out.glb = glb_container(doc.dump(), merged);
  return out;
}

}  // namespace

std::optional<Rewritten> rewrite_document(const std::string& content, bool binary, const std::string& dir,
                                          const std::string& path) {
  try {
    return rewrite(content, binary, dir, path);
  } catch (const json::exception& e) {
    // A field of a buffer, a buffer view or a compressed primitive of the wrong JSON type
    // ("bufferView": "x"): nlohmann's message without its "[json.exception...] " tag.
    std::string what = e.what();
    if (const auto tag = what.find("] "); tag != std::string::npos) what.erase(0, tag + 2);
    throw invalid({path, 0}, "a buffer, buffer view or compressed primitive has a field of the wrong type (" + what + ")");
  }
}

}  // namespace qmcrad::scene::detail
