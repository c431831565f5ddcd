#pragma once
// What every qmcrad tool shares on its command line: parsing with the documented exit
// code 3 for a bad command line, the rules between options (an option that means
// something only with another is refused without it, never silently ignored), and "R" or
// "R,G,B" triples.

#include <array>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "qmcrad/version.hpp"

namespace qmcrad::apps {

inline constexpr int kExitBadCommandLine = 3;

/// A command line that parses but asks for something inconsistent or impossible: exit 3.
struct BadCommandLine : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Whether OPTION was given on the command line (its default does not count).
inline bool given(const CLI::App& app, const std::string& option) { return app.count(option) > 0; }

/// OPTION means something only when CONDITION holds: refused otherwise, the message
/// "OPTION needs WHAT" naming the option (or mode) it depends on.
inline void only_with(const CLI::App& app, const std::string& option, bool condition, const std::string& what) {
  if (given(app, option) && !condition) throw BadCommandLine(option + " needs " + what);
}

/// The options of a mode: each of OPTIONS given on the command line with another MODE is
/// refused, "OPTION needs MODE mode (the mode is M)".
inline void mode_options(const CLI::App& app, const std::string& mode, const std::string& wanted,
                         std::initializer_list<const char*> options) {
  for (const char* o : options) only_with(app, o, mode == wanted, wanted + " mode (the mode is " + mode + ")");
}

/// Parses, then runs CHECK (the rules between options; it throws BadCommandLine). Returns
/// the exit code to leave with (help and --version, "tool VERSION": 0; a bad command line:
/// 3, with "tool: error: ..." on stderr), or nothing to go on.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const char* tool,
                                             const std::function<void()>& check = {}) {
  app.set_version_flag("--version", std::string(tool) + " " + qmcrad::kVersion, "Print the version and exit");
  try {
    app.parse(argc, argv);
    if (check) check();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool, e.what());
    return kExitBadCommandLine;
  } catch (const BadCommandLine& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool, e.what());
    return kExitBadCommandLine;
  }
  return std::nullopt;
}

/// "R" (grey) or "R,G,B" as a Color (an aggregate of three doubles, scene::Color); throws
/// BadCommandLine naming the option otherwise.
template <class Color>
Color parse_rgb(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream ss(text);
  for (std::string part; std::getline(ss, part, ',');) {
    std::size_t used = 0;
    try {
      v.push_back(std::stod(part, &used));
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size()) throw BadCommandLine(option + ": '" + text + "' is not R or R,G,B");
  }
  if (v.size() == 1) return Color{v[0], v[0], v[0]};
  if (v.size() == 3) return Color{v[0], v[1], v[2]};
  throw BadCommandLine(option + ": '" + text + "' is not R or R,G,B");
}

}  // namespace qmcrad::apps
