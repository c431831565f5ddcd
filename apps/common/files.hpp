#pragma once
// Text files the tools write (exports, reports): atomically (qmcrad/scene/files.hpp), so a
// failure leaves the old file or none, never half of the new one.

#include <string>

#include "qmcrad/scene/files.hpp"

namespace qmcrad::apps {

/// Throws scene::WriteError (a std::runtime_error) naming the file when it cannot be written.
inline void write_text(const std::string& path, const std::string& text) { scene::write_file_atomic(path, text); }

}  // namespace qmcrad::apps
