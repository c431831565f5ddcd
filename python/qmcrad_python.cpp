// qmcrad's Python module (pybind11): the libraries as qmcrad-seq, qmcrad-preprocess and
// qmcrad-render use them, with numpy arrays in and out (python/qmcrad/__init__.py documents
// it for Python). The same calls as the tools with the same settings give the same numbers:
// the tests compare them bit for bit (tests/python/test_qmcrad.py).

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "qmcrad/image/image.hpp"
#include "qmcrad/image/io.hpp"
#include "qmcrad/qmc/discrepancy.hpp"
#include "qmcrad/qmc/error.hpp"
#include "qmcrad/qmc/sequence.hpp"
#include "qmcrad/scene/error.hpp"
#include "qmcrad/scene/files.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/photometric.hpp"
#include "qmcrad/scene/photometry.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/solver/catalogue.hpp"
#include "qmcrad/solver/cluster.hpp"
#include "qmcrad/solver/metrics.hpp"
#include "qmcrad/solver/photometry.hpp"
#include "qmcrad/solver/quality.hpp"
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
  std::optional<sc::LoadedScene> loaded;
  {
    py::gil_scoped_release unlocked;
    loaded = sc::load_scene(path);
  }
  PyScene s{std::make_shared<const sc::Scene>(std::move(loaded->scene)), {}, {}};
  for (const auto& w : loaded->warnings) s.warnings.push_back(w.str());
  return s;
}

py::list materials(const sc::Scene& s) {
  py::list out;
  for (const sc::Material& m : s.materials()) {
    py::dict d;
    d["name"] = m.name;
    d["reflectance"] = rgb(m.reflectance);
    d["emission"] = rgb(m.emission);
    d["mirror"] = m.is_mirror();
    d["kind"] = std::string(sc::material_kind_name(m.kind));
    d["textured"] = m.textured();
    d["cut_out"] = m.mask;
    out.append(d);
  }
  return out;
}

py::list light_sources(const sc::Scene& s) {
  py::list out;
  for (const sc::Light& l : s.light_sources()) {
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
  for (const sc::Camera& c : s.cameras()) {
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

// JSON text of the library's (qmcrad-preprocess --json's figures) as Python objects.
py::object from_json(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

// --- solutions -------------------------------------------------------------------------

struct PySolution {
  sv::Solution solution;
  py::dict figures;  ///< qmcrad-preprocess --json's figures of the run (empty when read from a file)
};

// qmcrad-preprocess --json's figures of the run (the library's, under the same keys).
py::dict figures(const sv::Solver& solver, const sv::Solution& s, const sc::Scene& scene) {
  return from_json(sv::run_figures_json(solver, s, scene));
}

sc::Color colour(const std::array<double, 3>& c) { return {c[0], c[1], c[2]}; }

// The particle pass as qmcrad-preprocess runs it; analytic: the paper's test (every
// diffuse material rho and L0) on a copy of the scene, with its own ray caster.
PySolution solve(const PyScene& ps, const sv::SolverSettings& settings, sv::SolveOptions o) {
  const sc::Scene* scene = ps.scene.get();
  const sc::RayCaster* caster = nullptr;
  std::optional<sc::Scene> analytic;
  std::optional<sc::RayCaster> analytic_caster;
  if (settings.analytic) {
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
  if (scene.cameras().empty()) throw py::value_error(scene.source() + " has no camera");
  if (camera.is_none()) return scene.cameras().front();
  if (py::isinstance<py::int_>(camera)) {
    const auto i = camera.cast<long long>();
    if (i < 0 || static_cast<std::size_t>(i) >= scene.cameras().size())
      throw py::index_error("camera " + std::to_string(i) + " of " + std::to_string(scene.cameras().size()));
    return scene.cameras()[static_cast<std::size_t>(i)];
  }
  const auto name = camera.cast<std::string>();
  std::string names;
  for (const auto& c : scene.cameras()) {
    if (c.name == name) return c;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  throw py::value_error("no camera '" + name + "' in " + scene.source() + " (cameras: " + names + ")");
}

py::array_t<float> pixels(const sv::RenderedImage& r) {
  py::array_t<float> a({static_cast<py::ssize_t>(r.height), static_cast<py::ssize_t>(r.width), py::ssize_t{3}});
  std::copy(r.rgb.begin(), r.rgb.end(), a.mutable_data());
  return a;
}

// qmcrad-render's names for the light choice, the pixel samples and the quantity.
void parse_render_names(sv::RenderOptions& o, const std::string& light_choice, const std::string& pixel_samples,
                        const std::string& quantity) {
  o.light_choice = sv::parse_light_choice(light_choice);  // ValueError naming the known ones
  o.pixel_samples = sv::parse_pixel_samples(pixel_samples);
  if (quantity != "radiance" && quantity != "illuminance")
    throw py::value_error("quantity '" + quantity + "' is not radiance or illuminance");
  o.irradiance = quantity == "illuminance";
}

// A catalogue's choices as {name: description}, in its order (the tools' lists and help).
template <class Info>
py::dict choices(std::span<const Info> catalogue) {
  py::dict out;
  for (const Info& i : catalogue) out[py::str(std::string(i.name))] = std::string(i.description);
  return out;
}

py::tuple render(const PyScene& ps, const PySolution& s, const py::object& camera, const sv::RenderOptions& o) {
  sv::check_matches(s.solution, *ps.scene, "the solution");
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

using Rgb = py::array_t<float, py::array::c_style | py::array::forcecast>;

im::Image image_of(const Rgb& rgb) {
  if (rgb.ndim() != 3 || rgb.shape(2) != 3) throw py::value_error("the image must be an array of shape (height, width, 3)");
  return im::Image(static_cast<std::uint32_t>(rgb.shape(1)), static_cast<std::uint32_t>(rgb.shape(0)),
                   std::span<const float>(rgb.data(), static_cast<std::size_t>(rgb.size())));
}

// As qmcrad-render writes: a display-referred file metered (exposure relative to the
// meter) unless absolute; EXR and HDR as they are.
void write_image(const Rgb& rgb, const std::string& path, double exposure, bool absolute, bool half) {
  const im::Image image = image_of(rgb);
  im::WriteOptions o;
  o.exposure = exposure + (!absolute && im::is_display_referred(path) ? im::metered_exposure(image) : 0.0);
  o.half = half;
  im::write_image(image, path, o);
}

py::array_t<float> read_image(const std::string& path) {
  const im::Image image = im::read_image(path);
  py::array_t<float> a({static_cast<py::ssize_t>(image.height()), static_cast<py::ssize_t>(image.width()), py::ssize_t{3}});
  std::copy_n(image.data(), std::size_t{image.width()} * image.height() * 3, a.mutable_data());
  return a;
}

// A photometric file as read_photometric reads it: its table (the polar angles about its
// own axis, photometric.hpp) and its figures.
py::dict read_photometric(const std::string& path) {
  const sc::PhotometricTable t = sc::read_photometric(path);
  py::dict d;
  d["source"] = t.source;
  d["format"] = t.format;
  d["type"] = t.system == sc::PhotometricTable::System::C ? "C" : t.system == sc::PhotometricTable::System::B ? "B" : "A";
  d["symmetry"] = t.symmetry;
  d["flux_lm"] = t.flux;
  d["rated_lumens"] = t.rated_lumens;
  d["lamp_set_lumens"] = t.lamp_set_lumens;
  d["lor"] = t.rated_lumens > 0 ? py::cast(t.flux / t.rated_lumens) : py::none();
  d["peak_cd"] = t.candela.empty() ? 0.0 : *std::max_element(t.candela.begin(), t.candela.end());
  d["c"] = py::array(py::cast(t.c));
  d["gamma"] = py::array(py::cast(t.gamma));
  Array candela({t.c.size(), t.gamma.size()});
  std::copy(t.candela.begin(), t.candela.end(), candela.mutable_data());
  d["candela"] = candela;
  d["tilt_angles"] = t.tilt_angles;
  d["tilt_factors"] = t.tilt_factors;
  return d;
}

}  // namespace

PYBIND11_MODULE(_qmcrad, m) {
  m.doc() = "qmcrad: quasi-Monte Carlo radiosity (the C++ libraries; see the package qmcrad)";
  m.attr("__version__") = qmcrad::kVersion;
  // The choices of solve() and render(), as the tools list them.
  py::dict all;
  all["termination"] = choices(sv::termination_catalogue());
  all["layout"] = choices(sv::layout_catalogue());
  all["light_choice"] = choices(sv::light_choice_catalogue());
  all["pixel_samples"] = choices(sv::pixel_samples_catalogue());
  all["quality"] = choices(sv::quality_catalogue());
  m.attr("CHOICES") = all;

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
      .def_property_readonly("source", [](const PyScene& s) { return s.scene->source(); })
      .def_property_readonly("warnings", [](const PyScene& s) { return s.warnings; })
      .def_property_readonly("fingerprint", [](const PyScene& s) { return s.scene->fingerprint(); })
      .def_property_readonly("triangle_count", [](const PyScene& s) { return s.scene->triangle_count(); })
      .def_property_readonly("vertices",
                             [](const PyScene& s) {
                               return table(s.scene->vertices(), 3,
                                            [](const sc::Vec3& v, double* o) { o[0] = v.x, o[1] = v.y, o[2] = v.z; });
                             })
      .def_property_readonly("triangles",
                             [](const PyScene& s) {
                               py::array_t<std::uint32_t> a({s.scene->triangle_count(), std::size_t{3}});
                               for (std::size_t t = 0; t < s.scene->triangle_count(); ++t)
                                 std::copy_n(s.scene->triangles()[t].data(), 3, a.mutable_data() + 3 * t);
                               return a;
                             })
      .def_property_readonly("triangle_material",
                             [](const PyScene& s) { return py::array(py::cast(s.scene->triangle_material())); })
      .def_property_readonly("area", [](const PyScene& s) { return py::array(py::cast(s.scene->area())); })
      .def_property_readonly("normals",
                             [](const PyScene& s) {
                               return table(s.scene->normal(), 3,
                                            [](const sc::Vec3& v, double* o) { o[0] = v.x, o[1] = v.y, o[2] = v.z; });
                             })
      .def_property_readonly("materials", [](const PyScene& s) { return materials(*s.scene); })
      .def_property_readonly("emissive_triangles", [](const PyScene& s) { return py::array(py::cast(s.scene->lights())); })
      .def_property_readonly("light_sources", [](const PyScene& s) { return light_sources(*s.scene); })
      .def_property_readonly("lights", [](const PyScene& s) { return from_json(sv::lights_json(*s.scene)); })
      .def_property_readonly("cameras", [](const PyScene& s) { return cameras(*s.scene); })
      .def_property_readonly("total_power", [](const PyScene& s) { return rgb(s.scene->total_power()); })
      .def("__repr__", [](const PyScene& s) {
        return "<qmcrad.Scene " + s.scene->source() + ": " + std::to_string(s.scene->triangle_count()) + " triangles>";
      });
  m.def("load_scene", &load_scene, py::arg("path"));
  m.def("read_photometric", &read_photometric, py::arg("path"));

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
      .def("photometry",
           [](const PySolution& s, const PyScene& scene) {
             return from_json(sv::photometry_json(sv::photometry(s.solution, *scene.scene)));
           })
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

  // The defaults are the library's (qmcrad-preprocess's and qmcrad-render's).
  const sv::SolverSettings ss;
  const sv::SolveOptions so;
  m.def(
      "solve",
      [](const PyScene& scene, std::optional<std::uint64_t> paths, std::optional<std::string> quality,
         const std::string& sequence, std::uint64_t seed, std::optional<std::uint32_t> bounces, const std::string& termination,
         const std::string& layout, std::optional<std::string> refine, double refine_tolerance, std::uint64_t max_elements,
         std::uint64_t refine_paths, unsigned max_level, std::uint32_t replicates, double epsilon, std::uint64_t delta_n,
         std::uint32_t window, double target_error, double weight_window, bool analytic,
         std::optional<std::array<double, 3>> analytic_reflectance, std::optional<std::array<double, 3>> analytic_emission,
         std::optional<unsigned> cluster, unsigned threads) {
        sv::SolverSettings settings;
        // None: qmcrad-preprocess's default (16 hits, none in the analytic setting); 0: none.
        if (cluster && *cluster > 255) throw py::value_error("cluster: the hits a cluster holds, 0 (none) to 255");
        settings.cluster_hits = static_cast<std::uint8_t>(cluster.value_or(analytic ? 0u : sv::kDefaultClusterHits));
        settings.sequence = sequence;
        settings.seed = seed;
        if (bounces) settings.bounces = *bounces;
        settings.termination = sv::parse_termination(termination);
        settings.layout = sv::parse_layout(layout);
        settings.replicates = replicates;
        settings.analytic = analytic;
        if (analytic_reflectance) settings.analytic_reflectance = colour(*analytic_reflectance);
        if (analytic_emission) settings.analytic_emission = colour(*analytic_emission);
        sv::SolveOptions o;
        // The quality's paths unless given (it sets the paths: not with epsilon or
        // replicates, as qmcrad-preprocess --quality), else the library's.
        if (quality && (epsilon > 0 || replicates > 1))
          throw py::value_error("quality sets the paths: not with epsilon or replicates (give paths instead)");
        if (paths)
          o.paths = *paths;
        else if (quality)
          o.paths = sv::quality_level(*quality).paths;
        o.weight_window = weight_window;
        // None: qmcrad-preprocess's default, auto (none with replicates, which need the triangles).
        o.refine = sv::parse_refine(refine.value_or(replicates > 1 ? "none" : "auto"));
        o.refine.tolerance = refine_tolerance;
        o.refine.max_elements = max_elements;
        o.refine.pilot_paths = refine_paths;
        o.refine.max_level = static_cast<std::uint8_t>(max_level);
        o.epsilon = epsilon;
        o.delta_n = delta_n;
        o.window = window;
        o.target_error = target_error;
        o.threads = threads_or_all(threads);
        return solve(scene, settings, o);
      },
      py::arg("scene"), py::kw_only(), py::arg("paths") = py::none(), py::arg("quality") = py::none(),
      py::arg("sequence") = ss.sequence, py::arg("seed") = ss.seed, py::arg("bounces") = py::none(),
      py::arg("termination") = std::string(sv::termination_name(ss.termination)),
      py::arg("layout") = std::string(sv::layout_name(ss.layout)), py::arg("refine") = py::none(),
      py::arg("refine_tolerance") = so.refine.tolerance, py::arg("max_elements") = so.refine.max_elements,
      py::arg("refine_paths") = so.refine.pilot_paths, py::arg("max_level") = unsigned{so.refine.max_level},
      py::arg("replicates") = ss.replicates, py::arg("epsilon") = so.epsilon, py::arg("delta_n") = so.delta_n,
      py::arg("window") = so.window, py::arg("target_error") = so.target_error, py::arg("weight_window") = so.weight_window,
      py::arg("analytic") = ss.analytic, py::arg("analytic_reflectance") = py::none(), py::arg("analytic_emission") = py::none(),
      py::arg("cluster") = py::none(), py::arg("threads") = 0u);

  const sv::RenderOptions rd;
  m.def(
      "render",
      [](const PyScene& scene, const PySolution& solution, const py::object& camera, std::uint32_t width, std::uint32_t height,
         std::optional<std::string> quality, std::optional<std::uint32_t> spp, std::optional<std::uint32_t> gather,
         std::optional<std::uint32_t> max_spp, std::optional<double> pixel_error, std::optional<std::uint32_t> light_samples,
         std::optional<std::uint32_t> portal_samples, std::optional<std::uint32_t> sky_samples, const std::string& light_choice,
         const std::string& pixel_samples, const std::string& quantity, bool neighbours, bool smooth, double crease_angle,
         std::array<double, 3> background, std::uint64_t seed, unsigned threads) {
        sv::RenderOptions o;
        o.width = width;
        o.height = height;
        // A setting given wins; else the quality's, as qmcrad-render --quality; else the library's.
        if (quality) {
          const sv::QualityLevel& q = sv::quality_level(*quality);
          o.spp = spp.value_or(q.spp);
          o.max_spp = q.max_spp > o.spp ? q.max_spp : 0;
          o.gather = q.gather;
          o.pixel_error = q.pixel_error;
          o.light_samples = q.light_samples;
        }
        o.spp = spp.value_or(o.spp);
        o.gather = gather.value_or(o.gather);
        o.max_spp = max_spp.value_or(o.max_spp);
        o.pixel_error = pixel_error.value_or(o.pixel_error);
        o.light_samples = light_samples.value_or(o.light_samples);
        o.portal_samples = portal_samples.value_or(0);
        o.sky_samples = sky_samples.value_or(0);
        parse_render_names(o, light_choice, pixel_samples, quantity);
        o.neighbours = neighbours;
        o.smooth = smooth;
        o.crease_angle = crease_angle;
        o.background = colour(background);
        o.seed = seed;
        o.threads = threads_or_all(threads);
        return render(scene, solution, camera, o);
      },
      py::arg("scene"), py::arg("solution"), py::arg("camera") = py::none(), py::kw_only(), py::arg("width") = rd.width,
      py::arg("height") = rd.height, py::arg("quality") = py::none(), py::arg("spp") = py::none(), py::arg("gather") = py::none(),
      py::arg("max_spp") = py::none(), py::arg("pixel_error") = py::none(), py::arg("light_samples") = py::none(),
      py::arg("portal_samples") = py::none(), py::arg("sky_samples") = py::none(),
      py::arg("light_choice") = sv::light_choice_name(rd.light_choice),
      py::arg("pixel_samples") = sv::pixel_samples_name(rd.pixel_samples), py::arg("quantity") = "radiance",
      py::arg("neighbours") = rd.neighbours, py::arg("smooth") = rd.smooth, py::arg("crease_angle") = rd.crease_angle,
      py::arg("background") = std::array<double, 3>{0, 0, 0}, py::arg("seed") = rd.seed, py::arg("threads") = 0u);

  m.def("write_image", &write_image, py::arg("image"), py::arg("path"), py::kw_only(), py::arg("exposure") = 0.0,
        py::arg("absolute") = false, py::arg("half") = true);
  m.def(
      "metered_exposure", [](const Rgb& rgb) { return im::metered_exposure(image_of(rgb)); }, py::arg("image"));
  m.def("read_image", &read_image, py::arg("path"));
}
