#pragma once
// The GLB container (glTF 2.0 section 4.4), read and written in one place (internal): the
// glTF reader's JSON peek, the rewrite pre-pass and the glTF writer use it; and data URIs.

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

/// A data URI's bytes (data:[type][;base64],payload; base64 only, as glTF writes them);
/// nothing when it is not one or its payload is not valid base64 (RFC 4648).
std::optional<std::string> data_uri_bytes(std::string_view uri);

/// The container of JSON text and a binary: the header, the JSON chunk padded with spaces
/// and the BIN chunk padded with zeros to 4 bytes. Throws std::invalid_argument over 4 GiB.
std::vector<unsigned char> glb_container(std::string json, std::string_view bin);

}  // namespace qmcrad::scene::detail
