// qmcrad-study: measures the speed/accuracy trade and reproduces the paper's tables.
//   analytic     Tables 2 and 3: furnace errors over scenes x sequences x N, replicates,
//                slopes, truncated walks against roulette
//   termination  Table 1: paths to adaptive termination for several epsilons
//   render       image RMSE against a high-sample reference over N x OS x SR, with seconds
// Writes CSV, Markdown and (with gnuplot) PNG plots into the output directory.
//
// Exit codes: 0 ok, 1 other failure, 3 bad command line, 4 unreadable or invalid scene.

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "qmcrad/qmc/error.hpp"
#include "qmcrad/scene/error.hpp"

#include "common/cli.hpp"
#include "common/exit.hpp"
#include "study.hpp"

namespace st = qmcrad::study;
namespace fs = std::filesystem;

namespace {

constexpr int kOk = 0, kFailure = 1, kBadCommandLine = 3, kBadInput = 4;

// The scenes of the repository: from the working directory, else from the source tree
// the tool was built from.
std::string data_scene(const std::string& name) {
  for (const fs::path& root : {fs::path("data/scenes"), fs::path(QMCRAD_DATA_DIR) / "scenes"}) {
    const fs::path p = root / name / "scene.toml";
    if (fs::exists(p)) return p.string();
  }
  throw st::BadCommandLine("the default scene " + name +
                           " is not in data/scenes here nor in " QMCRAD_DATA_DIR "/scenes: give --scenes");
}

void defaults(st::Options& o) {
  const bool render = o.mode == "render";
  if (o.mode == "refine") {
    if (o.scenes.empty())
      for (const char* s : {"cornell-box", "office", "living-room"}) o.scenes.push_back(data_scene(s));
    if (o.sequences.empty()) o.sequences = {"sobol"};
    if (o.paths.empty()) o.paths = {2000000};
    if (o.spp.empty()) o.spp = {64};
    if (o.gather.empty()) o.gather = {16};
    if (o.refines.empty()) o.refines = {"none", "uniform:1", "uniform:2", "uniform:3", "uniform:4", "auto"};
  }
  if (o.scenes.empty()) {
    if (render)
      o.scenes = {data_scene("cornell-box-8x8")};  // per triangle: the hand-split box
    else
      for (const char* s : {"cube", "living-room", "office", "teapot-box"}) o.scenes.push_back(data_scene(s));
  }
  if (o.sequences.empty())
    o.sequences = render ? std::vector<std::string>{"sobol"}
                         : std::vector<std::string>{"lcg", "icg", "halton", "faure", "sobol", "sobol-owen"};
  for (const auto& s : o.sequences) (void)qmcrad::qmc::parse_sequence(s);  // an unknown name fails here
  if (o.paths.empty())
    o.paths =
        render ? std::vector<std::uint64_t>{10000, 100000, 1000000} : std::vector<std::uint64_t>{1000, 10000, 100000, 1000000};
  if (o.terminations.empty()) o.terminations = {"truncated", "roulette"};
  if (o.analytic_scenes.empty()) o.analytic_scenes = {"cube"};
  if (o.epsilons.empty()) o.epsilons = {1e-3, 3.3e-4, 1e-4};
  if (o.spp.empty()) o.spp = {1, 4, 16};
  if (o.gather.empty()) o.gather = {4, 16, 64};
  for (const auto n : o.paths)
    if (n == 0) throw st::BadCommandLine("--paths: 0 is not a number of paths");
  for (const auto& b : o.bounces)
    if (b != "auto" && (b.empty() || b.find_first_not_of("0123456789") != std::string::npos || b.size() > 5))
      throw st::BadCommandLine("--bounces: '" + b + "' is not a number of bounces (0..99999) or auto");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"qmcrad-study: measures error against cost and reproduces the paper's tables (CSV, Markdown, plots)"};
  st::Options o;
  app.add_option("MODE", o.mode, "analytic, termination, render or refine")
      ->required()
      ->check(CLI::IsMember({"analytic", "termination", "render", "refine"}));
  app.add_option("-o,--output", o.output, "Directory to write into (created)")->required();
  app.add_option("--scenes", o.scenes, "Scene files, comma-separated (default: the paper's four, or cornell-box-8x8 for render)")
      ->delimiter(',');
  app.add_option("--sequences", o.sequences, "Sequences, comma-separated (qmcrad-seq --list)")->delimiter(',');
  app.add_option("--paths", o.paths, "analytic, render: path counts N, comma-separated")->delimiter(',');
  app.add_option("--replicates", o.replicates, "analytic, termination: replicates of randomised and pseudo-random sequences")
      ->capture_default_str()
      ->check(CLI::Range(1u, 1000u));
  app.add_option("--threads", o.threads, "Threads (default: all cores)");
  app.add_option("--seed", o.seed, "Base seed")->capture_default_str();
  app.add_option("--bounces", o.bounces, "analytic: M, one (default 29); termination: a list (default 6,auto)")->delimiter(',');
  app.add_option("--terminations", o.terminations, "analytic: walk terminations (truncated,roulette)")
      ->delimiter(',')
      ->check(CLI::IsMember(qmcrad::solver::termination_names()));
  app.add_option("--epsilons", o.epsilons, "termination: epsilons (default 1e-3,3.3e-4,1e-4)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  app.add_option("--analytic-scenes", o.analytic_scenes,
                 "termination: scenes (by name) run in the analytic setting "
                 "(default cube, as in the paper; 'none' for none)")
      ->delimiter(',');
  app.add_option("--delta-n", o.delta_n, "termination: paths per window")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--window", o.window, "termination: T, windows in a row below epsilon")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--max-paths", o.max_paths, "termination: give up after this many paths")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--spp", o.spp, "render: OS values (default 1,4,16)")->delimiter(',')->check(CLI::PositiveNumber);
  app.add_option("--gather", o.gather, "render: SR values (default 4,16,64)")->delimiter(',')->check(CLI::PositiveNumber);
  app.add_option("--width", o.width, "render: image width")->capture_default_str()->check(CLI::Range(1u, 16384u));
  app.add_option("--height", o.height, "render: image height (default: the camera's aspect)")->check(CLI::Range(1u, 16384u));
  app.add_option("--reference-paths", o.reference_paths, "render: paths of each reference half")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--reference-spp", o.reference_spp, "render: OS of the reference")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--reference-gather", o.reference_gather, "render: SR of the reference")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--refines", o.refines, "refine: element meshes, comma-separated (default none,uniform:1,...,uniform:4,auto)")
      ->delimiter(',');
  app.add_option("--reference-level", o.reference_level, "refine: the reference's uniform level")
      ->capture_default_str()
      ->check(CLI::Range(0u, 8u));
  // Each mode's own options are refused in the others (never silently ignored).
  const auto rules = [&] {
    using qmcrad::apps::mode_options, qmcrad::apps::only_with;
    const std::string& m = o.mode;
    only_with(app, "--paths", m != "termination", "analytic, render or refine mode (termination runs to --max-paths)");
    for (const char* opt : {"--replicates", "--bounces"})
      only_with(app, opt, m != "render" && m != "refine", "analytic or termination mode (the mode is " + m + ")");
    only_with(app, "--sequences", m != "refine", "analytic, termination or render mode (refine traces sobol)");
    mode_options(app, m, "analytic", {"--terminations"});
    mode_options(app, m, "termination", {"--epsilons", "--analytic-scenes", "--delta-n", "--window", "--max-paths"});
    for (const char* opt :
         {"--spp", "--gather", "--width", "--height", "--reference-paths", "--reference-spp", "--reference-gather"})
      only_with(app, opt, m == "render" || m == "refine", "render or refine mode (the mode is " + m + ")");
    mode_options(app, m, "refine", {"--refines", "--reference-level"});
    // refine renders at the camera's size unless told.
    if (m == "refine" && !qmcrad::apps::given(app, "--width")) o.width = 0;
  };
  if (const auto exit = qmcrad::apps::parse_command_line(app, argc, argv, "qmcrad-study", rules)) return *exit;
  for (int i = 0; i < argc; ++i) o.command_line += (i ? " " : "") + std::string(i ? argv[i] : "qmcrad-study");
  using qmcrad::apps::on;
  return qmcrad::apps::run_guarded(
      "qmcrad-study",
      [&] {
        defaults(o);
        st::Output out(o.output);
        if (o.mode == "analytic") st::run_analytic(o, out);
        if (o.mode == "termination") st::run_termination(o, out);
        if (o.mode == "render") st::run_render(o, out);
        if (o.mode == "refine") st::run_refine(o, out);
        for (const auto& f : out.written())
          if (f.find("/plots/") == std::string::npos) std::printf("wrote %s\n", f.c_str());
        if (out.note) std::fprintf(stderr, "qmcrad-study: note: %s\n", out.note->c_str());
        return kOk;
      },
      kFailure, on<qmcrad::qmc::QmcError>(kBadCommandLine), on<qmcrad::scene::SceneError>(kBadInput),
      on<std::invalid_argument>(kBadInput));  // e.g. a scene with no light in render mode
}
