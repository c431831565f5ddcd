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

/// The same lines, one at a time, without copying them (a line joined by a trailing
/// backslash is copied once): f(number, text). For files of millions of lines. text views
/// the file's text, except for a joined line: a buffer of this function's, valid only
/// during the call (a caller that keeps views of it copies it first).
template <class F>
void for_each_line(std::string_view text, F&& f) {
  std::size_t number = 1, start = 0, pending_number = 0;
  std::string pending;
  bool joining = false;
  while (start <= text.size()) {
    std::size_t end = text.find_first_of("\r\n", start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view piece = text.substr(start, end - start);
    std::size_t next = end;
    if (next < text.size())
      next += (text[next] == '\r' && next + 1 < text.size() && text[next + 1] == '\n') ? 2u : 1u;
    else
      next = text.size() + 1;
    if (!joining) pending_number = number;
    if (!piece.empty() && piece.back() == '\\') {
      pending.append(piece.substr(0, piece.size() - 1)).push_back(' ');
      joining = true;
    } else if (joining) {
      pending.append(piece);
      f(pending_number, std::string_view(pending));
      pending.clear();
      joining = false;
    } else {
      f(pending_number, piece);
    }
    ++number;
    start = next;
  }
  if (joining) f(pending_number, std::string_view(pending));
}

/// Whitespace-separated tokens of a line, up to a '#' comment.
std::vector<std::string_view> tokens(std::string_view line);
/// The same into out (cleared first), reusing its storage line after line.
void tokens(std::string_view line, std::vector<std::string_view>& out);

/// Parses a finite double; throws SceneError(Invalid) naming the token otherwise.
double parse_double(std::string_view token, const Location& where, std::string_view what);
/// Parses a signed integer; throws SceneError(Invalid) naming the token otherwise.
long long parse_integer(std::string_view token, const Location& where, std::string_view what);

/// A number as a message writes it: std::to_string's without trailing zeros ("12", "0.25").
std::string format_number(double v);

std::string lower(std::string_view s);
std::string extension(const std::string& path);     ///< lower case, with the dot: ".obj"
std::string directory_of(const std::string& path);  ///< with a trailing '/', or ""
/// Whether bytes are a Git LFS pointer (what a repository fetched without its LFS content
/// holds in place of a file): its first line names the LFS spec.
inline bool is_lfs_pointer(std::string_view bytes) {
  return bytes.substr(0, 40) == std::string_view("version https://git-lfs.github.com/spec/");
}
std::string join_path(const std::string& dir, const std::string& name);

/// What the warnings for a reflectance of 1 (clamped to 0.999) say to do: the MTL
/// reader's Kd 1 and the PLY/OFF readers' colour 255.
inline constexpr const char* kWhiteHint =
    "no real surface reflects that much (white paint 0.7-0.9), and at 0.999 a walk lasts about 1000 bounces "
    "(6904 with --termination truncated): give the measured value";

inline SceneError invalid(const Location& where, const std::string& what) { return {SceneError::Kind::Invalid, where, what}; }
inline SceneError unreadable(const Location& where, const std::string& what) {
  return {SceneError::Kind::Unreadable, where, what};
}

}  // namespace qmcrad::scene::detail
