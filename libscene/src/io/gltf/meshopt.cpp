// EXT_meshopt_compression decoded ahead of tinygltf (meshopt.hpp, rewrite.hpp).

#include "meshopt.hpp"

#include <cstdint>
#include <limits>

#include <meshoptimizer.h>

#include "../../text.hpp"
#include "json_fields.hpp"

namespace qmcrad::scene::detail {

using nlohmann::json;

bool is_meshopt_fallback(const json& buffer) {
  if (!buffer.is_object() || !buffer.contains("extensions") || !buffer["extensions"].is_object()) return false;
  const json& e = buffer["extensions"];
  return e.contains(kMeshopt) && e[kMeshopt].is_object() && e[kMeshopt].value("fallback", false) == true;
}

namespace {

// A whole number field of the extension object, within [lo, hi].
std::size_t field(const json& ext, const char* name, std::size_t lo, std::size_t hi, const std::string& where,
                  const std::string& path) {
  if (!ext.contains(name) || !ext[name].is_number_unsigned())
    throw invalid({path, 0}, where + ": " + name + " is missing or not a whole number");
  const std::uint64_t v = ext[name].get<std::uint64_t>();
  if (v < lo || v > hi)
    throw invalid({path, 0}, where + ": " + name + " " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." +
                                 std::to_string(hi));
  return static_cast<std::size_t>(v);
}

// One view's bytes decoded by its mode and filter.
std::string decode_view(const json& ext, std::string_view src, std::size_t count, std::size_t stride, const std::string& where,
                        const std::string& path) {
  const std::string mode = ext.value("mode", std::string{}), filter = ext.value("filter", std::string("NONE"));
  std::string out(count * stride, '\0');
  auto* dst = reinterpret_cast<unsigned char*>(out.data());
  const auto* in = reinterpret_cast<const unsigned char*>(src.data());
  int rc = -1;
  if (mode == "ATTRIBUTES") {
    if (stride % 4 || stride > 256)
      throw invalid({path, 0},
                    where + ": an ATTRIBUTES view's byteStride " + std::to_string(stride) + " must be a multiple of 4 up to 256");
    rc = meshopt_decodeVertexBuffer(dst, count, stride, in, src.size());
  } else if (mode == "TRIANGLES" || mode == "INDICES") {
    if (stride != 2 && stride != 4)
      throw invalid({path, 0}, where + ": an index view's byteStride " + std::to_string(stride) + " must be 2 or 4");
    if (mode == "TRIANGLES" && count % 3)
      throw invalid({path, 0}, where + ": a TRIANGLES view's count " + std::to_string(count) + " is not a multiple of 3");
    rc = mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(dst, count, stride, in, src.size())
                             : meshopt_decodeIndexSequence(dst, count, stride, in, src.size());
  } else {
    throw invalid({path, 0}, where + ": mode '" + mode + "' is none of ATTRIBUTES, TRIANGLES and INDICES");
  }
  if (rc != 0)
    throw invalid({path, 0}, where + ": meshoptimizer " + std::to_string(MESHOPTIMIZER_VERSION / 1000) + "." +
                                 std::to_string(MESHOPTIMIZER_VERSION % 1000 / 10) + " cannot decode it (error " +
                                 std::to_string(rc) + "; a codec version newer than it reads, or damaged data)");
  if (filter == "NONE") return out;
  if (mode != "ATTRIBUTES") throw invalid({path, 0}, where + ": the " + filter + " filter applies to ATTRIBUTES views only");
  if (filter == "OCTAHEDRAL" && (stride == 4 || stride == 8))
    meshopt_decodeFilterOct(dst, count, stride);
  else if (filter == "QUATERNION" && stride == 8)
    meshopt_decodeFilterQuat(dst, count, stride);
  else if (filter == "EXPONENTIAL" && stride % 4 == 0)
    meshopt_decodeFilterExp(dst, count, stride);
  else
    throw invalid({path, 0}, where + ": filter '" + filter + "' with byteStride " + std::to_string(stride) +
                                 " (OCTAHEDRAL takes 4 or 8, QUATERNION 8, EXPONENTIAL a multiple of 4)");
  return out;
}

}  // namespace

void decode_meshopt_views(json& doc, std::string& bin, const std::vector<BufferSpan>& spans, std::vector<bool>& decoded,
                          const std::string& path) {
  if (!doc.contains("bufferViews") || !doc["bufferViews"].is_array()) return;
  json& views = doc["bufferViews"];
  decoded.assign(views.size(), false);
  const json buffers = doc.value("buffers", json::array());
  for (std::size_t k = 0; k < views.size(); ++k) {
    json& v = views[k];
    if (!v.is_object() || !v.contains("extensions") || !v["extensions"].contains(kMeshopt)) continue;
    const std::string where = "/bufferViews/" + std::to_string(k) + "/extensions/" + kMeshopt;
    const json ext = v["extensions"][kMeshopt];
    if (!ext.is_object()) throw invalid({path, 0}, where + ": not an object");
    if (spans.empty()) throw invalid({path, 0}, where + ": the file has no buffers");
    const std::size_t b = field(ext, "buffer", 0, spans.size() - 1, where, path);
    if (is_meshopt_fallback(buffers[b])) throw invalid({path, 0}, where + ": its buffer " + std::to_string(b) + " is a fallback");
    const std::size_t at = field(ext, "byteOffset", 0, std::numeric_limits<std::uint32_t>::max(), where, path);
    const std::size_t length = field(ext, "byteLength", 0, std::numeric_limits<std::uint32_t>::max(), where, path);
    const std::size_t stride = field(ext, "byteStride", 1, 256, where, path);
    const std::size_t count = field(ext, "count", 1, std::numeric_limits<std::uint32_t>::max() / stride, where, path);
    if (at > spans[b].size || length > spans[b].size - at)
      throw invalid({path, 0}, where + ": bytes " + std::to_string(at) + " to " + std::to_string(at + length) +
                                   " lie outside buffer " + std::to_string(b));
    const std::uint64_t view_length = whole_field(v, "byteLength", 0, "/bufferViews/" + std::to_string(k), path);
    if (view_length != count * stride)
      throw invalid({path, 0}, "/bufferViews/" + std::to_string(k) + ": byteLength " + std::to_string(view_length) +
                                   " is not count x byteStride = " + std::to_string(count * stride) + " of its compressed data");
    // meshoptimizer's codecs spend at least 2 bits on 16 bytes of vertex data (a group's
    // header: 64 to 1), half a byte on a triangle's indices (24 to 1) and a byte on an index
    // of a sequence: a view that claims over 256 times its compressed bytes is damaged, and
    // is refused before anything is allocated for it.
    if (count * stride > 256 * length + 65536)
      throw invalid({path, 0}, where + ": " + std::to_string(count) + " x " + std::to_string(stride) +
                                   " bytes cannot come from " + std::to_string(length) + " compressed bytes");
    const std::string bytes =
        decode_view(ext, std::string_view(bin).substr(spans[b].offset + at, length), count, stride, where, path);
    while (bin.size() % 4) bin.push_back('\0');
    v["buffer"] = 0;
    v["byteOffset"] = bin.size();
    bin += bytes;
    v["extensions"].erase(kMeshopt);
    if (v["extensions"].empty()) v.erase("extensions");
    decoded[k] = true;
  }
}

}  // namespace qmcrad::scene::detail
