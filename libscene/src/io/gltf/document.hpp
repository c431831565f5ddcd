#pragma once
// What the glTF reader refuses before it reads a document (internal): extensions it does
// not read that a file requires, and, when tinygltf refuses a file, the reason a user can
// act on.

#include <optional>
#include <string>

#include <tiny_gltf.h>

#include "qmcrad/scene/error.hpp"

namespace qmcrad::scene::detail {

// Throws SceneError (Invalid) for an extension in extensionsRequired that qmcrad does not
// read, naming it. A new extension the reader reads is named in this list (document.cpp).
void check_required_extensions(const tinygltf::Model& model, const std::string& path);

// When tinygltf refuses a file (its content, binary or not, its directory dir), the reason
// named by its JSON pointer, or nothing when there is none to give.
std::optional<SceneError> refusal_reason(const std::string& content, bool binary, const std::string& dir,
                                         const std::string& path);

}  // namespace qmcrad::scene::detail
