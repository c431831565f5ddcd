#pragma once
// Internal helpers for the text formats: reading a file whole, refusing what is not text,
// splitting lines and parsing numbers with the file and line in every message.

#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "qmcrad/scene/error.hpp"

namespace qmcrad::scene::detail {

/// The whole file; throws SceneError(Unreadable) when it cannot be opened or read.
std::string read_file(const std::string& path);

/// Throws SceneError(Unreadable) for UTF-16/32 (a byte-order mark or NUL bytes) or other
/// binary content; returns the text without a UTF-8 byte-order mark.
std::string_view require_text(const std::string& content, const std::string& path, std::string_view format);

/// Lines of text (\n, \r\n or \r), with a trailing backslash joining a line to the next.
struct Line {
  std::size_t number;
  std::string text;
};
std::vector<Line> split_lines(std::string_view text);

/// Whitespace-separated tokens of a line, up to a '#' comment.
std::vector<std::string_view> tokens(std::string_view line);

/// Parses a finite double; throws SceneError(Invalid) naming the token otherwise.
double parse_double(std::string_view token, const Location& where, std::string_view what);
/// Parses a signed integer; throws SceneError(Invalid) naming the token otherwise.
long long parse_integer(std::string_view token, const Location& where, std::string_view what);

std::string lower(std::string_view s);
std::string extension(const std::string& path);  ///< lower case, with the dot: ".obj"
std::string directory_of(const std::string& path);  ///< with a trailing '/', or ""
std::string join_path(const std::string& dir, const std::string& name);

inline SceneError invalid(const Location& where, const std::string& what) {
  return {SceneError::Kind::Invalid, where, what};
}
inline SceneError unreadable(const Location& where, const std::string& what) {
  return {SceneError::Kind::Unreadable, where, what};
}

}  // namespace qmcrad::scene::detail
