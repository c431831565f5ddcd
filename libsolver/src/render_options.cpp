// The render options' checks and the catalogues of their choices (render.hpp).

#include <cmath>
#include <stdexcept>
#include <string>

#include "qmcrad/solver/catalogue.hpp"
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
  if (o.portal_samples == 0) o.portal_samples = kPortalSamplesInImages;
  if (o.portal_samples > 4096) throw std::invalid_argument("portal_samples must be at most 4096");
  if (o.sky_samples == 0) o.sky_samples = kSkySamplesInImages;
  if (o.sky_samples > 4096) throw std::invalid_argument("sky_samples must be at most 4096");
  if (!o.width || !o.height || std::uint64_t{o.width} * o.height > (std::uint64_t{1} << 28))
    throw std::invalid_argument("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                " must have 1 to 2^28 pixels");
  scene::validate_camera(camera, {"camera", 0});
  return o;
}

namespace {

// A new light choice: an entry here, a LightRule (light_choice.hpp) and its case in make_light_rule.
constexpr LightChoiceInfo kLightChoices[] = {
    {LightChoice::Auto, "auto", "all up to 16 lights, local up to 64, then stratified"},
    {LightChoice::All, "all", "every light at every sample"},
    {LightChoice::Local, "local", "one light per sample by its contribution, stratified over the pixel"},
    {LightChoice::Stratified, "stratified", "one light per sample by its power, stratified over the pixel"},
    {LightChoice::Permutation, "permutation", "the paper's: a permutation of the lights per pixel"},
};

// A new pixel sampler: an entry here and its case in PixelSampler (sampling.hpp).
constexpr PixelSamplesInfo kPixelSamples[] = {
    {PixelSamples::OwenSobol, "owen-sobol",
     "a Sobol (0,2)-sequence Owen-scrambled per pixel: neighbouring pixels independent, an edge's error noise rather than a "
     "band"},
    {PixelSamples::Halton, "halton", "the paper's Halton (2, 3) points, the same in every pixel"},
};

}  // namespace

std::span<const LightChoiceInfo> light_choice_catalogue() { return kLightChoices; }

LightChoice parse_light_choice(std::string_view name) {
  return catalogue_entry(light_choice_catalogue(), name, "light choice").kind;
}

std::string_view light_choice_name(LightChoice c) { return catalogue_entry_of(light_choice_catalogue(), c).name; }

std::span<const PixelSamplesInfo> pixel_samples_catalogue() { return kPixelSamples; }

PixelSamples parse_pixel_samples(std::string_view name) {
  return catalogue_entry(pixel_samples_catalogue(), name, "pixel samples").kind;
}

std::string_view pixel_samples_name(PixelSamples p) { return catalogue_entry_of(pixel_samples_catalogue(), p).name; }

}  // namespace qmcrad::solver
