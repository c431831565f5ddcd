// KHR_draco_mesh_compression decoded ahead of tinygltf (draco.hpp, rewrite.hpp).

#include "draco.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include <draco/compression/decode.h>
#include <draco/mesh/mesh.h>
#include <nlohmann/json.hpp>

#include "../../text.hpp"
#include "json_fields.hpp"

namespace qmcrad::scene::detail {

namespace {

using nlohmann::json;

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
  const std::string ext_where = where + "/extensions/" + kDraco;
  const auto view = whole_field(ext, "bufferView", 0, ext_where, path);
  if (!ext.contains("bufferView") || view >= doc["bufferViews"].size())
    throw invalid({path, 0}, where + "/extensions/" + kDraco + ": no bufferView of the compressed data");
  const json& v = doc["bufferViews"][view];
  const std::string view_where = "/bufferViews/" + std::to_string(view);
  const auto at = whole_field(v, "byteOffset", 0, view_where, path), length = whole_field(v, "byteLength", 0, view_where, path);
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
    point("indices", whole_value(prim["indices"], where + "/indices", path),
          add_view(doc, bin, indices.data(), 4 * indices.size()), indices.size(), 5125);
  const json attributes = ext.contains("attributes") ? ext["attributes"] : json::object();
  for (const auto& [name, id] : attributes.items()) {
    const draco::PointAttribute* att =
        mesh->GetAttributeByUniqueId(static_cast<std::uint32_t>(whole_value(id, ext_where + "/attributes/" + name, path)));
    if (!att || !prim["attributes"].contains(name))
      throw invalid({path, 0},
                    where + "/extensions/" + kDraco + "/attributes/" + name + ": attribute " + id.dump() + " is not in the data");
    const int n = att->num_components();
    std::vector<float> values(static_cast<std::size_t>(n) * mesh->num_points());
    for (draco::PointIndex p(0); p < mesh->num_points(); ++p)
      att->ConvertValue<float>(att->mapped_index(p), static_cast<std::int8_t>(n),
                               values.data() + static_cast<std::size_t>(n) * p.value());
    point("attributes/" + name, whole_value(prim["attributes"][name], where + "/attributes/" + name, path),
          add_view(doc, bin, values.data(), 4 * values.size()), mesh->num_points(), 5126);
  }
  prim["extensions"].erase(kDraco);
  if (prim["extensions"].empty()) prim.erase("extensions");
}

}  // namespace

void decode_draco_primitives(json& doc, std::string& bin, const std::string& path) {
  json& meshes = doc["meshes"];
  for (std::size_t m = 0; m < meshes.size(); ++m)
    for (std::size_t p = 0; p < meshes[m].value("primitives", json::array()).size(); ++p) {
      json& prim = meshes[m]["primitives"][p];
      if (prim.contains("extensions") && prim["extensions"].contains(kDraco))
        decode_primitive(doc, bin, prim, "/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(p), path);
    }
}

}  // namespace qmcrad::scene::detail
