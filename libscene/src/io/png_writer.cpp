// PNG output of texel images (png_writer.hpp).

#include "png_writer.hpp"

#include <algorithm>
#include <array>
#include <cstdint>

namespace qmcrad::scene::detail {

std::string stored_png(const TexelImage& img) {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  auto be32 = [](std::string& out, std::uint32_t v) {
    for (int k = 3; k >= 0; --k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xFF));
  };
  std::string png = "\x89PNG\r\n\x1a\n";
  auto chunk = [&](const char* kind, const std::string& data) {
    be32(png, static_cast<std::uint32_t>(data.size()));
    const std::string body = std::string(kind, 4) + data;
    std::uint32_t crc = 0xFFFFFFFFu;
    for (const char ch : body) crc = table[(crc ^ static_cast<unsigned char>(ch)) & 0xFF] ^ (crc >> 8);
    png += body;
    be32(png, crc ^ 0xFFFFFFFFu);
  };
  std::string header;
  be32(header, img.width);
  be32(header, img.height);
  header += std::string("\x08\x06\x00\x00\x00", 5);  // 8 bits, RGBA, deflate, no filter, no interlace
  chunk("IHDR", header);
  std::string raw;
  raw.reserve((4 * std::size_t{img.width} + 1) * img.height);
  for (std::uint32_t y = 0; y < img.height; ++y) {
    raw.push_back('\0');  // filter: none
    raw.append(reinterpret_cast<const char*>(img.rgba.data()) + 4 * std::size_t{img.width} * y, 4 * std::size_t{img.width});
  }
  std::string z = "\x78\x01";
  std::uint32_t a = 1, b = 0;  // Adler-32
  for (const char ch : raw) {
    a = (a + static_cast<unsigned char>(ch)) % 65521;
    b = (b + a) % 65521;
  }
  for (std::size_t at = 0; at < raw.size() || at == 0; at += 65535) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
    z.push_back(at + n >= raw.size() ? '\1' : '\0');
    z.push_back(static_cast<char>(n & 0xFF));
    z.push_back(static_cast<char>(n >> 8));
    z.push_back(static_cast<char>(~n & 0xFF));
    z.push_back(static_cast<char>((~n >> 8) & 0xFF));
    z.append(raw, at, n);
    if (raw.empty()) break;
  }
  be32(z, (b << 16) | a);
  chunk("IDAT", z);
  chunk("IEND", "");
  return png;
}

}  // namespace qmcrad::scene::detail
