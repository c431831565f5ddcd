#pragma once
// The GLB container (glTF 2.0 section 4.4), read and written in one place (internal): the
// glTF reader's JSON peek, the Draco pre-pass and the glTF writer use it.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace qmcrad::scene::detail {

/// A GLB's JSON chunk and its BIN chunk (empty when it has none), views into content;
/// nothing when content's header or JSON chunk is not well formed.
struct GlbChunks {
  std::string_view json, bin;
};
std::optional<GlbChunks> glb_chunks(std::string_view content);

/// The container of JSON text and a binary: the header, the JSON chunk padded with spaces
/// and the BIN chunk padded with zeros to 4 bytes. Throws std::invalid_argument over 4 GiB.
std::vector<unsigned char> glb_container(std::string json, std::string_view bin);

}  // namespace qmcrad::scene::detail
