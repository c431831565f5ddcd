#pragma once
// qmcrad-study's shared parts: options, the scenes and sequences it runs, statistics over
// replicates, and its outputs (CSV, Markdown, gnuplot plots).

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "qmcrad/image/image.hpp"
#include "qmcrad/qmc/sequence.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/solver/metrics.hpp"
#include "qmcrad/solver/particle.hpp"
#include "qmcrad/solver/solution.hpp"

#include "common/cli.hpp"

namespace qmcrad::study {

using apps::BadCommandLine;

struct Options {
  std::string mode, output;
  std::vector<std::string> scenes, sequences, terminations;
  std::vector<std::uint64_t> paths;
  std::vector<std::string> bounces;  ///< numbers or "auto"
  std::uint32_t replicates = 5;
  unsigned threads = 0;
  std::uint64_t seed = 0;
  // termination
  std::vector<double> epsilons;
  std::uint64_t delta_n = 1000, max_paths = 2000000;
  std::uint32_t window = 2;
  std::vector<std::string> analytic_scenes;  ///< labels run in the analytic setting (the paper's cube)
  // render
  std::vector<std::uint32_t> spp, gather;
  std::uint32_t width = 128, height = 0, reference_spp = 256, reference_gather = 64;
  std::uint64_t reference_paths = 10000000;
  // refine
  std::vector<std::string> refines;
  std::uint32_t reference_level = 5;
  std::string command_line;  ///< as given, for the reports
};

/// "cube" for data/scenes/cube/scene.toml, the file's stem for a mesh file.
std::string scene_label(const std::string& path);

/// A scene ready to trace: loaded, with its ray caster and particle pass.
struct Prepared {
  explicit Prepared(scene::Scene s) : scene(std::move(s)) {}
  std::string path, label;
  scene::Scene scene;
  std::unique_ptr<scene::RayCaster> caster;
  std::unique_ptr<solver::ParticlePass> pass;  ///< of scene and caster
  bool analytic = false;
  std::uint64_t fingerprint = 0;  ///< of the scene as traced (hashing it is O(K): once)
};
enum class Setting {
  Realistic,          ///< the scene's materials
  Analytic,           ///< every diffuse material rho = L0 = 1/2 (the paper's test)
  AnalyticIfNoLight,  ///< the scene's materials, or the analytic ones if nothing emits (the paper's cube)
};
/// Loads path in a setting.
std::unique_ptr<Prepared> prepare(const std::string& path, Setting setting);

/// The pixel-wise mean of two images of one size (two independent halves of a reference).
image::Image mean_of(const image::Image& a, const image::Image& b);

/// A solution of p from tallies (radiance computed; analytic settings when p is).
solver::Solution solution_of(const Prepared& p, const solver::Tallies& tallies);

struct MeanCi {
  double mean = 0, half_width = 0;  ///< half_width: 95% Student-t; 0 for one value
  std::size_t n = 0;
};
MeanCi mean_ci(const std::vector<double>& values);

/// Least-squares slope of log y over log x (points with y <= 0 left out); NaN for fewer
/// than two points.
double log_slope(const std::vector<double>& x, const std::vector<double>& y);

/// %.3g, "-" for NaN.
std::string num(double v, int precision = 3);
/// A count rounded to 3 significant digits, "43700 ± 2600".
std::string count_with_ci(const MeanCi& m);
/// "1.2e-03 ± 3e-05" or "1.2e-03".
std::string with_ci(const MeanCi& m);
/// 10^3 for 1000, else the number.
std::string power_of_ten(std::uint64_t n);

/// A Markdown table.
std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

/// Progress on stderr when it is a terminal: "[k/n] what".
class Progress {
 public:
  explicit Progress(std::size_t total);
  void step(const std::string& what);
  ~Progress();

 private:
  std::size_t total_, done_ = 0;
  bool tty_;
};

struct Series {
  std::string title;
  std::vector<double> x, y;
  bool dashed = false;
  bool points_only = false;
  int color = 0;  ///< gnuplot line colour index; 0: gnuplot's next
};
struct Plot {
  std::string png;  ///< file name inside the output directory
  std::string title, xlabel, ylabel;
  bool logx = true, logy = true;
  std::vector<Series> series;
};

/// The output directory: files written atomically, plots drawn by gnuplot when it is on
/// PATH (otherwise the script and data are left for later and a note says so).
class Output {
 public:
  explicit Output(const std::string& dir);
  void write(const std::string& name, const std::string& text);
  /// Writes DIR/plots/<mode>.gp and its data, runs gnuplot if found. Returns the PNG
  /// names drawn (none without gnuplot).
  std::vector<std::string> draw(const std::string& mode, const std::vector<Plot>& plots);
  /// Draws the plots, appends a "Plots" section with those drawn to the report md, and
  /// writes it as DIR/<mode>.md.
  void report(const std::string& mode, const std::vector<Plot>& plots, std::string md);
  const std::string& dir() const { return dir_; }
  const std::vector<std::string>& written() const { return written_; }
  std::optional<std::string> note;  ///< e.g. "gnuplot not found"

 private:
  std::string dir_;
  std::vector<std::string> written_;
};

/// "N cores, CPU model, OS" for the reports.
std::string machine_description();

void run_analytic(const Options& options, Output& out);
void run_termination(const Options& options, Output& out);
void run_render(const Options& options, Output& out);
void run_refine(const Options& options, Output& out);

/// Whether independent replicates of name exist: randomised QMC, and the pseudo-random
/// streams (lcg and icg at disjoint offsets, Philox with other keys). Their seeds:
/// solver::replicate_seed.
bool replicable(const std::string& name);

}  // namespace qmcrad::study
