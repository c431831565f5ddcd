// The tools' list of a scene's lights, from the emitters both passes use.

#include "qmcrad/scene/photometry.hpp"

#include "emitters.hpp"

namespace qmcrad::solver {

std::vector<LightSummary> light_summary(const scene::Scene& scene) {
  const detail::Emitters emitters(scene);
  std::vector<LightSummary> out;
  LightSummary surfaces{"surfaces", "emissive triangles", 0, {}};
  for (std::size_t k = 0; k < emitters.size(); ++k) {
    const detail::EmitterRef& e = emitters.ref(k);
    if (e.kind == EmitterKind::Triangle) {
      ++surfaces.count;
      surfaces.flux += emitters.flux(k);
      continue;
    }
    const scene::Light& l = scene.light_sources()[e.index];
    if (e.kind == EmitterKind::Ground) {
      out.push_back({"ground", l.name + " ground", 1, emitters.flux(k)});
      continue;
    }
    LightSummary entry{scene::light_kind_name(l.kind), l.name, 1, emitters.flux(k)};
    if (l.kind == scene::Light::Kind::Sky || l.kind == scene::Light::Kind::Sun || l.kind == scene::Light::Kind::Directional)
      entry.illuminance_lux = scene::illuminance_lux(l.irradiance);
    if (l.kind == scene::Light::Kind::Sun && scene.site()) {
      entry.placed = true;
      scene::altitude_azimuth(*scene.site(), -1.0 * l.direction, entry.altitude_deg, entry.azimuth_deg);
    }
    out.push_back(entry);
  }
  if (surfaces.count) out.insert(out.begin(), surfaces);
  return out;
}

}  // namespace qmcrad::solver
