#pragma once
// Quality levels, as Radiance's rad has them: one word that sets the particle pass's paths
// (qmcrad-preprocess) and the gather pass's eye rays, adaptive target, gather rays and
// light samples (qmcrad-render) together. An option given explicitly overrides its
// level's value. What each level costs and reaches on the scenes in data/ is measured in
// docs/RESULTS.md (bench/peer/peer_bench.py); the values were chosen from those runs.

#include <cstdint>
#include <optional>
#include <string>

namespace qmcrad::apps {

struct Quality {
  std::uint64_t paths;         // qmcrad-preprocess --paths (the element mesh is --refine auto's)
  std::uint32_t spp, max_spp;  // qmcrad-render --spp (the first pass) and --max-spp (the cap)
  double pixel_error;          // --pixel-error
  std::uint32_t gather, light_samples;
};

inline std::optional<Quality> quality_level(const std::string& name) {
  // Measured on the Cornell box (docs/RESULTS.md section 6): neighbour reuse makes gather
  // rays cheap, so SR 8-16 beats fewer gather rays and more eye rays at equal rays; a
  // first pass of 4 eye rays misses narrow light edges the adaptive rounds then never see.
  if (name == "low") return Quality{100000, 4, 64, 0.1, 8, 1};
  if (name == "medium") return Quality{300000, 8, 256, 0.07, 8, 1};
  if (name == "high") return Quality{1000000, 8, 1024, 0.03, 16, 1};
  return std::nullopt;
}

inline constexpr const char* kQualityHelp =
    "low, medium or high: sets the paths (qmcrad-preprocess) or the eye rays, adaptive target, gather rays and light "
    "samples (qmcrad-render) together, each to be overridden by its own option (docs/RESULTS.md: what each reaches)";

}  // namespace qmcrad::apps
