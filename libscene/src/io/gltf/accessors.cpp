// glTF accessors (internal; accessors.hpp): an accessor's elements read from its buffer
// view, checked against the view and its buffer, then its sparse substitutions.

#include "accessors.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace qmcrad::scene::detail {

namespace {

const char* component_name(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return "unknown";
  }
}

bool unsigned_integer(int type) {
  return type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

// Indices: unsigned integers. Positions and normals: floats, or with KHR_mesh_quantization
// (declared in extensionsUsed) 8- or 16-bit integers, normals normalized signed ones.
void check_component_type(const GltfRead& r, const tinygltf::Accessor& a, const std::string& at, const std::string& where,
                          Role role) {
  const int t = a.componentType;
  const std::string named = std::to_string(t) + " (" + component_name(t) + ")";
  if (role == Role::Indices) {
    if (!unsigned_integer(t)) r.fail(at, "indices must be unsigned bytes, shorts or ints (componentType " + named + ")");
    return;
  }
  if (t == TINYGLTF_COMPONENT_TYPE_FLOAT) return;
  // Texture coordinates may also be normalized unsigned bytes or shorts (glTF 3.7.2.1).
  if (role == Role::TexCoord && a.normalized &&
      (t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT))
    return;
  const bool small = t == TINYGLTF_COMPONENT_TYPE_BYTE || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                     t == TINYGLTF_COMPONENT_TYPE_SHORT || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  if (!small) r.fail(at, "componentType " + named + " where FLOAT (5126) is needed (" + where + ")");
  if (!r.quantized)
    r.fail(at, "componentType " + named + " where FLOAT (5126) is needed (" + where +
                   "): integer positions and normals need KHR_mesh_quantization, which the file does not declare in "
                   "extensionsUsed");
  if (role == Role::Normal && (!a.normalized || (t != TINYGLTF_COMPONENT_TYPE_BYTE && t != TINYGLTF_COMPONENT_TYPE_SHORT)))
    r.fail(at, "componentType " + named + (a.normalized ? "" : ", not normalized,") + " for " + where +
                   ": KHR_mesh_quantization allows normalized BYTE or SHORT normals");
}

// One component: an integer as it is or normalized (glTF 3.11: unsigned c / (2^n - 1),
// signed max(c / (2^(n-1) - 1), -1)), or a float.
double component(const unsigned char* p, int type, bool normalized) {
  auto get = [p](auto v) {
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double c = get(std::int8_t{});
      return normalized ? std::max(c / 127.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double c = get(std::int16_t{});
      return normalized ? std::max(c / 32767.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double c = get(std::uint16_t{});
      return normalized ? c / 65535.0 : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return get(std::uint32_t{});
    default: return static_cast<double>(get(float{}));
  }
}

// count elements of comps components each, element k at byte offset + k stride of
// buffer view `view`: checked against the view and its buffer, floats checked finite.
struct Elements {
  int view;
  std::size_t offset, stride, count, comps;
  int type;
  bool normalized;
};
void read_elements(const GltfRead& r, const Elements& e, const std::string& at, const std::string& what, double* out) {
  if (e.view < 0 || e.view >= static_cast<int>(r.model.bufferViews.size()))
    r.fail(at, "bufferView " + std::to_string(e.view) + " does not exist");
  const tinygltf::BufferView& v = r.model.bufferViews[static_cast<std::size_t>(e.view)];
  if (v.buffer < 0 || v.buffer >= static_cast<int>(r.model.buffers.size()))
    r.fail(pointer("bufferViews", e.view), "buffer " + std::to_string(v.buffer) + " does not exist");
  const std::vector<unsigned char>& data = r.model.buffers[static_cast<std::size_t>(v.buffer)].data;
  const auto size = static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(e.type)));
  // The last byte read, in the view and in the buffer (unsigned arithmetic: no overflow
  // for counts below 2^40 and strides below 256).
  const std::size_t last = e.offset + (e.count - 1) * e.stride + e.comps * size;
  if (last > v.byteLength)
    r.fail(at, "its " + std::to_string(e.count) + " " + what + " run past the end of bufferView " + std::to_string(e.view) +
                   " (" + std::to_string(last) + " > " + std::to_string(v.byteLength) + " bytes)");
  if (v.byteOffset + v.byteLength > data.size())
    r.fail(pointer("bufferViews", e.view), "it runs past the end of buffer " + std::to_string(v.buffer) + " (" +
                                               std::to_string(v.byteOffset + v.byteLength) + " > " + std::to_string(data.size()) +
                                               " bytes; a truncated or missing .bin?)");
  const unsigned char* base = data.data() + v.byteOffset + e.offset;
  for (std::size_t k = 0; k < e.count; ++k)
    for (std::size_t c = 0; c < e.comps; ++c) {
      const double value = component(base + k * e.stride + c * size, e.type, e.normalized);
      if (!std::isfinite(value)) r.fail(at, "element " + std::to_string(k) + " is not finite");
      out[k * e.comps + c] = value;
    }
}

// The sparse substitutions: count strictly increasing indices below the accessor's count,
// and as many tightly packed elements of the accessor's type.
void apply_sparse(const GltfRead& r, const tinygltf::Accessor& a, const std::string& at, std::size_t comps,
                  std::vector<double>& out) {
  const std::string sat = at + "/sparse";
  const auto& s = a.sparse;
  if (s.count < 1 || static_cast<std::size_t>(s.count) > a.count)
    r.fail(sat, "count " + std::to_string(s.count) + " is not between 1 and the accessor's count " + std::to_string(a.count));
  const auto n = static_cast<std::size_t>(s.count);
  const int it = s.indices.componentType;
  if (!unsigned_integer(it))
    r.fail(sat + "/indices", std::string("componentType ") + std::to_string(it) + " (" + component_name(it) +
                                 ") where UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT is needed");
  std::vector<double> idx(n);
  const auto isize = static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(it)));
  read_elements(r, {s.indices.bufferView, static_cast<std::size_t>(s.indices.byteOffset), isize, n, 1, it, false},
                sat + "/indices", "indices", idx.data());
  for (std::size_t k = 0; k < n; ++k) {
    if (idx[k] >= static_cast<double>(a.count))
      r.fail(sat + "/indices", "index " + std::to_string(static_cast<std::uint64_t>(idx[k])) + " (at " + std::to_string(k) +
                                   ") is not below the accessor's count " + std::to_string(a.count));
    if (k > 0 && idx[k] <= idx[k - 1])
      r.fail(sat + "/indices", "index " + std::to_string(static_cast<std::uint64_t>(idx[k])) + " (at " + std::to_string(k) +
                                   ") does not increase on the one before it");
  }
  std::vector<double> values(n * comps);
  const auto size = static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType)));
  read_elements(
      r,
      {s.values.bufferView, static_cast<std::size_t>(s.values.byteOffset), comps * size, n, comps, a.componentType, a.normalized},
      sat + "/values", "values", values.data());
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t c = 0; c < comps; ++c) out[static_cast<std::size_t>(idx[k]) * comps + c] = values[k * comps + c];
}

}  // namespace

std::vector<double> read_accessor(const GltfRead& r, int index, int want_type, const std::string& where, Role role) {
  if (index < 0 || index >= static_cast<int>(r.model.accessors.size()))
    r.fail(where, "accessor " + std::to_string(index) + " does not exist");
  const std::string at = pointer("accessors", index);
  const tinygltf::Accessor& a = r.model.accessors[static_cast<std::size_t>(index)];
  if (a.type != want_type)
    r.fail(at, std::string("type ") +
                   (a.type == TINYGLTF_TYPE_SCALAR ? "SCALAR"
                    : a.type == TINYGLTF_TYPE_VEC2 ? "VEC2"
                    : a.type == TINYGLTF_TYPE_VEC3 ? "VEC3"
                    : a.type == TINYGLTF_TYPE_VEC4 ? "VEC4"
                                                   : "other") +
                   " where " +
                   (want_type == TINYGLTF_TYPE_SCALAR ? "SCALAR"
                    : want_type == TINYGLTF_TYPE_VEC2 ? "VEC2"
                                                      : "VEC3") +
                   " is needed (" + where + ")");
  check_component_type(r, a, at, where, role);
  const auto comps = static_cast<std::size_t>(tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type)));
  std::vector<double> out(a.count * comps, 0.0);
  if (a.bufferView >= 0 && a.count > 0) {
    if (a.bufferView >= static_cast<int>(r.model.bufferViews.size()))
      r.fail(at, "bufferView " + std::to_string(a.bufferView) + " does not exist");
    const int stride = a.ByteStride(r.model.bufferViews[static_cast<std::size_t>(a.bufferView)]);
    if (stride <= 0) r.fail(at, "its byte stride is invalid");
    const Elements e{a.bufferView, a.byteOffset, static_cast<std::size_t>(stride), a.count, comps, a.componentType, a.normalized};
    read_elements(r, e, at, "elements", out.data());
  }
  if (a.sparse.isSparse) apply_sparse(r, a, at, comps, out);
  return out;
}

}  // namespace qmcrad::scene::detail
