#include "qmcrad/solver/quality.hpp"

#include "qmcrad/solver/catalogue.hpp"

namespace qmcrad::solver {

namespace {

// Measured on the Cornell box (docs/RESULTS.md section 6): neighbour reuse makes gather
// rays cheap, so SR 8-16 beats fewer gather rays and more eye rays at equal rays; a first
// pass of 4 eye rays misses narrow light edges the adaptive rounds then never see. The
// descriptions give what each reached on the four scenes of data/ (relative RMSE).
constexpr QualityLevel kLevels[] = {
    {"low", "10^5 paths, 4 to 64 eye rays a pixel to 10%, 8 gather rays: 1-4% error", 100000, 4, 64, 0.1, 8, 1},
    {"medium", "3 10^5 paths, 8 to 256 eye rays to 7%, 8 gather rays: 0.5-2%", 300000, 8, 256, 0.07, 8, 1},
    {"high", "10^6 paths, 8 to 1024 eye rays to 3%, 16 gather rays: 0.4-1.6%", 1000000, 8, 1024, 0.03, 16, 1},
};

}  // namespace

std::span<const QualityLevel> quality_catalogue() { return kLevels; }

const QualityLevel& quality_level(std::string_view name) { return catalogue_entry(quality_catalogue(), name, "quality level"); }

std::vector<std::string> quality_names() { return catalogue_names(quality_catalogue()); }

}  // namespace qmcrad::solver
