#pragma once
// What Scene::finalize needs of texture.cpp (internal).

#include <cstddef>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::scene::detail {

/// The largest emitted radiance on triangle t, whose material's emission is textured: the
/// factor times the largest texel bilinear filtering can reach from its coordinates.
Color texel_bound(const Scene& s, std::size_t t);

}  // namespace qmcrad::scene::detail
