#pragma once
// The ray caster every tool builds: the environment variable QMCRAD_EMBREE_ISA pins
// Embree's widest instruction set (sse4.2, avx, avx2, avx512), for results that are
// bitwise the same across machines (docs/NUMERICS.md); unset or empty, the CPU's best.

#include <cstdlib>

#include "qmcrad/scene/ray_caster.hpp"

namespace qmcrad::apps {

inline scene::RayCasterOptions ray_caster_options() {
  scene::RayCasterOptions o;
  if (const char* isa = std::getenv("QMCRAD_EMBREE_ISA")) o.isa = isa;
  return o;
}

}  // namespace qmcrad::apps
