#include "qmcrad/solver/surfaces.hpp"

namespace qmcrad::solver {

SurfaceMap::SurfaceMap(const scene::Scene& scene) {
  back_.resize(scene.triangle_count());
  for (std::uint32_t t = 0; t < back_.size(); ++t)
    if (scene.is_two_sided(t)) back_piece_.push_back(t);
  number();
}

SurfaceMap::SurfaceMap(const scene::Scene& scene, const ElementMesh& mesh) {
  back_.resize(mesh.size());
  for (std::uint32_t i = 0; i < back_.size(); ++i)
    if (scene.is_two_sided(mesh.elements()[i].triangle)) back_piece_.push_back(i);
  number();
}

void SurfaceMap::number() {
  for (std::uint32_t i = 0; i < back_.size(); ++i) back_[i] = i;
  for (std::size_t k = 0; k < back_piece_.size(); ++k) back_[back_piece_[k]] = static_cast<std::uint32_t>(back_.size() + k);
  size_ = back_.size() + back_piece_.size();
}

}  // namespace qmcrad::solver
