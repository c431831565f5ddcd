// The render options' checks and the names of their enums (render.hpp).

#include <cmath>
#include <stdexcept>
#include <string>

#include "qmcrad/solver/render.hpp"

namespace qmcrad::solver {

RenderOptions checked_options(const RenderOptions& options, const scene::Camera& camera) {
  RenderOptions o = options;
  if (!o.width) o.width = camera.width;
  if (!o.height) o.height = camera.height;
  if (o.spp == 0) throw std::invalid_argument("spp (eye samples per pixel) must be at least 1");
  if (o.max_spp > (1u << 16)) throw std::invalid_argument("max_spp must be at most 65536");
  if (!(o.seconds >= 0) || !std::isfinite(o.seconds)) throw std::invalid_argument("seconds must be a finite number >= 0");
  if (o.max_spp > o.spp && !(o.pixel_error > 0 && std::isfinite(o.pixel_error)))
    throw std::invalid_argument("pixel_error must be a positive number");
  if (o.light_samples == 0) throw std::invalid_argument("light_samples must be at least 1");
  if (!o.width || !o.height || std::uint64_t{o.width} * o.height > (std::uint64_t{1} << 28))
    throw std::invalid_argument("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                " must have 1 to 2^28 pixels");
  scene::validate_camera(camera, {"camera", 0});
  return o;
}

std::optional<LightChoice> parse_light_choice(const std::string& name) {
  for (const LightChoice c :
       {LightChoice::Auto, LightChoice::Local, LightChoice::Stratified, LightChoice::All, LightChoice::Permutation})
    if (name == light_choice_name(c)) return c;
  return std::nullopt;
}

std::optional<PixelSamples> parse_pixel_samples(const std::string& name) {
  for (const PixelSamples p : {PixelSamples::OwenSobol, PixelSamples::Halton})
    if (name == pixel_samples_name(p)) return p;
  return std::nullopt;
}

const char* pixel_samples_name(PixelSamples p) {
  switch (p) {
    case PixelSamples::OwenSobol: return "owen-sobol";
    case PixelSamples::Halton: return "halton";
  }
  return "?";
}

const char* light_choice_name(LightChoice c) {
  switch (c) {
    case LightChoice::Auto: return "auto";
    case LightChoice::Local: return "local";
    case LightChoice::Stratified: return "stratified";
    case LightChoice::All: return "all";
    case LightChoice::Permutation: return "permutation";
  }
  return "?";
}

}  // namespace qmcrad::solver
