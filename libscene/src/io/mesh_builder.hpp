#pragma once
// What the PLY, OFF and STL readers share: vertices and polygons in, MeshData out. Every
// polygon's indices are checked (the message names its file and line, or its face number
// in a binary file), polygons are ear-clipped, faces of fewer than 3 vertices are counted
// into one warning, and colours (per face, or else the mean of the face's vertex colours)
// become diffuse materials, one per distinct 8-bit colour.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "qmcrad/scene/import.hpp"

namespace qmcrad::scene::detail {

/// An 8-bit RGB colour, as PLY and OFF files carry them (floats in [0, 1] are scaled).
using Rgb8 = std::array<int, 3>;

/// The warning for polygons that ear clipping could not cut (fanned instead), first at where.
Diagnostic fallback_warning(std::size_t polygons, const Location& where);
/// The warning for faces of fewer than 3 vertices, first at where.
Diagnostic short_faces_warning(std::size_t faces, const Location& where);

/// A colour channel from a file: integers 0..255 as they are, floats in [0, 1] scaled.
int color_channel(double value, bool is_float);

/// Ear clipping of a file's polygons with the bookkeeping every reader shares (MeshBuilder,
/// the OBJ reader): polygons of more than three vertices counted into
/// MeshData::polygons_triangulated, and those ear clipping could not cut (fanned instead)
/// into one warning, first at where.
class PolygonCutter {
 public:
  /// The triangles of polygon (indices into vertices), of the face at where.
  std::vector<std::array<std::uint32_t, 3>> cut(const std::vector<Vec3>& vertices, const std::vector<std::uint32_t>& polygon,
                                                const Location& where, MeshData& mesh);
  /// The fallback warning into mesh, when any polygon fell back.
  void warn(MeshData& mesh) const;

 private:
  std::size_t fell_back_ = 0;
  Location first_;
};

class MeshBuilder {
 public:
  /// colors: whether the caller asked for the file's colours as materials.
  MeshBuilder(std::string path, bool colors);

  /// Reserves for about n vertices (the caller bounds n by the bytes the file holds).
  void reserve_vertices(std::uint64_t n);
  /// Appends a vertex; a non-finite coordinate is an error at where.
  void add_vertex(const Vec3& p, const Location& where);
  /// The vertex colour of the last vertex added.
  void set_vertex_color(const Rgb8& c);
  /// The normal of the last vertex added (PLY nx, ny, nz): the triangles' corner normals
  /// (MeshData::corner_normals); a non-finite one is an error at where.
  void set_vertex_normal(const Vec3& n, const Location& where);
  std::size_t vertex_count() const { return mesh_.vertices.size(); }

  /// Adds a polygon (indices into the vertices, which must all be read by then), with its
  /// face colour if the file gives one.
  void add_polygon(std::span<const std::int64_t> polygon, const Location& where, const std::optional<Rgb8>& color = {});
  /// Adds a triangle strip (PLY tristrips): -1 restarts; every other triangle is flipped
  /// so that all keep the strip's winding; degenerate triangles of the strip are dropped.
  void add_strip(std::span<const std::int64_t> strip, const Location& where);

  /// A warning of the file's own (line 0: the file as a whole).
  void warn(const Location& where, const std::string& message);

  /// The mesh; throws SceneError(Invalid) when it has no face.
  MeshData finish();

 private:
  std::vector<Vec3> vertex_normal_;
  std::uint32_t material_for(const std::optional<Rgb8>& face, std::span<const std::int64_t> polygon);
  void check_indices(std::span<const std::int64_t> polygon, const Location& where) const;

  std::string path_;
  bool colors_;
  MeshData mesh_;
  std::vector<Rgb8> vertex_color_;
  std::map<Rgb8, std::uint32_t> by_color_;
  std::vector<std::uint32_t> scratch_;
  PolygonCutter cutter_;
  std::size_t short_faces_ = 0, strip_degenerate_ = 0;
  bool warned_white_ = false;  // a colour channel of 255 (reflectance 0.999) was reported
  Location first_short_;
};

}  // namespace qmcrad::scene::detail
