#include "qmcrad/solver/particle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "qmcrad/qmc/error.hpp"
#include "qmcrad/solver/catalogue.hpp"
#include "qmcrad/solver/refine.hpp"
#include "qmcrad/solver/walk.hpp"

#include "cumulative_table.hpp"
#include "emitters/emitters.hpp"
#include "power_table.hpp"

namespace qmcrad::solver {

namespace {

// The element mesh of a pass over scene, checked to be of the scene's triangles.
const ElementMesh* matching(const ElementMesh* mesh, const scene::Scene& scene) {
  if (mesh && mesh->triangles() != scene.triangle_count())
    throw std::invalid_argument("an element mesh of " + std::to_string(mesh->triangles()) + " triangles for a scene of " +
                                std::to_string(scene.triangle_count()));
  return mesh;
}

}  // namespace

Tallies& Tallies::operator+=(const Tallies& o) {
  if (incoming.empty() && paths == 0) {  // an empty start takes the shape
    incoming.assign(o.incoming.size(), {});
    basis.assign(o.basis.size(), {});
  }
  if (incoming.size() != o.incoming.size() || basis.size() != o.basis.size())
    throw std::invalid_argument("tallies of different scenes");
  for (std::size_t s = 0; s < incoming.size(); ++s)
    for (std::size_t c = 0; c < 3; ++c) incoming[s][c] += o.incoming[s][c];
  for (std::size_t s = 0; s < basis.size(); ++s)
    for (std::size_t c = 0; c < 3; ++c) basis[s][c] += o.basis[s][c];
  TallyTotals::operator+=(o);
  return *this;
}

TallyTotals& TallyTotals::operator+=(const TallyTotals& o) {
  paths += o.paths;
  rays += o.rays;
  back_face_hits += o.back_face_hits;
  for (std::size_t c = 0; c < 3; ++c) {
    emitted[c] += o.emitted[c];
    absorbed[c] += o.absorbed[c];
    escaped[c] += o.escaped[c];
    truncated[c] += o.truncated[c];
  }
  return *this;
}

double TallyTotals::fraction_of_emitted(const std::array<Tally, 3>& part) const {
  double num = 0, den = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    num += static_cast<double>(part[c]);
    den += static_cast<double>(emitted[c]);
  }
  return den > 0 ? num / den : 0;
}

std::uint32_t default_walk_bounces(double rho_max, Termination termination, std::optional<double> tolerance) {
  return default_bounces(rho_max, tolerance ? *tolerance : termination == Termination::Truncated ? 1e-3 : kUnbiasedTolerance);
}

std::uint32_t walk_native_dimensions(double rho_max, Termination termination) {
  if (termination == Termination::Truncated) return 0;
  return walk_dimensions(default_bounces(rho_max), termination == Termination::Discrete);
}

namespace {

// A new termination: an entry here, and its rule in WalkStep::bounce (walk_step.hpp).
constexpr TerminationInfo kTerminations[] = {
    {Termination::Truncated, "truncated", "the paper's: M + 1 attenuated segments (biased by the truncation, < tolerance)", false,
     true},
    {Termination::Roulette, "roulette",
     "Russian roulette on rho: unbiased, the fastest to a given error (docs/RESULTS.md section 7)", true, true},
    {Termination::Hybrid, "hybrid", "attenuated, then roulette below --weight-window: unbiased", true, false},
    {Termination::Discrete, "discrete", "RenderPark's: each bounce restarts on the element hit; solves the element-wise system",
     true, false},
};

constexpr LayoutInfo kLayouts[] = {
    {Layout::Path, "path", "path i takes point i: any split of a run gives the same sums"},
    {Layout::Element, "element",
     "array-RQMC per element: 2^20 paths at a time walk a generation at a time, each element's hits matched to its "
     "own points"},
};

}  // namespace

std::span<const TerminationInfo> termination_catalogue() { return kTerminations; }

const TerminationInfo& termination_info(Termination t) { return catalogue_entry_of(termination_catalogue(), t); }

Termination parse_termination(std::string_view name) {
  return catalogue_entry(termination_catalogue(), name, "walk termination").kind;
}

std::string_view termination_name(Termination t) { return termination_info(t).name; }

std::span<const LayoutInfo> layout_catalogue() { return kLayouts; }

Layout parse_layout(std::string_view name) { return catalogue_entry(layout_catalogue(), name, "layout").kind; }

std::string_view layout_name(Layout layout) { return catalogue_entry_of(layout_catalogue(), layout).name; }

std::vector<std::string> termination_names() { return catalogue_names(termination_catalogue()); }

std::vector<std::string> layout_names() { return catalogue_names(layout_catalogue()); }

qmc::SequenceOptions walk_sequence_options(std::string_view name, std::uint32_t dims, std::uint64_t seed, std::uint64_t points,
                                           std::uint32_t native) {
  qmc::SequenceOptions so;
  so.kind = qmc::parse_sequence(name);
  so.dims = dims;
  so.seed = seed;
  so.points = points;
  // An unrandomised kind's early points share values across all their dimensions (Sobol's
  // point 0 is all zeros, which survives every roulette; its point 1 all halves; Halton's
  // point i < p is i/p in each base p > i): past the first bounces, those would walk
  // on to the cap. Its dimensions past native come from the padding.
  if (qmc::sequence_info(so.kind).randomisation == qmc::Randomisation::None && native > 0) so.native_limit = native;
  if (dims > qmc::native_dimensions(so)) so.padding = qmc::Padding::ScrambledSobol;
  return so;
}

qmc::Sequence walk_sequence(std::string_view name, std::uint32_t dims, std::uint64_t seed, std::uint64_t points,
                            std::uint32_t native) {
  return qmc::Sequence(walk_sequence_options(name, dims, seed, points, native));
}

std::uint64_t replicate_seed(std::string_view name, std::uint64_t seed, std::uint32_t r, std::uint32_t replicates,
                             std::uint64_t points, std::uint32_t dims) {
  const auto kind = qmc::parse_sequence(name);
  if (kind != qmc::SequenceKind::Lcg && kind != qmc::SequenceKind::Icg) {
    if (!qmc::sequence_info(kind).randomised && r > 0)
      throw qmc::QmcError(std::string(name) + " is not randomised: it has no replicates (e.g. sobol-owen has)");
    return seed + r;
  }
  // Both streams have period 2^31 - 2 (a multiplicative group mod the Mersenne prime
  // 2^31 - 1); one replicate uses points * dims consecutive elements.
  constexpr std::uint64_t kPeriod = 2147483646;
  const std::uint64_t stride = points * dims;
  if (points != 0 && (stride / points != dims || stride > kPeriod / replicates))
    throw qmc::QmcError(std::string(name) + ": " + std::to_string(replicates) + " replicates of " + std::to_string(points) +
                        " paths in " + std::to_string(dims) + " dimensions overlap in the generator's period 2^31 - 2");
  return seed + r * stride;
}

ParticlePass::ParticlePass(const scene::Scene& scene, const scene::RayCaster& caster, const ElementMesh* elements,
                           const SkyBasis* basis)
    : scene_(scene), caster_(caster), emitters_(std::make_unique<const detail::Emitters>(scene)),
      power_(std::make_unique<const detail::PowerTable>(*emitters_)), elements_(matching(elements, scene)),
      map_(elements_ ? SurfaceMap(scene, *elements_) : SurfaceMap(scene)), basis_(basis) {
  if (!basis_) return;
  for (std::uint32_t k = 0; k < emitters_->size(); ++k) {
    const EmitterKind kind = emitters_->ref(k).kind;
    if (kind != EmitterKind::Sky && kind != EmitterKind::Ground && kind != EmitterKind::Sun)
      throw std::invalid_argument(
          "a sky basis keeps a sky's and its suns' light apart: the scene's other lights and emitting surfaces must be left out");
  }
  // The scene's suns, in order, are the basis's (their directions the same to rounding).
  light_function_.assign(scene.light_sources().size(), 0);
  std::size_t j = 0;
  for (std::size_t l = 0; l < scene.light_sources().size(); ++l) {
    const scene::Light& light = scene.light_sources()[l];
    if (light.kind != scene::Light::Kind::Sun) continue;
    if (j >= basis_->suns.size() || !(scene::dot(-1.0 * light.direction, basis_->suns[j]) > 1 - 1e-9))
      throw std::invalid_argument("the scene's sun " + std::to_string(j) + " is not the sky basis's");
    light_function_[l] = basis_->sun_function(j++);
  }
  if (j != basis_->suns.size())
    throw std::invalid_argument("the sky basis has " + std::to_string(basis_->suns.size()) + " suns, the scene " +
                                std::to_string(j));
  if (static_cast<double>(map_.size()) * static_cast<double>(basis_->size()) > 4e9)
    throw std::invalid_argument("a sky basis of " + std::to_string(basis_->size()) + " functions over " +
                                std::to_string(map_.size()) + " surfaces: more than 2^32 tallies");
}

SkyBasis daylight_basis(const scene::Site& site, int sky_mf, int sun_rows, int sun_columns) {
  SkyBasis b;
  b.patches = scene::SkyPatches(sky_mf);
  b.site = site;
  b.sun_grid = scene::SunPathGrid(sun_rows, sun_columns, site.latitude);
  b.sun_nodes.assign(b.sun_grid.size(), -1);
  for (int r = 0; r < b.sun_grid.rows(); ++r) {
    const std::size_t row = b.suns.size();
    for (int c = 0; c < sun_columns; ++c) {
      double alt = 0, az = 0;
      if (!b.sun_grid.node(r, c, alt, az)) continue;
      const scene::Vec3 w = scene::sky_direction(site, alt, az);
      // A row's nodes at one place (midnight at both ends of a polar day, a polar night's
      // noon) are one sun.
      std::size_t j = row;
      while (j < b.suns.size() && !(scene::dot(b.suns[j], w) > 1 - 1e-12)) ++j;
      if (j == b.suns.size()) b.suns.push_back(w);
      b.sun_nodes[static_cast<std::size_t>(r) * static_cast<std::size_t>(sun_columns) + static_cast<std::size_t>(c)] =
          static_cast<std::int32_t>(j);
    }
  }
  b.sun_illuminance = balanced_sun_illuminance(b.suns.size());
  return b;
}

std::uint32_t SkyBasis::of(const scene::Vec3& w, bool ground) const {
  if (ground) return 0;
  double alt = 0, az = 0;
  scene::altitude_azimuth(site, w, alt, az);
  return static_cast<std::uint32_t>(1 + patches.patch_of(std::max(alt, 0.0), az));  // a sky direction's rounding
}

ParticlePass::~ParticlePass() = default;

const scene::Color& ParticlePass::total_power() const { return power_->total_power(); }

Tallies ParticlePass::new_tallies() const {
  Tallies t;
  t.resize(map_.size(), basis_functions());
  return t;
}

void ParticlePass::trace(const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t first, std::uint64_t count,
                         unsigned threads, Tallies& tallies) const {
  if (!tallies.incoming.empty() && tallies.incoming.size() != surfaces())
    throw std::invalid_argument("tallies of " + std::to_string(tallies.incoming.size()) + " surfaces, the pass has " +
                                std::to_string(surfaces()));
  if (!tallies.incoming.empty() && tallies.basis.size() != surfaces() * basis_functions())
    throw std::invalid_argument("tallies of another sky basis than the pass's");
  if (walk.layout == Layout::Element && basis_)
    throw std::invalid_argument("a sky basis is traced in the path layout (Layout::Path)");
  if (walk.layout == Layout::Element)
    trace_arrays(sequence, walk, first, count, threads, tallies);
  else
    trace_paths(sequence, walk, first, count, threads, tallies, &tallies, nullptr);
}

void ParticlePass::trace_pilot(const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t first, std::uint64_t count,
                               unsigned threads, TallyTotals& counts, Pilot& pilot) const {
  if (elements_) throw std::invalid_argument("a pilot is traced on the scene's triangles, not on an element mesh");
  if (pilot.depth > 15) throw std::invalid_argument("a pilot deeper than 15 levels");
  if (!pilot.triangle_depth.empty() &&
      (pilot.triangle_depth.size() != scene_.triangle_count() ||
       *std::max_element(pilot.triangle_depth.begin(), pilot.triangle_depth.end()) > pilot.depth))
    throw std::invalid_argument("a pilot's triangle depths of another scene, or past its depth");
  trace_paths(sequence, walk, first, count, threads, counts, nullptr, &pilot);
}

}  // namespace qmcrad::solver
