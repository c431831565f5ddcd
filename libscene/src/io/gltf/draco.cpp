// KHR_draco_mesh_compression decoded ahead of tinygltf (draco.hpp).

#include "draco.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include <draco/compression/decode.h>
#include <draco/mesh/mesh.h>
#include <nlohmann/json.hpp>

#include "../../text.hpp"
#include "glb.hpp"

namespace qmcrad::scene::detail {

namespace {

using nlohmann::json;
constexpr const char* kDraco = "KHR_draco_mesh_compression";

// Base64 (RFC 4648) of a data URI's payload; nothing when it is not valid base64.
std::optional<std::string> base64(std::string_view s) {
  std::string out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char c : s) {
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    else if (c == '=')
      break;
    else
      return std::nullopt;
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((acc >> bits) & 0xFF));
    }
  }
  return out;
}

// The document's buffers, one after another in one binary (each 4-byte aligned), with the
// buffer views renumbered into it: buffer 0 of a GLB is its BIN chunk.
std::string merged_buffers(json& doc, const std::string& bin, const std::string& dir, const std::string& path) {
  std::string out;
  std::vector<std::size_t> offset;
  const json buffers = doc.value("buffers", json::array());
  for (std::size_t k = 0; k < buffers.size(); ++k) {
    while (out.size() % 4) out.push_back('\0');
    offset.push_back(out.size());
    const std::string where = "/buffers/" + std::to_string(k);
    if (!buffers[k].contains("uri")) {
      if (k != 0) throw invalid({path, 0}, where + ": a buffer without a uri that is not a GLB's first");
      out += bin;
      continue;
    }
    const std::string uri = buffers[k]["uri"].get<std::string>();
    if (uri.compare(0, 5, "data:") == 0) {
      const std::size_t comma = uri.find(',');
      const auto data = comma == std::string::npos ? std::nullopt : base64(std::string_view(uri).substr(comma + 1));
      if (!data) throw invalid({path, 0}, where + ": its data URI is not base64");
      out += *data;
    } else {
      out += read_file(join_path(dir, uri));
    }
  }
  for (json& v : doc["bufferViews"]) {
    const auto b = v.value("buffer", std::size_t{0});
    if (b >= offset.size()) continue;  // tinygltf names the bad index
    v["byteOffset"] = v.value("byteOffset", std::size_t{0}) + offset[b];
    v["buffer"] = 0;
  }
  return out;
}

// Appends bytes to the binary as a new buffer view; its index.
std::size_t add_view(json& doc, std::string& bin, const void* data, std::size_t bytes) {
  while (bin.size() % 4) bin.push_back('\0');
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}});
  bin.append(static_cast<const char*>(data), bytes);
  return doc["bufferViews"].size() - 1;
}

// One compressed primitive decoded: its indices and attributes as new views, its
// accessors pointed at them (floats and unsigned ints), the extension removed.
void decode_primitive(json& doc, std::string& bin, json& prim, const std::string& where, const std::string& path) {
  const json& ext = prim["extensions"][kDraco];
  const auto view = ext.value("bufferView", std::size_t{0});
  if (!ext.contains("bufferView") || view >= doc["bufferViews"].size())
    throw invalid({path, 0}, where + "/extensions/" + kDraco + ": no bufferView of the compressed data");
  const json& v = doc["bufferViews"][view];
  const auto at = v.value("byteOffset", std::size_t{0}), length = v.value("byteLength", std::size_t{0});
  if (at > bin.size() || length > bin.size() - at)
    throw invalid({path, 0}, where + "/extensions/" + kDraco + ": its bufferView lies outside the buffer");
  draco::DecoderBuffer buffer;
  buffer.Init(bin.data() + at, length);
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok())
    throw invalid({path, 0},
                  where + "/extensions/" + kDraco + ": Draco cannot decode it (" + decoded.status().error_msg_string() + ")");
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  std::vector<std::uint32_t> indices;
  indices.reserve(3 * mesh->num_faces());
  for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f)
    for (std::size_t k = 0; k < 3; ++k) indices.push_back(mesh->face(f)[k].value());
  json& accessors = doc["accessors"];
  auto point = [&](const std::string& name, std::size_t accessor, std::size_t view_index, std::size_t count, int type) {
    if (accessor >= accessors.size())
      throw invalid({path, 0}, where + "/" + name + ": accessor " + std::to_string(accessor) + " does not exist");
    json& a = accessors[accessor];
    a["bufferView"] = view_index;
    a["byteOffset"] = 0;
    a["componentType"] = type;
    a["count"] = count;
    a.erase("normalized");
    a.erase("sparse");
  };
  if (prim.contains("indices"))
    point("indices", prim["indices"].get<std::size_t>(), add_view(doc, bin, indices.data(), 4 * indices.size()), indices.size(),
          5125);
  const json attributes = ext.contains("attributes") ? ext["attributes"] : json::object();
  for (const auto& [name, id] : attributes.items()) {
    const draco::PointAttribute* att = mesh->GetAttributeByUniqueId(id.get<std::uint32_t>());
    if (!att || !prim["attributes"].contains(name))
      throw invalid({path, 0},
                    where + "/extensions/" + kDraco + "/attributes/" + name + ": attribute " + id.dump() + " is not in the data");
    const int n = att->num_components();
    std::vector<float> values(static_cast<std::size_t>(n) * mesh->num_points());
    for (draco::PointIndex p(0); p < mesh->num_points(); ++p)
      att->ConvertValue<float>(att->mapped_index(p), static_cast<std::int8_t>(n),
                               values.data() + static_cast<std::size_t>(n) * p.value());
    point("attributes/" + name, prim["attributes"][name].get<std::size_t>(), add_view(doc, bin, values.data(), 4 * values.size()),
          mesh->num_points(), 5126);
  }
  prim["extensions"].erase(kDraco);
  if (prim["extensions"].empty()) prim.erase("extensions");
}

}  // namespace

std::optional<std::vector<unsigned char>> decode_draco(const std::string& content, bool binary, const std::string& dir,
                                                       const std::string& path) {
  std::string_view text = content, bin;
  if (binary) {
    const auto chunks = glb_chunks(content);
    if (!chunks) return std::nullopt;
    text = chunks->json;
    bin = chunks->bin;
  }
  json doc = json::parse(text, nullptr, false);
  if (!doc.is_object()) return std::nullopt;
  const json used = doc.value("extensionsUsed", json::array());
  if (std::find(used.begin(), used.end(), kDraco) == used.end()) return std::nullopt;
  std::string merged = merged_buffers(doc, std::string(bin), dir, path);
  json& meshes = doc["meshes"];
  for (std::size_t m = 0; m < meshes.size(); ++m)
    for (std::size_t p = 0; p < meshes[m].value("primitives", json::array()).size(); ++p) {
      json& prim = meshes[m]["primitives"][p];
      if (prim.contains("extensions") && prim["extensions"].contains(kDraco))
        decode_primitive(doc, merged, prim, "/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(p), path);
    }
  for (const char* list : {"extensionsUsed", "extensionsRequired"})
    if (doc.contains(list)) {
      json& l = doc[list];
      l.erase(std::remove(l.begin(), l.end(), kDraco), l.end());
    }
  doc["buffers"] = json::array({{{"byteLength", merged.size()}}});
  return glb_container(doc.dump(), merged);
}

}  // namespace qmcrad::scene::detail
