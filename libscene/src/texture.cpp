// Texture lookups (texture.hpp) and a scene's textured reflectance and emission.

#include "qmcrad/scene/texture.hpp"

#include <algorithm>
#include <cmath>

#include "qmcrad/scene/scene.hpp"

#include "texture_bound.hpp"

namespace qmcrad::scene {

namespace {

// Code -> linear value, for 8-bit codes and (16) 16-bit ones: the sRGB curve (IEC
// 61966-2-1), or code / 255 (65535).
double srgb_decode(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
struct Decode {
  std::array<double, 256> srgb{}, linear{};
  std::vector<double> srgb16 = std::vector<double>(65536), linear16 = std::vector<double>(65536);
  Decode() {
    for (int k = 0; k < 256; ++k) {
      linear[static_cast<std::size_t>(k)] = k / 255.0;
      srgb[static_cast<std::size_t>(k)] = srgb_decode(k / 255.0);
    }
    for (std::size_t k = 0; k < 65536; ++k) {
      linear16[k] = static_cast<double>(k) / 65535.0;
      srgb16[k] = srgb_decode(linear16[k]);
    }
  }
};
const Decode& decode() {
  static const Decode d;
  return d;
}

}  // namespace

std::array<double, 4> detail::texel(const TexelImage& img, std::size_t index, bool srgb) {
  const Decode& d = decode();
  if (!img.rgba16.empty()) {
    const std::uint16_t* p = img.rgba16.data() + 4 * index;
    const auto& table = srgb ? d.srgb16 : d.linear16;
    return {table[p[0]], table[p[1]], table[p[2]], d.linear16[p[3]]};
  }
  const std::uint8_t* p = img.rgba.data() + 4 * index;
  const auto& table = srgb ? d.srgb : d.linear;
  return {table[p[0]], table[p[1]], table[p[2]], d.linear[p[3]]};
}

namespace {

// A coordinate brought into one period of its wrap before it becomes an index: huge or
// non-finite coordinates (a degenerate transform) must not overflow the conversion.
double reduce(double x, Texture::Wrap w) {
  if (!std::isfinite(x)) return 0;
  switch (w) {
    case Texture::Wrap::Repeat: return x - std::floor(x);
    case Texture::Wrap::MirroredRepeat: return x - 2 * std::floor(x / 2);
    case Texture::Wrap::ClampToEdge: return std::clamp(x, -1.0, 2.0);
  }
  return x;
}

// Texel index i of n in the wrap's pattern.
std::uint32_t wrap_index(long i, std::uint32_t n, Texture::Wrap w) {
  const long m = static_cast<long>(n);
  switch (w) {
    case Texture::Wrap::Repeat: return static_cast<std::uint32_t>(((i % m) + m) % m);
    case Texture::Wrap::MirroredRepeat: {
      const long k = ((i % (2 * m)) + 2 * m) % (2 * m);
      return static_cast<std::uint32_t>(k < m ? k : 2 * m - 1 - k);
    }
    case Texture::Wrap::ClampToEdge: return static_cast<std::uint32_t>(std::clamp(i, 0L, m - 1));
  }
  return 0;
}

}  // namespace

std::array<double, 4> Texture::lookup(double s, double t) const {
  if (!image || image->width == 0 || image->height == 0) return {1, 1, 1, 1};
  const std::uint32_t w = image->width, h = image->height;
  auto texel = [&](std::uint32_t i, std::uint32_t j) { return detail::texel(*image, std::size_t{j} * w + i, srgb); };
  const double x = reduce(s, wrap_s) * w, y = reduce(t, wrap_t) * h;
  if (filter == Filter::Nearest) {
    const auto i = static_cast<long>(std::floor(x)), j = static_cast<long>(std::floor(y));
    return texel(wrap_index(i, w, wrap_s), wrap_index(j, h, wrap_t));
  }
  // Bilinear between the texel centres around (x, y); linear values are interpolated (the
  // decoded ones, so that a filtered edge between two colours is their physical mix).
  const double fx = x - 0.5, fy = y - 0.5;
  const double x0 = std::floor(fx), y0 = std::floor(fy);
  const double ax = fx - x0, ay = fy - y0;
  const auto i0 = static_cast<long>(x0), j0 = static_cast<long>(y0);
  const std::uint32_t ia = wrap_index(i0, w, wrap_s), ib = wrap_index(i0 + 1, w, wrap_s);
  const std::uint32_t ja = wrap_index(j0, h, wrap_t), jb = wrap_index(j0 + 1, h, wrap_t);
  const auto p00 = texel(ia, ja), p10 = texel(ib, ja), p01 = texel(ia, jb), p11 = texel(ib, jb);
  std::array<double, 4> out{};
  for (std::size_t c = 0; c < 4; ++c)
    out[c] = (1 - ay) * ((1 - ax) * p00[c] + ax * p10[c]) + ay * ((1 - ax) * p01[c] + ax * p11[c]);
  return out;
}

std::array<double, 4> Texture::max() const {
  if (!image || image->rgba.empty()) return {1, 1, 1, 1};
  // The decoding is monotone: the largest code of each channel decodes to its largest value.
  std::array<double, 4> most{};
  const std::size_t n = image->rgba.size() / 4;
  for (std::size_t p = 0; p < n; ++p) {
    const std::array<double, 4> v = detail::texel(*image, p, srgb);
    for (std::size_t c = 0; c < 4; ++c) most[c] = std::max(most[c], v[c]);
  }
  return most;
}

std::string image_mime_type(const std::string& b) {
  if (b.size() >= 8 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return "image/png";
  if (b.size() >= 3 && static_cast<unsigned char>(b[0]) == 0xFF && static_cast<unsigned char>(b[1]) == 0xD8 &&
      static_cast<unsigned char>(b[2]) == 0xFF)
    return "image/jpeg";
  return "";
}

std::array<double, 6> texture_transform(const TexCoord& offset, double rotation, const TexCoord& scale) {
  // KHR_texture_transform: T(offset) R(rotation) S(scale), R = [cos sin; -sin cos].
  const double c = std::cos(rotation), s = std::sin(rotation);
  return {c * scale[0], s * scale[1], offset[0], -s * scale[0], c * scale[1], offset[1]};
}

namespace {

// The texture coordinates of the point with barycentric weights (b0, b1, b2) of triangle t
// for map m.
TexCoord coordinates(const Scene& s, const TextureMap& m, std::size_t t, double b0, double b1, double b2) {
  const auto& c = s.texcoords()[m.texcoord][t];
  return m.apply({b0 * c[0][0] + b1 * c[1][0] + b2 * c[2][0], b0 * c[0][1] + b1 * c[1][1] + b2 * c[2][1]});
}

// The factor times map's texture at the point (b1, b2) of triangle t.
Color times_texture(const Scene& s, const Color& factor, const TextureMap& m, std::size_t t, double b1, double b2) {
  const TexCoord st = coordinates(s, m, t, 1 - b1 - b2, b1, b2);
  return factor * detail::rgb(s.textures()[m.texture].lookup(st[0], st[1]));
}

Color held(const Color& c) {
  constexpr double k = Scene::kMaxTexturedReflectance;
  return {std::min(c.r, k), std::min(c.g, k), std::min(c.b, k)};
}

// The mean of f(b1, b2) over the sub-triangle with the given corners: its centroids of a
// 2^L x 2^L split (4^L points, a lattice that integrates the linear part exactly), L from
// the texels it covers (two points a texel, 4 to 4096 points).
template <class F>
auto sub_triangle_mean(const Scene& s, const TextureMap& m, std::size_t t, const Scene::Corners& k, F f) {
  std::array<TexCoord, 3> st{};
  for (std::size_t i = 0; i < 3; ++i) st[i] = coordinates(s, m, t, k[i][0], k[i][1], k[i][2]);
  const double uv_area =
      0.5 * std::abs((st[1][0] - st[0][0]) * (st[2][1] - st[0][1]) - (st[2][0] - st[0][0]) * (st[1][1] - st[0][1]));
  const TexelImage* img = s.textures()[m.texture].image.get();
  const double texels = img ? uv_area * img->width * img->height : 0;
  unsigned level = 1;
  while (level < 6 && std::pow(4.0, level) < 2 * texels) ++level;
  const int n = 1 << level;
  decltype(f(0.0, 0.0)) sum{};
  auto add = [&](double a, double b) {  // local weights (1 - a - b, a, b) of the corners
    const double w0 = 1 - a - b;
    sum = sum + f(w0 * k[0][1] + a * k[1][1] + b * k[2][1], w0 * k[0][2] + a * k[1][2] + b * k[2][2]);
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; i + j < n; ++j) {
      add((i + 1.0 / 3) / n, (j + 1.0 / 3) / n);
      if (i + j + 2 <= n) add((i + 2.0 / 3) / n, (j + 2.0 / 3) / n);
    }
  return sum * (1.0 / (static_cast<double>(n) * n));
}

}  // namespace

Color Scene::reflectance_at(std::size_t t, double b1, double b2) const {
  const Material& m = material_of(t);
  if (!m.reflectance_map) return m.reflectance;
  return held(times_texture(*this, m.reflectance, *m.reflectance_map, t, b1, b2));
}

Color Scene::emission_at(std::size_t t, double b1, double b2) const {
  const Material& m = material_of(t);
  if (!m.emission_map) return m.emission;
  return times_texture(*this, m.emission, *m.emission_map, t, b1, b2);
}

Color Scene::mean_reflectance(std::size_t t, const Corners& corners) const {
  const Material& m = material_of(t);
  if (!m.reflectance_map) return m.reflectance;
  return sub_triangle_mean(*this, *m.reflectance_map, t, corners,
                           [&](double b1, double b2) { return reflectance_at(t, b1, b2); });
}

Color Scene::mean_emission(std::size_t t, const Corners& corners) const {
  const Material& m = material_of(t);
  if (!m.emission_map) return m.emission;
  return sub_triangle_mean(*this, *m.emission_map, t, corners, [&](double b1, double b2) { return emission_at(t, b1, b2); });
}

Color detail::texel_bound(const Scene& s, std::size_t t) {
  const Material& m = s.material_of(t);
  const TextureMap& map = *m.emission_map;
  const Texture& x = s.textures()[map.texture];
  const std::uint32_t w = x.image->width, h = x.image->height;
  // The texels bilinear filtering can reach from the triangle's coordinates: their box,
  // one texel wider on each side, wrapped; the whole image when the box spans it.
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const auto& b : Scene::kWholeTriangle) {
    const TexCoord c = coordinates(s, map, t, b[0], b[1], b[2]);
    for (std::size_t k = 0; k < 2; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
  }
  auto span = [](double a, double b, std::uint32_t n) {
    const double i0 = std::floor(a * n - 0.5) - 1, i1 = std::floor(b * n - 0.5) + 2;
    return std::pair<double, double>{i0, i1};
  };
  const auto [i0, i1] = span(lo[0], hi[0], w);
  const auto [j0, j1] = span(lo[1], hi[1], h);
  if (!(i1 - i0 < w) || !(j1 - j0 < h) || !std::isfinite(i0 + i1 + j0 + j1)) return m.emission * s.texture_max()[map.texture];
  std::array<double, 4> most{};
  for (auto j = static_cast<long>(j0); j <= static_cast<long>(j1); ++j)
    for (auto i = static_cast<long>(i0); i <= static_cast<long>(i1); ++i) {
      const std::array<double, 4> v =
          detail::texel(*x.image, std::size_t{wrap_index(j, h, x.wrap_t)} * w + wrap_index(i, w, x.wrap_s), x.srgb);
      for (std::size_t c = 0; c < 3; ++c) most[c] = std::max(most[c], v[c]);
    }
  return m.emission * Color{most[0], most[1], most[2]};
}

bool Scene::clear_at(std::size_t t, double b1, double b2) const {
  const Material& m = material_of(t);
  if (!m.mask) return false;
  double a = m.opacity;
  if (m.opacity_map) {
    const TexCoord st = coordinates(*this, *m.opacity_map, t, 1 - b1 - b2, b1, b2);
    a *= d_.textures[m.opacity_map->texture].lookup(st[0], st[1])[m.opacity_channel];
  }
  return a < m.alpha_cutoff;
}

double Scene::coverage(std::size_t t, const Corners& corners) const {
  const Material& m = material_of(t);
  if (!m.mask) return 1;
  if (!m.opacity_map) return clear_at(t, 0, 0) ? 0 : 1;
  return sub_triangle_mean(*this, *m.opacity_map, t, corners,
                           [&](double b1, double b2) { return clear_at(t, b1, b2) ? 0.0 : 1.0; });
}

bool Scene::has_cut_outs() const {
  for (const Material& m : d_.materials)
    if (m.mask) return true;
  return false;
}

}  // namespace qmcrad::scene
