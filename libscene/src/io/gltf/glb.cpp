// The GLB container (glb.hpp).

#include "glb.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace qmcrad::scene::detail {

namespace {
constexpr std::uint32_t kMagic = 0x46546C67u;      // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534Au;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942u;   // "BIN"
}  // namespace

std::optional<GlbChunks> glb_chunks(std::string_view content) {
  if (content.size() < 20) return std::nullopt;
  std::uint32_t length = 0, kind = 0;
  std::memcpy(&length, content.data() + 12, 4);
  std::memcpy(&kind, content.data() + 16, 4);
  if (kind != kJsonChunk || length > content.size() - 20) return std::nullopt;
  GlbChunks c;
  c.json = content.substr(20, length);
  const std::size_t next = 20 + ((std::size_t{length} + 3) & ~std::size_t{3});
  if (next + 8 <= content.size()) {
    std::uint32_t bin_length = 0;
    std::memcpy(&bin_length, content.data() + next, 4);
    std::memcpy(&kind, content.data() + next + 4, 4);
    if (kind == kBinChunk) c.bin = content.substr(next + 8, std::min<std::size_t>(bin_length, content.size() - next - 8));
  }
  return c;
}

namespace {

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

}  // namespace

std::optional<std::string> data_uri_bytes(std::string_view uri) {
  if (uri.compare(0, 5, "data:") != 0) return std::nullopt;
  const std::size_t comma = uri.find(',');
  if (comma == std::string_view::npos || uri.substr(0, comma).find(";base64") == std::string_view::npos) return std::nullopt;
  return base64(uri.substr(comma + 1));
}

std::vector<unsigned char> glb_container(std::string json, std::string_view bin) {
  while (json.size() % 4) json.push_back(' ');
  const std::size_t pad = (4 - bin.size() % 4) % 4;
  const auto total = static_cast<std::uint64_t>(12 + 8 + json.size() + 8 + bin.size() + pad);
  if (total > 0xffffffffu) throw std::invalid_argument("glb_bytes: the mesh needs more than 4 GiB, the .glb limit");
  std::vector<unsigned char> out;
  out.reserve(static_cast<std::size_t>(total));
  auto u32 = [&out](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<unsigned char>(v >> (8 * k)));
  };
  u32(kMagic);
  u32(2);
  u32(static_cast<std::uint32_t>(total));
  u32(static_cast<std::uint32_t>(json.size()));
  u32(kJsonChunk);
  out.insert(out.end(), json.begin(), json.end());
  u32(static_cast<std::uint32_t>(bin.size() + pad));
  u32(kBinChunk);
  out.insert(out.end(), bin.begin(), bin.end());
  out.insert(out.end(), pad, 0);
  return out;
}

}  // namespace qmcrad::scene::detail
