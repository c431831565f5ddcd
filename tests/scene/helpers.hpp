#pragma once
// What the scene tests share: fixture paths, the expected-error check and warning search.

#include <initializer_list>
#include <string>

#include <gtest/gtest.h>

#include "qmcrad/scene/import.hpp"

namespace qmcrad::scene::testing {

inline std::string fixture(const std::string& name) { return std::string(QMCRAD_FIXTURES) + name; }

/// Loads the fixture and expects a SceneError of the kind whose message holds each part.
inline void expect_error(const std::string& name, SceneError::Kind kind, std::initializer_list<std::string> parts) {
  try {
    load_scene(fixture(name));
    ADD_FAILURE() << name << ": no error";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.kind(), kind) << name << ": " << what;
    for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << name << ": '" << p << "' not in: " << what;
  }
}

inline bool has_warning(const Diagnostics& w, const std::string& part) {
  for (const auto& d : w)
    if (d.str().find(part) != std::string::npos) return true;
  return false;
}

inline std::string all(const Diagnostics& w) {
  std::string s;
  for (const auto& d : w) s += d.str() + "\n";
  return s;
}

}  // namespace qmcrad::scene::testing
