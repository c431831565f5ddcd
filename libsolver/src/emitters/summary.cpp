// The tools' list of a scene's lights, from the emitters both passes use.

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
      surfaces.flux += emitters.power(k);
      continue;
    }
    const scene::Light& l = scene.light_sources()[e.index];
    out.push_back({scene::light_kind_name(l.kind), l.name, 1, emitters.power(k)});
  }
  if (surfaces.count) out.insert(out.begin(), surfaces);
  return out;
}

}  // namespace qmcrad::solver
