// Textures: lookups, wrap modes, transforms, and the readers' conventions (an OBJ's map_Kd
// and a glTF's baseColorTexture of the same image on the same quad agree).

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include <gtest/gtest.h>

#include "qmcrad/scene/export.hpp"
#include "qmcrad/scene/scene.hpp"

#include "../../libscene/src/io/texels.hpp"  // internal: the readers' image decoding
#include "helpers.hpp"

namespace sc = qmcrad::scene;
using sc::testing::all;
using sc::testing::expect_error;
using sc::testing::fixture;
using sc::testing::has_warning;

namespace {

// A 2 x 2 texture: red, green above; blue, white below (8-bit codes given linear).
sc::Texture quadrants(sc::Texture::Filter filter, sc::Texture::Wrap wrap) {
  auto img = std::make_shared<sc::TexelImage>();
  img->width = img->height = 2;
  img->rgba = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  sc::Texture t;
  t.image = img;
  t.srgb = false;
  t.filter = filter;
  t.wrap_s = t.wrap_t = wrap;
  return t;
}

// The triangle of s holding the point (x, y) of the z = 0 plane and its weights of
// vertices 1 and 2.
struct At {
  std::size_t t;
  double b1, b2;
};
std::optional<At> locate(const sc::Scene& s, double x, double y) {
  for (std::size_t t = 0; t < s.triangle_count(); ++t) {
    const sc::Vec3 a = s.vertex(t, 0), b = s.vertex(t, 1), c = s.vertex(t, 2);
    const double d = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    const double b1 = ((x - a.x) * (c.y - a.y) - (c.x - a.x) * (y - a.y)) / d;
    const double b2 = ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / d;
    if (b1 >= 0 && b2 >= 0 && b1 + b2 <= 1) return At{t, b1, b2};
  }
  return std::nullopt;
}

sc::Color reflectance_at(const sc::Scene& s, double x, double y) {
  const auto at = locate(s, x, y);
  if (!at) return {-1, -1, -1};
  return s.reflectance_at(at->t, at->b1, at->b2);
}

double distance(sc::Color a, sc::Color b) { return (a - b).norm(); }

}  // namespace

TEST(Texture, NearestAndBilinearLookups) {
  const sc::Texture nearest = quadrants(sc::Texture::Filter::Nearest, sc::Texture::Wrap::Repeat);
  EXPECT_EQ(nearest.lookup(0.1, 0.1)[0], 1.0);  // top left: red
  EXPECT_EQ(nearest.lookup(0.9, 0.1)[1], 1.0);  // top right: green
  EXPECT_EQ(nearest.lookup(0.1, 0.9)[2], 1.0);  // bottom left: blue
  const sc::Texture linear = quadrants(sc::Texture::Filter::Linear, sc::Texture::Wrap::ClampToEdge);
  // At a texel's centre, its own value; midway between red and green, half of each.
  EXPECT_EQ(linear.lookup(0.25, 0.25)[0], 1.0);
  EXPECT_EQ(linear.lookup(0.25, 0.25)[1], 0.0);
  EXPECT_DOUBLE_EQ(linear.lookup(0.5, 0.25)[0], 0.5);
  EXPECT_DOUBLE_EQ(linear.lookup(0.5, 0.25)[1], 0.5);
  // Clamped: beyond the edge the edge texel's value.
  EXPECT_EQ(linear.lookup(-3.0, 0.25)[0], 1.0);
}

// A 16-bit PNG keeps its 16 bits: codes 257 k + 1 and 257 k + 100, one 8-bit code apart
// from nothing, read back as themselves (linear: code / 65535 exactly, the same division);
// an alpha of 65534 is not opaque; the sRGB curve is applied to the 16-bit value.
TEST(Texture, SixteenBitImagesKeepTheirBits) {
  const auto img = sc::detail::read_texel_image(fixture("textures/ramp16.png"), {"test", 0});
  ASSERT_EQ(img->rgba16.size(), 16u);
  sc::Texture t;
  t.image = img;
  t.srgb = false;
  t.filter = sc::Texture::Filter::Nearest;
  const std::uint16_t green[] = {257 * 100 + 1, 257 * 100 + 100, 257 * 100 + 120, 12345};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(t.lookup((i + 0.5) / 4, 0.5)[1], green[i] / 65535.0) << i;
  EXPECT_EQ(t.lookup(0.125, 0.5)[3], 65534 / 65535.0);
  EXPECT_EQ(img->rgba[3], 255);  // its 8-bit rounding, which writers use, is opaque
  EXPECT_EQ(t.lookup(0.375, 0.5)[0], 1 / 65535.0);
  t.srgb = true;
  const double c = 32768 / 65535.0;
  EXPECT_NEAR(t.lookup(0.625, 0.5)[0], std::pow((c + 0.055) / 1.055, 2.4), 1e-15);
  EXPECT_NEAR(t.max()[1], std::pow(((257 * 100 + 120) / 65535.0 + 0.055) / 1.055, 2.4), 1e-15);  // the largest green
}

TEST(Texture, WrapModes) {
  const sc::Texture repeat = quadrants(sc::Texture::Filter::Nearest, sc::Texture::Wrap::Repeat);
  const sc::Texture mirror = quadrants(sc::Texture::Filter::Nearest, sc::Texture::Wrap::MirroredRepeat);
  const sc::Texture clamp = quadrants(sc::Texture::Filter::Nearest, sc::Texture::Wrap::ClampToEdge);
  // s = 1.1: repeat reads s = 0.1 (red column), mirror reads 0.9 (green), clamp the edge (green).
  EXPECT_EQ(repeat.lookup(1.1, 0.1)[0], 1.0);
  EXPECT_EQ(mirror.lookup(1.1, 0.1)[1], 1.0);
  EXPECT_EQ(clamp.lookup(1.1, 0.1)[1], 1.0);
  // Negative and huge coordinates stay in range; non-finite ones read a texel, not garbage.
  EXPECT_EQ(repeat.lookup(-0.9, 0.1)[0], 1.0);
  for (const double s : {1e300, -1e300, std::nan(""), std::numeric_limits<double>::infinity()}) {
    const auto v = mirror.lookup(s, 0.1);
    EXPECT_TRUE(v[3] == 1.0) << s;
  }
}

TEST(Texture, TransformMatchesKhrTextureTransform) {
  // KHR_texture_transform's example: offset (0.5, 0), rotation pi/2, scale (2, 1) maps
  // (1, 0) to offset + R (2, 0) = (0.5, 0) + (2 cos, -2 sin) = (0.5, -2).
  sc::TextureMap m;
  m.transform = sc::texture_transform({0.5, 0}, std::acos(-1.0) / 2, {2, 1});
  const sc::TexCoord p = m.apply({1, 0});
  EXPECT_NEAR(p[0], 0.5, 1e-12);
  EXPECT_NEAR(p[1], -2.0, 1e-12);
}

TEST(Texture, ObjMapKdMatchesTheGltfTextureOnTheSameQuad) {
  // The same image on the same quad through OBJ's v-up coordinates and glTF's t-down ones:
  // at each texel's centre the same reflectance, Kd (baseColorFactor) times the texel.
  const auto obj = sc::load_scene(fixture("textures/textured.obj"));
  const auto gltf = sc::load_scene(fixture("gltf/textured.gltf"));
  EXPECT_FALSE(has_warning(obj.warnings, "map_Kd")) << all(obj.warnings);
  const sc::Color red{0.8, 0, 0}, green{0, 0.6, 0}, blue{0, 0, 0.4}, white{0.8, 0.6, 0.4};
  const struct {
    double x, y;
    sc::Color expected;
  } points[] = {{0.25, 0.75, red}, {0.75, 0.75, green}, {0.25, 0.25, blue}, {0.75, 0.25, white}};
  for (const auto& p : points) {
    EXPECT_LT(distance(reflectance_at(obj.scene, p.x, p.y), p.expected), 1e-12) << p.x << " " << p.y;
    EXPECT_LT(distance(reflectance_at(gltf.scene, p.x, p.y), p.expected), 1e-12) << p.x << " " << p.y;
  }
  EXPECT_NE(obj.scene.fingerprint(), sc::load_scene(fixture("textures/missing_image.obj")).scene.fingerprint());
}

// WebP (EXT_texture_webp, required, and an OBJ's map_Kd): floor.webp, floor.png
// losslessly, decodes to floor.png's texels; the glTF's fallback image (checker.png) is not
// the one read.
TEST(Texture, WebpImagesAreDecoded) {
  const auto png = sc::load_scene(fixture("textures/floor.gltf"));
  const auto gltf = sc::load_scene(fixture("textures/floor_webp.gltf"));
  const auto obj = sc::load_scene(fixture("textures/floor_webp.obj"));
  ASSERT_EQ(gltf.scene.textures().size(), 1u);
  ASSERT_EQ(obj.scene.textures().size(), 1u);
  EXPECT_FALSE(has_warning(gltf.warnings, "EXT_texture_webp")) << all(gltf.warnings);
  EXPECT_EQ(gltf.scene.textures()[0].image->rgba, png.scene.textures()[0].image->rgba);
  EXPECT_EQ(obj.scene.textures()[0].image->rgba, png.scene.textures()[0].image->rgba);
  // An image that decodes as nothing leaves the file readable, as a missing one does.
  const auto garbage = sc::load_scene(fixture("textures/floor_garbage_image.gltf"));
  EXPECT_EQ(garbage.scene.triangle_count(), png.scene.triangle_count());
  EXPECT_TRUE(has_warning(garbage.warnings, "/images/0: ")) << all(garbage.warnings);
  EXPECT_TRUE(has_warning(garbage.warnings, "the factor alone is used")) << all(garbage.warnings);
  const auto lfs = sc::load_scene(fixture("textures/floor_lfs_image.gltf"));
  EXPECT_TRUE(has_warning(lfs.warnings, "/images/0: the file is a Git LFS pointer")) << all(lfs.warnings);
}

TEST(Texture, ObjTextureFaults) {
  const auto missing = sc::load_scene(fixture("textures/missing_image.obj"));
  EXPECT_TRUE(has_warning(missing.warnings, "nowhere.png")) << all(missing.warnings);
  EXPECT_FALSE(missing.scene.material_of(0).reflectance_map.has_value());
  EXPECT_LT(distance(missing.scene.material_of(0).reflectance, {0.8, 0.6, 0.4}), 1e-12);
  const auto garbage = sc::load_scene(fixture("textures/garbage_image.obj"));
  EXPECT_TRUE(has_warning(garbage.warnings, "garbage.png' cannot be decoded")) << all(garbage.warnings);
  expect_error("textures/bad_map_option.obj", sc::SceneError::Kind::Invalid, {"bad_map_option.mtl:3", "-zoom"});
  const auto bad_vt = sc::load_scene(fixture("textures/bad_vt_index.obj"));
  EXPECT_TRUE(has_warning(bad_vt.warnings, "texture coordinate index 9 out of range (4) at line 11")) << all(bad_vt.warnings);
}

TEST(Texture, AlphaModes) {
  // sheet.gltf: MASK at 0.5 of the base colour texture's alpha, clear where s < 1/2.
  const auto mask = sc::load_scene(fixture("textures/sheet.gltf"));
  const sc::Scene& s = mask.scene;
  std::size_t sheet = 0;
  while (!s.material_of(sheet).mask) ++sheet;
  EXPECT_TRUE(s.has_cut_outs());
  // Triangle 0 of the sheet is (-1,-1) (1,-1) (1,1): (b1, b2) = (0.5, 0.25) is x = 0.5.
  EXPECT_FALSE(s.clear_at(sheet, 0.5, 0.25));
  EXPECT_TRUE(s.clear_at(sheet + 1, 0.25, 0.5));                                    // triangle 1: (-1,-1) (1,1) (-1,1), x = -0.5
  EXPECT_NEAR(s.coverage(sheet, {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}), 0.75, 0.02);  // 3/4 of it is at x > 0
  const auto blend = sc::load_scene(fixture("textures/sheet_blend.gltf"));
  EXPECT_TRUE(has_warning(blend.warnings, "alphaMode BLEND is read as MASK with alphaCutoff 0.5")) << all(blend.warnings);
  EXPECT_TRUE(blend.scene.has_cut_outs());
  expect_error("textures/sheet_bad_mode.gltf", sc::SceneError::Kind::Invalid, {"/materials/0/alphaMode", "'CLEAR'"});
  // map_d of a grey image: its red channel.
  const auto obj = sc::load_scene(fixture("textures/sheet.obj"));
  for (std::size_t t = 0; t < obj.scene.triangle_count(); ++t)
    if (obj.scene.material_of(t).mask) {
      EXPECT_EQ(obj.scene.material_of(t).opacity_channel, 0);
    }
}

TEST(Texture, ExportedWithoutItsFileBytesAsAStoredPng) {
  // textured.gltf's image is a data URI, whose bytes the reader does not keep: the writer
  // encodes the texels as an uncompressed PNG, which reads back texel for texel.
  const sc::Scene s = sc::load_scene(fixture("gltf/textured.gltf")).scene;
  ASSERT_TRUE(s.textures().at(0).image->encoded.empty());
  sc::GltfExport e;
  e.unlit = true;
  e.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  e.triangles = {{0, 1, 2}};
  e.texcoords = {{0, 1}, {1, 1}, {1, 0}};
  e.textures = s.textures();
  sc::Material m;
  m.reflectance_map = sc::TextureMap{};
  e.materials = {m};
  e.triangle_material = {0};
  const auto dir = std::filesystem::temp_directory_path() / "qmcrad_stored_png_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "stored.glb").string();
  sc::write_glb(e, path);
  const sc::Scene back = sc::load_scene(path).scene;
  ASSERT_EQ(back.textures().size(), 1u);
  EXPECT_EQ(back.textures()[0].image->rgba, s.textures()[0].image->rgba);
  EXPECT_EQ(back.textures()[0].image->mime_type, "image/png");  // kept from the glb's buffer view
  EXPECT_EQ(back.textures()[0].filter, sc::Texture::Filter::Nearest);
  std::filesystem::remove_all(dir);
}

TEST(Texture, EmissionBoundHoldsEverywhere) {
  // The largest emission on each triangle (the particle pass's bound for a textured
  // emitter's starts) is at least the emission at every point of it.
  const sc::Scene s = sc::load_scene(fixture("textures/furnace.gltf")).scene;
  ASSERT_TRUE(s.material_of(0).emission_map);  // a textured emitter: its bound is the texels'
  for (std::size_t t = 0; t < s.triangle_count(); ++t)
    for (int i = 0; i <= 20; ++i)
      for (int j = 0; i + j <= 20; ++j) {
        const sc::Color e = s.emission_at(t, i / 20.0, j / 20.0), b = s.max_emission(t);
        EXPECT_LE(e.r, b.r + 1e-15) << t;
        EXPECT_LE(e.g, b.g + 1e-15) << t;
      }
}
