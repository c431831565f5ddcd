#pragma once
// The pinhole camera of the gather pass (internal; scene::Camera's convention): right =
// normalize(cross(forward, up)), row 0 at the top; the eye ray's direction through a
// position (x, y) in pixels of a w x h image. A camera of another kind is a class beside
// it with the same two calls.

#include <cmath>
#include <cstdint>
#include <numbers>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::solver::detail {

class Pinhole {
 public:
  Pinhole(const scene::Camera& camera, std::uint32_t w, std::uint32_t h) : eye_(camera.eye), w_(w), h_(h) {
    forward_ = (1 / scene::length(camera.look_at - camera.eye)) * (camera.look_at - camera.eye);
    const scene::Vec3 cr = scene::cross(forward_, camera.up);
    right_ = (1 / scene::length(cr)) * cr;
    up_ = scene::cross(right_, forward_);
    tan_half_ = std::tan(camera.fov_y * std::numbers::pi / 360.0);
    aspect_ = static_cast<double>(w) / static_cast<double>(h);
  }
  // Where every eye ray starts.
  scene::Vec3 eye() const { return eye_; }
  // The (unnormalised) direction through image position (x, y), in pixels.
  scene::Vec3 direction(double x, double y) const {
    const double px = (2 * x / w_ - 1) * tan_half_ * aspect_;
    const double py = (1 - 2 * y / h_) * tan_half_;
    return forward_ + px * right_ + py * up_;
  }

 private:
  scene::Vec3 eye_, forward_, right_, up_;
  double tan_half_, aspect_;
  std::uint32_t w_, h_;
};

}  // namespace qmcrad::solver::detail
