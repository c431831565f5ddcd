#pragma once
// What every qmcrad tool shares on its command line: parsing with the documented exit
// code 3 for a bad command line, and "R" or "R,G,B" triples.

#include <array>
#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace qmcrad::apps {

inline constexpr int kExitBadCommandLine = 3;

/// Parses; returns the exit code to leave with (help: 0; a bad command line: 3, with
/// "tool: error: ..." on stderr), or nothing to go on.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const char* tool) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool, e.what());
    return kExitBadCommandLine;
  }
  return std::nullopt;
}

/// "R" (grey) or "R,G,B"; throws std::invalid_argument naming the option otherwise.
inline std::array<double, 3> parse_rgb(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream ss(text);
  for (std::string part; std::getline(ss, part, ',');) {
    std::size_t used = 0;
    try {
      v.push_back(std::stod(part, &used));
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size()) throw std::invalid_argument(option + ": '" + text + "' is not R or R,G,B");
  }
  if (v.size() == 1) return {v[0], v[0], v[0]};
  if (v.size() == 3) return {v[0], v[1], v[2]};
  throw std::invalid_argument(option + ": '" + text + "' is not R or R,G,B");
}

}  // namespace qmcrad::apps
