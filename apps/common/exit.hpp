#pragma once
// One exception-to-exit-code ladder for every tool. A tool lists its rules in order, each
// mapping an exception type to its documented exit code; the first that matches decides,
// BadCommandLine is always 3, anything else gets the tool's code for other failures. The
// message goes to stderr as "tool: error: what".
//
//   return run_guarded("qmcrad-render", [&] { return run(a); }, kFailure,
//                      on<sc::SceneError>(kBadInput), on<im::ImageError>(kBadCommandLine));

#include <cstdio>
#include <exception>
#include <optional>

#include "common/cli.hpp"

namespace qmcrad::apps {

/// A rule: exceptions of type E (or derived) leave with code.
template <class E>
auto on(int code) {
  return [code](const std::exception& e) -> std::optional<int> {
    if (dynamic_cast<const E*>(&e)) return code;
    return std::nullopt;
  };
}

/// The exit code for e: BadCommandLine 3, else the first rule that matches, else other.
template <class... Rules>
int exit_code(const std::exception& e, int other, const Rules&... rules) {
  if (dynamic_cast<const BadCommandLine*>(&e)) return kExitBadCommandLine;
  std::optional<int> code;
  (void)((code = rules(e)).has_value() || ...);
  return code.value_or(other);
}

/// Runs body (which returns the exit code); an exception is reported and mapped by the rules.
template <class Body, class... Rules>
int run_guarded(const char* tool, Body&& body, int other, const Rules&... rules) {
  try {
    return body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool, e.what());
    return exit_code(e, other, rules...);
  }
}

}  // namespace qmcrad::apps
