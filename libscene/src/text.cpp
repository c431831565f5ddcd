#include "text.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace qmcrad::scene::detail {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw unreadable({path, 0}, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw unreadable({path, 0}, "read error");
  return std::move(ss).str();
}

std::string_view require_text(const std::string& content, const std::string& path, std::string_view format) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(content[k]); };
  if (content.size() >= 2 && ((byte(0) == 0xFF && byte(1) == 0xFE) || (byte(0) == 0xFE && byte(1) == 0xFF)))
    throw unreadable({path, 0}, "the file is UTF-16 text; save it as UTF-8 or ASCII to read it as " + std::string(format));
  const std::size_t nul = content.find('\0');
  if (nul != std::string::npos) {
    std::size_t line = 1;
    for (std::size_t k = 0; k < nul; ++k) line += content[k] == '\n' ? 1u : 0u;
    throw unreadable({path, line}, "NUL byte at offset " + std::to_string(nul) + ": binary or UTF-16 data, not " +
                                       std::string(format) + " text");
  }
  std::string_view text = content;
  if (text.size() >= 3 && byte(0) == 0xEF && byte(1) == 0xBB && byte(2) == 0xBF) text.remove_prefix(3);
  return text;
}

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  for_each_line(text, [&](std::size_t number, std::string_view line) { lines.push_back({number, std::string(line)}); });
  return lines;
}

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  tokens(line, out);
  return out;
}

void tokens(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  const std::size_t hash = line.find('#');
  if (hash != std::string_view::npos) line = line.substr(0, hash);
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && (line[k] == ' ' || line[k] == '\t' || line[k] == '\f' || line[k] == '\v')) ++k;
    const std::size_t b = k;
    while (k < line.size() && !(line[k] == ' ' || line[k] == '\t' || line[k] == '\f' || line[k] == '\v')) ++k;
    if (k > b) out.push_back(line.substr(b, k - b));
  }
}

double parse_double(std::string_view token, const Location& where, std::string_view what) {
  std::string_view t = token;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range)
    throw invalid(where, std::string(what) + " '" + std::string(token) + "' is out of the range of a double");
  if (ec != std::errc() || ptr != t.data() + t.size() || t.empty())
    throw invalid(where, std::string(what) + " '" + std::string(token) + "' is not a number");
  if (!std::isfinite(v)) throw invalid(where, std::string(what) + " '" + std::string(token) + "' is not finite");
  return v;
}

long long parse_integer(std::string_view token, const Location& where, std::string_view what) {
  std::string_view t = token;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range)
    throw invalid(where, std::string(what) + " '" + std::string(token) + "' is out of range");
  if (ec != std::errc() || ptr != t.data() + t.size() || t.empty())
    throw invalid(where, std::string(what) + " '" + std::string(token) + "' is not an integer");
  return v;
}

std::string format_number(double v) {
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

std::string extension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return lower(path.substr(dot));
}

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

std::string join_path(const std::string& dir, const std::string& name) {
  if (!name.empty() && name.front() == '/') return name;
  return dir + name;
}

}  // namespace qmcrad::scene::detail
