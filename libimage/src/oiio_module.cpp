// The OpenImageIO module (oiio_backend.hpp): a MODULE library that libimage loads with
// dlopen. Nothing here throws across the boundary: errors come back as strings.

#include <cstddef>
#include <exception>

#include <OpenImageIO/imageio.h>

#include "oiio_backend.hpp"

namespace qmcrad::image::detail {

namespace {

OIIO::TypeDesc type_of(PixelType t) {
  switch (t) {
    case PixelType::UInt8: return OIIO::TypeDesc::UINT8;
    case PixelType::UInt16: return OIIO::TypeDesc::UINT16;
    case PixelType::Half: return OIIO::TypeDesc::HALF;
    case PixelType::Float: break;
  }
  return OIIO::TypeDesc::FLOAT;
}

std::string write(const std::string& path, const PixelsToWrite& p) try {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return "OpenImageIO cannot write this type: " + OIIO::geterror();
  OIIO::ImageSpec spec(static_cast<int>(p.width), static_cast<int>(p.height), 3, type_of(p.type));
  for (const auto& [k, v] : p.attributes) spec.attribute(k, v);
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, p.rgb) || !out->close()) return out->geterror();
  return {};
} catch (const std::exception& e) {
  return e.what();
}

std::string read(const std::string& path, PixelsRead& r) try {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return "cannot read the image: " + OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) return "no pixels";
  const auto w = static_cast<std::size_t>(spec.width), h = static_cast<std::size_t>(spec.height);
  const auto nc = static_cast<std::size_t>(spec.nchannels);
  std::vector<float> px(w * h * nc);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data())) return in->geterror();
  r.width = static_cast<std::uint32_t>(w);
  r.height = static_cast<std::uint32_t>(h);
  r.rgb.resize(w * h * 3);
  for (std::size_t i = 0; i < w * h; ++i)
    for (std::size_t c = 0; c < 3; ++c) r.rgb[3 * i + c] = px[i * nc + (nc >= 3 ? c : 0)];
  for (const auto& a : spec.extra_attribs) {
    const std::string name = a.name().string();
    if (name.rfind("qmcrad:", 0) == 0) r.metadata[name.substr(7)] = a.get_string();
  }
  return {};
} catch (const std::exception& e) {
  return e.what();
}

const OiioBackend kBackend{kBackendAbi, &write, &read};

}  // namespace

}  // namespace qmcrad::image::detail

extern "C" __attribute__((visibility("default"))) const qmcrad::image::detail::OiioBackend* qmcrad_image_oiio_backend() {
  return &qmcrad::image::detail::kBackend;
}
