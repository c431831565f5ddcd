// qmcrad's Python module (pybind11): the libraries as qmcrad-seq, qmcrad-preprocess and
// qmcrad-render use them, with numpy arrays in and out (python/qmcrad/__init__.py documents
// it for Python). The same calls as the tools with the same settings give the same numbers:
// the tests compare them bit for bit (tests/python/test_qmcrad.py).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "qmcrad/image/image.hpp"
#include "qmcrad/image/io.hpp"
#include "qmcrad/qmc/discrepancy.hpp"
#include "qmcrad/qmc/error.hpp"
#include "qmcrad/qmc/sequence.hpp"
#include "qmcrad/scene/error.hpp"
#include "qmcrad/scene/files.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/photometry.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/solver/emitters.hpp"
#include "qmcrad/solver/metrics.hpp"
#include "qmcrad/solver/photometry.hpp"
#include "qmcrad/solver/refine.hpp"
#include "qmcrad/solver/render.hpp"
#include "qmcrad/solver/solution.hpp"
#include "qmcrad/solver/solution_file.hpp"
#include "qmcrad/solver/solve.hpp"
#include "qmcrad/solver/walk.hpp"
#include "qmcrad/version.hpp"

namespace py = pybind11;
namespace qmc = qmcrad::qmc;
namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace im = qmcrad::image;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

unsigned threads_or_all(unsigned threads) { return threads ? threads : std::max(1u, std::thread::hardware_concurrency()); }

Array rows(std::size_t n, std::size_t width) { return Array({n, width}); }

template <class T, class F>
Array table(const std::vector<T>& items, std::size_t width, F&& row) {
  Array a = rows(items.size(), width);
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < items.size(); ++i) row(items[i], &m(static_cast<py::ssize_t>(i), 0));
  return a;
}

Array colours(const std::vector<sc::Color>& c) {
  return table(c, 3, [](const sc::Color& x, double* o) { o[0] = x.r, o[1] = x.g, o[2] = x.b; });
}

py::tuple rgb(const sc::Color& c) { return py::make_tuple(c.r, c.g, c.b); }
py::tuple xyz(const sc::Vec3& v) { return py::make_tuple(v.x, v.y, v.z); }

// --- sequences -------------------------------------------------------------------------

// qmcrad-seq's points: count x dims doubles from point start on.
Array sequence(const std::string& name, std::uint64_t count, std::uint32_t dims, std::uint64_t start, std::uint64_t seed,
               std::uint64_t points, const std::string& padding) {
  if (count == 0 || dims == 0) throw py::value_error("count and dims must be at least 1");
  qmc::SequenceOptions o;
  o.kind = qmc::parse_sequence(name);
  o.dims = dims;
  o.seed = seed;
  o.padding = qmc::parse_padding(padding);
  o.points = points ? points : start + count;  // Hammersley: N defaults to the points made, as qmcrad-seq's
  if (seed && !qmc::seed_changes_points(o))
    throw py::value_error("seed needs a randomised sequence, lcg or icg, or padding (" + name + " would not change)");
  const qmc::Sequence s(o);
  Array a = rows(count, dims);
  double* p = a.mutable_data();
  {
    py::gil_scoped_release unlocked;
    for (std::uint64_t k = 0; k < count; ++k) s.point(start + k, std::span<double>(p + k * dims, dims));
  }
  return a;
}

double discrepancy(const Array& points, const std::string& kind) {
  if (points.ndim() != 2 || points.shape(1) == 0) throw py::value_error("points must be an array of shape (N, dims)");
  const std::span<const double> all(points.data(), static_cast<std::size_t>(points.size()));
  const auto dims = static_cast<std::size_t>(points.shape(1));
  if (kind == "l2star") return qmc::l2_star_discrepancy(all, dims);
  if (kind == "star") return qmc::star_discrepancy(all, dims);
  throw py::value_error("discrepancy kind '" + kind + "' is not l2star or star");
}

py::list sequences() {
  py::list out;
  for (const auto& s : qmc::sequence_catalogue()) {
    py::dict d;
    d["name"] = std::string(s.name);
    d["description"] = std::string(s.description);
    d["randomised"] = s.randomised;
    d["extensible"] = s.extensible;
    d["max_dims"] = s.max_dims == UINT32_MAX ? py::object(py::none()) : py::object(py::int_(s.max_dims));
    out.append(d);
  }
  return out;
}

// --- scenes ----------------------------------------------------------------------------

// A loaded scene and its ray caster (Embree's BVH), built on first use.
struct PyScene {
  std::shared_ptr<const sc::Scene> scene;
  std::vector<std::string> warnings;
  mutable std::shared_ptr<const sc::RayCaster> caster;
  const sc::RayCaster& cast() const {
    if (!caster) caster = std::make_shared<const sc::RayCaster>(*scene);
    return *caster;
  }
};

PyScene load_scene(const std::string& path) {
  sc::LoadedScene loaded;
  {
    py::gil_scoped_release unlocked;
    loaded = sc::load_scene(path);
  }
  PyScene s{std::make_shared<const sc::Scene>(std::move(loaded.scene)), {}, {}};
  for (const auto& w : loaded.warnings) s.warnings.push_back(w.str());
  return s;
}

py::list materials(const sc::Scene& s) {
  py::list out;
  for (const sc::Material& m : s.materials) {
    py::dict d;
    d["name"] = m.name;
    d["reflectance"] = rgb(m.reflectance);
    d["emission"] = rgb(m.emission);
    d["mirror"] = m.mirror;
    d["textured"] = m.textured();
    d["cut_out"] = m.mask;
    out.append(d);
  }
  return out;
}

py::list light_sources(const sc::Scene& s) {
  py::list out;
  for (const sc::Light& l : s.light_sources) {
    py::dict d;
    d["kind"] = std::string(sc::light_kind_name(l.kind));
    d["name"] = l.name;
    d["position"] = xyz(l.position);
    d["direction"] = xyz(l.direction);
    d["intensity"] = rgb(l.intensity);
    d["irradiance"] = rgb(l.irradiance);
    if (l.kind == sc::Light::Kind::Spot) d["cone"] = py::make_tuple(l.inner_cone, l.outer_cone);
    out.append(d);
  }
  return out;
}

py::list cameras(const sc::Scene& s) {
  py::list out;
  for (const sc::Camera& c : s.cameras) {
    py::dict d;
    d["name"] = c.name;
    d["eye"] = xyz(c.eye);
    d["look_at"] = xyz(c.look_at);
    d["up"] = xyz(c.up);
    d["fov_y"] = c.fov_y;
    d["width"] = c.width;
    d["height"] = c.height;
    out.append(d);
  }
  return out;
}

// What qmcrad-preprocess --json says of the lights: one entry per kind of emitter.
py::list light_summary(const sc::Scene& s) {
  py::list out;
  for (const sv::LightSummary& l : sv::light_summary(s)) {
    py::dict d;
    d["kind"] = l.kind;
    d["name"] = l.name;
    d["count"] = l.count;
    d["flux_w"] = std::vector<double>{l.flux.r, l.flux.g, l.flux.b};  // a list, as in the JSON
    d["lumens"] = sc::kLuminousEfficacy * sc::luma(l.flux);
    out.append(d);
  }
  return out;
}

// --- solutions -------------------------------------------------------------------------

struct PySolution {
  sv::Solution solution;
  py::dict figures;  ///< qmcrad-preprocess --json's figures of the run (empty when read from a file)
};

py::dict summary(const sv::PhotometrySummary& x) {
  py::dict d;
  d["name"] = x.name;
  d["elements"] = x.elements;
  d["area_m2"] = x.area;
  d["illuminance_min_lux"] = x.e_min;
  d["illuminance_mean_lux"] = x.e_mean;
  d["illuminance_max_lux"] = x.e_max;
  d["uniformity_u0"] = x.u0;
  d["luminance_mean_cd_m2"] = x.l_mean;
  return d;
}

py::dict photometry_figures(const sv::Solution& solution, const sc::Scene& scene) {
  const sv::Photometry ph = sv::photometry(solution, scene);
  py::list by_material, by_surface;
  for (const auto& x : ph.by_material) by_material.append(summary(x));
  for (const auto& x : ph.by_surface) by_surface.append(summary(x));
  py::dict d;
  d["all"] = summary(ph.all);
  d["by_material"] = by_material;
  d["by_surface"] = by_surface;
  return d;
}

// qmcrad-preprocess --json's figures of the run (the library's, under the same keys).
py::dict figures(const sv::Solver& solver, const sv::Solution& s, const sc::Scene& scene) {
  return py::module_::import("json").attr("loads")(sv::run_figures_json(solver, s, scene));
}

struct SolveArgs {
  std::uint64_t paths;
  std::string sequence;
  std::uint64_t seed;
  std::optional<std::uint32_t> bounces;
  std::string termination, layout;
  std::optional<std::string> refine;  ///< none: auto, or none with replicates (qmcrad-preprocess's default)
  double refine_tolerance;
  std::uint64_t max_elements, refine_paths;
  unsigned max_level;
  std::uint32_t replicates;
  double epsilon;
  std::uint64_t delta_n;
  std::uint32_t window;
  double target_error, weight_window;
  bool analytic;
  std::optional<sc::Color> analytic_reflectance, analytic_emission;
  unsigned threads;
};

PySolution solve(const PyScene& ps, const SolveArgs& a) {
  sv::SolverSettings settings;
  settings.sequence = a.sequence;
  settings.seed = a.seed;
  settings.termination = sv::parse_termination(a.termination);
  settings.layout = sv::parse_layout(a.layout);
  settings.replicates = a.replicates;
  settings.analytic = a.analytic;
  if (a.bounces) settings.bounces = *a.bounces;
  if (a.analytic_reflectance) settings.analytic_reflectance = *a.analytic_reflectance;
  if (a.analytic_emission) settings.analytic_emission = *a.analytic_emission;
  sv::SolveOptions o;
  o.paths = a.paths;
  o.threads = threads_or_all(a.threads);
  o.weight_window = a.weight_window;
  o.refine = sv::parse_refine(a.refine.value_or(a.replicates > 1 ? "none" : "auto"));
  o.refine.tolerance = a.refine_tolerance;
  o.refine.max_elements = a.max_elements;
  o.refine.pilot_paths = a.refine_paths;
  o.refine.max_level = static_cast<std::uint8_t>(a.max_level);
  o.epsilon = a.epsilon;
  o.delta_n = a.delta_n;
  o.window = a.window;
  o.target_error = a.target_error;
  // The analytic test (the paper's): every diffuse material rho and L0, on a copy.
  const sc::Scene* scene = ps.scene.get();
  const sc::RayCaster* caster = nullptr;
  std::optional<sc::Scene> analytic;
  std::optional<sc::RayCaster> analytic_caster;
  if (a.analytic) {
    o.fingerprint = ps.scene->fingerprint();
    analytic.emplace(*ps.scene);
    sc::make_analytic(*analytic, settings.analytic_reflectance, settings.analytic_emission);
    scene = &*analytic;
    analytic_caster.emplace(*scene);
    caster = &*analytic_caster;
  } else {
    caster = &ps.cast();
  }
  PySolution out;
  sv::Solver solver(*scene, *caster, settings, o);
  {
    py::gil_scoped_release unlocked;
    out.solution = solver.run();
  }
  out.figures = figures(solver, out.solution, *scene);
  return out;
}

Array element_triangles(const sv::Solution& s) {
  const std::vector<sv::Element> elements = sv::elements_of(s);
  Array a(static_cast<py::ssize_t>(elements.size()));
  auto m = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < elements.size(); ++i) m(static_cast<py::ssize_t>(i)) = elements[i].triangle;
  return a;
}

Array radiance(const sv::Solution& s) {
  std::vector<sc::Color> L(s.emitted.size());
  for (std::size_t i = 0; i < L.size(); ++i) L[i] = s.emitted[i] + s.reflected[i];
  return colours(L);
}

Array illuminance(const sv::Solution& s) {
  const std::vector<sc::Color> E = sv::irradiance(s);
  Array a(static_cast<py::ssize_t>(E.size()));
  auto m = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < E.size(); ++i) m(static_cast<py::ssize_t>(i)) = sc::illuminance_lux(E[i]);
  return a;
}

py::dict errors(const PySolution& s, const PySolution* reference) {
  const sv::SolutionErrors e = sv::solution_errors(s.solution, reference ? &reference->solution : nullptr);
  py::dict d;
  d["triangles"] = e.triangles;
  d["delta_sigma"] = e.delta_sigma;
  d["delta_sigma_w"] = e.delta_sigma_w;
  d["rmse_area"] = e.rmse_area;
  d["max_error"] = e.max_error;
  d["max_triangle"] = e.max_triangle;
  return d;
}

// --- images ----------------------------------------------------------------------------

const sc::Camera& camera_of(const sc::Scene& scene, const py::object& camera) {
  if (scene.cameras.empty()) throw py::value_error(scene.source + " has no camera");
  if (camera.is_none()) return scene.cameras.front();
  if (py::isinstance<py::int_>(camera)) {
    const auto i = camera.cast<long long>();
    if (i < 0 || static_cast<std::size_t>(i) >= scene.cameras.size())
      throw py::index_error("camera " + std::to_string(i) + " of " + std::to_string(scene.cameras.size()));
    return scene.cameras[static_cast<std::size_t>(i)];
  }
  const auto name = camera.cast<std::string>();
  std::string names;
  for (const auto& c : scene.cameras) {
    if (c.name == name) return c;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  throw py::value_error("no camera '" + name + "' in " + scene.source + " (cameras: " + names + ")");
}

py::array_t<float> pixels(const sv::RenderedImage& r) {
  py::array_t<float> a({static_cast<py::ssize_t>(r.height), static_cast<py::ssize_t>(r.width), py::ssize_t{3}});
  std::copy(r.rgb.begin(), r.rgb.end(), a.mutable_data());
  return a;
}

struct RenderArgs {
  std::uint32_t width, height, spp, gather, max_spp;
  double pixel_error;
  std::uint32_t light_samples;
  std::string light_choice, pixel_samples, quantity;
  bool neighbours, smooth;
  double crease_angle;
  sc::Color background;
  std::uint64_t seed;
  unsigned threads;
};

py::tuple render(const PyScene& ps, const PySolution& s, const py::object& camera, const RenderArgs& a) {
  sv::check_matches(s.solution, *ps.scene, "the solution");
  sv::RenderOptions o;
  o.width = a.width;
  o.height = a.height;
  o.spp = a.spp;
  o.gather = a.gather;
  o.max_spp = a.max_spp;
  o.pixel_error = a.pixel_error;
  o.light_samples = a.light_samples;
  const auto choice = sv::parse_light_choice(a.light_choice);
  if (!choice) throw py::value_error("light_choice '" + a.light_choice + "' is not one of qmcrad-render's");
  o.light_choice = *choice;
  const auto samples = sv::parse_pixel_samples(a.pixel_samples);
  if (!samples) throw py::value_error("pixel_samples '" + a.pixel_samples + "' is not owen-sobol or halton");
  o.pixel_samples = *samples;
  if (a.quantity != "radiance" && a.quantity != "illuminance")
    throw py::value_error("quantity '" + a.quantity + "' is not radiance or illuminance");
  o.irradiance = a.quantity == "illuminance";
  o.neighbours = a.neighbours;
  o.smooth = a.smooth;
  o.crease_angle = a.crease_angle;
  o.background = a.background;
  o.seed = a.seed;
  o.threads = threads_or_all(a.threads);
  const sc::Camera& cam = camera_of(*ps.scene, camera);
  const sc::RayCaster& caster = ps.cast();
  sv::RenderedImage r;
  {
    py::gil_scoped_release unlocked;
    r = sv::render(*ps.scene, caster, s.solution, cam, o);
  }
  py::dict stats;
  stats["eye_rays"] = r.stats.eye_rays;
  stats["shadow_rays"] = r.stats.shadow_rays;
  stats["gather_rays"] = r.stats.gather_rays;
  stats["samples"] = r.stats.samples;
  stats["max_spp"] = r.stats.max_spp;
  stats["rounds"] = r.stats.rounds;
  stats["light_choice"] = std::string(sv::light_choice_name(r.stats.light_choice));
  stats["estimated_error"] = r.stats.estimated_error;
  stats["seconds"] = r.stats.seconds;
  return py::make_tuple(pixels(r), stats);
}

void write_image(const py::array_t<float, py::array::c_style | py::array::forcecast>& rgb, const std::string& path,
                 double exposure, bool half) {
  if (rgb.ndim() != 3 || rgb.shape(2) != 3) throw py::value_error("the image must be an array of shape (height, width, 3)");
  const auto h = static_cast<std::uint32_t>(rgb.shape(0)), w = static_cast<std::uint32_t>(rgb.shape(1));
  im::Image image(w, h);
  const float* p = rgb.data();
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x, p += 3) image.at(x, y) = {p[0], p[1], p[2]};
  im::WriteOptions o;
  o.exposure = exposure;
  o.half = half;
  im::write_image(image, path, o);
}

py::array_t<float> read_image(const std::string& path) {
  const im::Image image = im::read_image(path);
  py::array_t<float> a({static_cast<py::ssize_t>(image.height()), static_cast<py::ssize_t>(image.width()), py::ssize_t{3}});
  float* p = a.mutable_data();
  for (std::uint32_t y = 0; y < image.height(); ++y)
    for (std::uint32_t x = 0; x < image.width(); ++x, p += 3) {
      const auto& c = image.at(x, y);
      p[0] = c.r, p[1] = c.g, p[2] = c.b;
    }
  return a;
}

}  // namespace

PYBIND11_MODULE(_qmcrad, m) {
  m.doc() = "qmcrad: quasi-Monte Carlo radiosity (the C++ libraries; see the package qmcrad)";
  m.attr("__version__") = qmcrad::kVersion;

  // The libraries' errors keep their messages (the tools print the same after "error: ").
  static py::exception<sc::SceneError> scene_error(m, "SceneError", PyExc_RuntimeError);
  static py::exception<sv::SolutionError> solution_error(m, "SolutionError", PyExc_RuntimeError);
  static py::exception<sc::WriteError> write_error(m, "WriteError", PyExc_OSError);
  static py::exception<im::ImageError> image_error(m, "ImageError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sc::SceneError& e) {
      scene_error(e.what());
    } catch (const sv::SolutionError& e) {
      solution_error(e.what());
    } catch (const sc::WriteError& e) {
      write_error(e.what());
    } catch (const im::ImageError& e) {
      image_error(e.what());
    }
  });
  // QmcError, SettingError and the rest of std::invalid_argument: ValueError (pybind11's own).

  m.def("sequence", &sequence, py::arg("name"), py::arg("count"), py::arg("dims"), py::arg("start") = 0, py::arg("seed") = 0,
        py::arg("points") = 0, py::arg("padding") = "none");
  m.def("sequences", &sequences);
  m.def("discrepancy", &discrepancy, py::arg("points"), py::arg("kind") = "l2star");
  m.def("replicate_seed", &sv::replicate_seed, py::arg("name"), py::arg("seed"), py::arg("replicate"), py::arg("replicates"),
        py::arg("points"), py::arg("dims"));
  m.def("walk_dimensions", &sv::walk_dimensions, py::arg("bounces"), py::arg("discrete") = false);

  py::class_<PyScene>(m, "Scene")
      .def_property_readonly("source", [](const PyScene& s) { return s.scene->source; })
      .def_property_readonly("warnings", [](const PyScene& s) { return s.warnings; })
      .def_property_readonly("fingerprint", [](const PyScene& s) { return s.scene->fingerprint(); })
      .def_property_readonly("triangle_count", [](const PyScene& s) { return s.scene->triangle_count(); })
      .def_property_readonly("vertices",
                             [](const PyScene& s) {
                               return table(s.scene->vertices, 3,
                                            [](const sc::Vec3& v, double* o) { o[0] = v.x, o[1] = v.y, o[2] = v.z; });
                             })
      .def_property_readonly("triangles",
                             [](const PyScene& s) {
                               py::array_t<std::uint32_t> a({s.scene->triangle_count(), std::size_t{3}});
                               for (std::size_t t = 0; t < s.scene->triangle_count(); ++t)
                                 std::copy_n(s.scene->triangles[t].data(), 3, a.mutable_data() + 3 * t);
                               return a;
                             })
      .def_property_readonly("triangle_material",
                             [](const PyScene& s) { return py::array(py::cast(s.scene->triangle_material)); })
      .def_property_readonly("area", [](const PyScene& s) { return py::array(py::cast(s.scene->area)); })
      .def_property_readonly("normals",
                             [](const PyScene& s) {
                               return table(s.scene->normal, 3,
                                            [](const sc::Vec3& v, double* o) { o[0] = v.x, o[1] = v.y, o[2] = v.z; });
                             })
      .def_property_readonly("materials", [](const PyScene& s) { return materials(*s.scene); })
      .def_property_readonly("emissive_triangles", [](const PyScene& s) { return py::array(py::cast(s.scene->lights)); })
      .def_property_readonly("light_sources", [](const PyScene& s) { return light_sources(*s.scene); })
      .def_property_readonly("lights", [](const PyScene& s) { return light_summary(*s.scene); })
      .def_property_readonly("cameras", [](const PyScene& s) { return cameras(*s.scene); })
      .def_property_readonly("total_power", [](const PyScene& s) { return rgb(s.scene->total_power); })
      .def("__repr__", [](const PyScene& s) {
        return "<qmcrad.Scene " + s.scene->source + ": " + std::to_string(s.scene->triangle_count()) + " triangles>";
      });
  m.def("load_scene", &load_scene, py::arg("path"));

  py::class_<PySolution>(m, "Solution")
      .def_property_readonly("figures", [](const PySolution& s) { return s.figures; })
      .def_property_readonly("element_count", [](const PySolution& s) { return s.solution.area.size(); })
      .def_property_readonly("triangle", [](const PySolution& s) { return element_triangles(s.solution); })
      .def_property_readonly("area", [](const PySolution& s) { return py::array(py::cast(s.solution.area)); })
      .def_property_readonly("emitted", [](const PySolution& s) { return colours(s.solution.emitted); })
      .def_property_readonly("reflected", [](const PySolution& s) { return colours(s.solution.reflected); })
      .def_property_readonly("reflected_back", [](const PySolution& s) { return colours(s.solution.reflected_back); })
      .def_property_readonly("radiance", [](const PySolution& s) { return radiance(s.solution); })
      .def_property_readonly("irradiance", [](const PySolution& s) { return colours(sv::irradiance(s.solution)); })
      .def_property_readonly("illuminance", [](const PySolution& s) { return illuminance(s.solution); })
      .def_property_readonly("paths", [](const PySolution& s) { return s.solution.tallies.paths; })
      .def_property_readonly("seconds", [](const PySolution& s) { return s.solution.seconds; })
      .def_property_readonly("fingerprint", [](const PySolution& s) { return s.solution.fingerprint; })
      .def_property_readonly("total_power", [](const PySolution& s) { return rgb(s.solution.total_power); })
      .def("photometry", [](const PySolution& s, const PyScene& scene) { return photometry_figures(s.solution, *scene.scene); })
      .def("errors", &errors, py::arg("reference") = nullptr)
      .def("save", [](const PySolution& s, const std::string& path) { sv::write_solution(s.solution, path); })
      .def("__repr__", [](const PySolution& s) {
        return "<qmcrad.Solution: " + std::to_string(s.solution.area.size()) + " elements, " +
               std::to_string(s.solution.tallies.paths) + " paths>";
      });
  m.def(
      "read_solution",
      [](const std::string& path) {
        return PySolution{sv::read_solution(path), {}};
      },
      py::arg("path"));

  const SolveArgs sd{100000,
                     "sobol",
                     0,
                     std::nullopt,
                     "roulette",
                     "path",
                     std::nullopt,
                     sv::RefineOptions{}.tolerance,
                     0,
                     0,
                     sv::RefineOptions{}.max_level,
                     1,
                     0,
                     1000,
                     2,
                     0,
                     sv::WalkOptions{}.weight_window,
                     false,
                     std::nullopt,
                     std::nullopt,
                     0};
  m.def(
      "solve",
      [](const PyScene& scene, std::uint64_t paths, const std::string& sequence, std::uint64_t seed,
         std::optional<std::uint32_t> bounces, const std::string& termination, const std::string& layout,
         std::optional<std::string> refine, double refine_tolerance, std::uint64_t max_elements, std::uint64_t refine_paths,
         unsigned max_level, std::uint32_t replicates, double epsilon, std::uint64_t delta_n, std::uint32_t window,
         double target_error, double weight_window, bool analytic, std::optional<std::array<double, 3>> analytic_reflectance,
         std::optional<std::array<double, 3>> analytic_emission, unsigned threads) {
        auto colour = [](const std::optional<std::array<double, 3>>& c) {
          return c ? std::optional<sc::Color>(sc::Color{(*c)[0], (*c)[1], (*c)[2]}) : std::nullopt;
        };
        return solve(scene, SolveArgs{paths,
                                      sequence,
                                      seed,
                                      bounces,
                                      termination,
                                      layout,
                                      std::move(refine),
                                      refine_tolerance,
                                      max_elements,
                                      refine_paths,
                                      max_level,
                                      replicates,
                                      epsilon,
                                      delta_n,
                                      window,
                                      target_error,
                                      weight_window,
                                      analytic,
                                      colour(analytic_reflectance),
                                      colour(analytic_emission),
                                      threads});
      },
      py::arg("scene"), py::kw_only(), py::arg("paths") = sd.paths, py::arg("sequence") = sd.sequence, py::arg("seed") = sd.seed,
      py::arg("bounces") = py::none(), py::arg("termination") = sd.termination, py::arg("layout") = sd.layout,
      py::arg("refine") = py::none(), py::arg("refine_tolerance") = sd.refine_tolerance,
      py::arg("max_elements") = sd.max_elements, py::arg("refine_paths") = sd.refine_paths, py::arg("max_level") = sd.max_level,
      py::arg("replicates") = sd.replicates, py::arg("epsilon") = sd.epsilon, py::arg("delta_n") = sd.delta_n,
      py::arg("window") = sd.window, py::arg("target_error") = sd.target_error, py::arg("weight_window") = sd.weight_window,
      py::arg("analytic") = sd.analytic, py::arg("analytic_reflectance") = py::none(), py::arg("analytic_emission") = py::none(),
      py::arg("threads") = sd.threads);

  const sv::RenderOptions rd;
  m.def(
      "render",
      [](const PyScene& scene, const PySolution& solution, const py::object& camera, std::uint32_t width, std::uint32_t height,
         std::uint32_t spp, std::uint32_t gather, std::uint32_t max_spp, double pixel_error, std::uint32_t light_samples,
         const std::string& light_choice, const std::string& pixel_samples, const std::string& quantity, bool neighbours,
         bool smooth, double crease_angle, std::array<double, 3> background, std::uint64_t seed, unsigned threads) {
        return render(
            scene, solution, camera,
            RenderArgs{width, height, spp, gather, max_spp, pixel_error, light_samples, light_choice, pixel_samples, quantity,
                       neighbours, smooth, crease_angle, sc::Color{background[0], background[1], background[2]}, seed, threads});
      },
      py::arg("scene"), py::arg("solution"), py::arg("camera") = py::none(), py::kw_only(), py::arg("width") = rd.width,
      py::arg("height") = rd.height, py::arg("spp") = rd.spp, py::arg("gather") = rd.gather, py::arg("max_spp") = rd.max_spp,
      py::arg("pixel_error") = rd.pixel_error, py::arg("light_samples") = rd.light_samples, py::arg("light_choice") = "auto",
      py::arg("pixel_samples") = "owen-sobol", py::arg("quantity") = "radiance", py::arg("neighbours") = rd.neighbours,
      py::arg("smooth") = rd.smooth, py::arg("crease_angle") = rd.crease_angle,
      py::arg("background") = std::array<double, 3>{0, 0, 0}, py::arg("seed") = rd.seed, py::arg("threads") = 0);

  m.def("write_image", &write_image, py::arg("image"), py::arg("path"), py::kw_only(), py::arg("exposure") = 0.0,
        py::arg("half") = true);
  m.def("read_image", &read_image, py::arg("path"));
}
