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

/// Each coordinate of a within tol of b's (a glTF file's floats hold 1e-6 of a unit scene,
/// and a quarter turn's quaternion, written to 7 digits, leaves ~1e-16 more).
inline void expect_near(const Vec3& a, const Vec3& b, const std::string& what, double tol = 1e-6) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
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
