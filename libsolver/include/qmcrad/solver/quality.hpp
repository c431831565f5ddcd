#pragma once
// Quality levels, as Radiance's rad has them: one word that sets the particle pass's paths
// (SolveOptions::paths) and the gather pass's eye rays, adaptive target, gather rays and
// light samples (RenderOptions) together; a setting given explicitly overrides its level's
// value (the tools' --quality, the Python module's quality=). What each level costs and
// reaches on the scenes in data/ is measured in docs/RESULTS.md ("Quality levels"); the
// values were chosen from those runs.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace qmcrad::solver {

struct QualityLevel {
  std::string_view name;         ///< "low", "medium", "high"
  std::string_view description;  ///< one line for a tool's help
  std::uint64_t paths;           ///< SolveOptions::paths (the element mesh is the refinement's)
  std::uint32_t spp, max_spp;    ///< RenderOptions::spp (the first pass) and max_spp (the adaptive cap)
  double pixel_error;            ///< RenderOptions::pixel_error
  std::uint32_t gather, light_samples;
};

/// Every level, from the fastest to the best.
std::span<const QualityLevel> quality_catalogue();
/// A name of the catalogue; throws std::invalid_argument naming the word and the known ones otherwise.
const QualityLevel& quality_level(std::string_view name);
std::vector<std::string> quality_names();

}  // namespace qmcrad::solver
