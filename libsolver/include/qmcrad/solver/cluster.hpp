#pragma once
// Clusters: neighbouring whole triangles of one surface that share one estimate of their
// irradiance, where the paths are too few to estimate each alone (docs/ALGORITHM.md,
// "Clusters"). The element mesh only splits; a model tessellated finer than its paths
// resolve leaves triangles on which no particle lands, dark in every export. A cluster
// sums its members' exact tallies and divides by their summed area; each member keeps
// its own reflectance (L_A = rho_i / pi * Psi_C / |C|).
//
// Rule, a function of the geometry and the tallies alone (so the same for any thread count,
// and again when a file is read):
//  1. Surfaces: whole, diffuse pieces joined across each edge they share (two vertices at
//     the same positions) when of one material and sidedness and their planes within
//     crease_degrees. Pieces an element mesh split, mirrors and glass stay alone.
//  2. A surface is halved recursively: its pieces sorted along the longest axis of their
//     centroids' box and cut where half its area lies on either side.
//  3. A half is kept apart when both halves hold at least min_hits particles' worth of
//     power (a piece's tally in units of one path's power, summed over the channels and
//     sides: the hits of a path that loses no power, a lower bound otherwise), or when their
//     irradiances differ by more than significance standard deviations of that count's
//     binomial split by area (the solution varies there: a shadow's edge). Otherwise the
//     whole is one cluster.
// So a piece with enough hits, and the halves of a well-lit wall, stay their own, and
// only what the paths cannot resolve is merged, as far as it takes to reach min_hits.

#include <cstdint>
#include <vector>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::solver {

/// The default min_hits of qmcrad-preprocess (SolverSettings::cluster_hits): a cluster of
/// 16 hits estimates its irradiance to about 1/sqrt(16) = 25 % where a lone triangle of one
/// hit is 100 % off and one of none is black (docs/RESULTS.md section 5 measures the trade).
inline constexpr std::uint8_t kDefaultClusterHits = 16;

struct ClusterOptions {
  double min_hits = kDefaultClusterHits;
  double crease_degrees = 30;  ///< the facets of a 12-sided column (30 degrees) still join
  double significance = 3;
};

/// The pieces to cluster: per piece its scene triangle, its area (as the solution's), its
/// weight in hits (rule 3) and whether it may join a cluster (rule 1's whole diffuse ones).
struct ClusterInput {
  std::vector<std::uint32_t> triangle;
  std::vector<double> area;
  std::vector<double> hits;
  std::vector<std::uint8_t> may_join;
};

/// Per piece, its cluster: the index of the cluster's first piece (a piece alone is its own).
std::vector<std::uint32_t> cluster_pieces(const scene::Scene& scene, const ClusterInput& input, const ClusterOptions& options);

/// Clusters of more than one piece, and the pieces in them (of cluster_pieces' answer).
struct ClusterCounts {
  std::size_t clusters = 0, pieces = 0;
};
ClusterCounts count_clusters(const std::vector<std::uint32_t>& cluster);

}  // namespace qmcrad::solver
