#pragma once
// Tally surfaces: where the particle pass deposits and where a solution keeps its values.
// A piece (a scene triangle, or an element of an element mesh) has a front, surface i for
// piece i; a piece of a two-sided triangle has a back too, a surface of its own numbered
// after every front, in piece order. The particle pass, the solution, the renderer and the
// refinement all number surfaces this way, through this one type.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/elements.hpp"

namespace qmcrad::solver {

class SurfaceMap {
 public:
  /// The scene's triangles are the pieces.
  explicit SurfaceMap(const scene::Scene& scene);
  /// The element mesh's elements are the pieces (mesh of the scene's triangles).
  SurfaceMap(const scene::Scene& scene, const ElementMesh& mesh);

  /// Surfaces in all: fronts and backs.
  std::size_t size() const { return size_; }
  /// Pieces (fronts).
  std::size_t pieces() const { return back_.size(); }
  /// Whether piece i has a back of its own (its triangle is two-sided).
  bool has_back(std::uint32_t i) const { return back_[i] != i; }
  /// The surface of piece i's side: its back's when back and it has one, else its front (i).
  std::uint32_t surface(std::uint32_t i, bool back) const { return back ? back_[i] : i; }
  /// The surface of piece i's back, or its front (i) when it has none.
  std::uint32_t back(std::uint32_t i) const { return back_[i]; }
  /// The piece whose side surface s is, and whether it is the back.
  struct Side {
    std::uint32_t piece;
    bool back;
  };
  Side side_of(std::uint32_t s) const { return s < back_.size() ? Side{s, false} : Side{back_piece_[s - back_.size()], true}; }

 private:
  void number();                           // back_ and size_ from back_piece_
  std::vector<std::uint32_t> back_;        // per piece: its back's surface, or itself
  std::vector<std::uint32_t> back_piece_;  // per back, in order: its piece
  std::size_t size_ = 0;
};

}  // namespace qmcrad::solver
