// qmcrad-seq: prints points of a sequence, or their discrepancy. The contract of libqmc
// checked from outside: N lines of D numbers (%.17g, separated by spaces).
//
// Exit codes: 0 success, 3 bad command line (including values the library refuses, such
// as more dimensions than a sequence supports), 1 any other failure.

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "qmcrad/qmc/discrepancy.hpp"
#include "qmcrad/qmc/error.hpp"
#include "qmcrad/qmc/sequence.hpp"

#include "common/cli.hpp"
#include "common/exit.hpp"

namespace qmc = qmcrad::qmc;

namespace {

constexpr int kExitBadCommandLine = 3;
constexpr int kExitFailure = 1;

struct Args {
  std::string sequence = "sobol";
  std::uint32_t dims = 2;
  std::uint64_t count = 8;
  std::uint64_t start = 0;
  std::uint64_t seed = 0;
  std::uint64_t points = 0;
  std::string padding = "none";
  std::string discrepancy;
  bool list = false;
  bool as_float = false;
};

void list_sequences() {
  for (const auto& s : qmc::sequence_catalogue()) {
    const std::string limit = s.max_dims == UINT32_MAX ? "any" : std::to_string(s.max_dims);
    std::printf("%-12s %-11s %-10s max dims %-7s %s\n", std::string(s.name).c_str(), s.randomised ? "randomised" : "fixed",
                s.extensible ? "extensible" : "point set", limit.c_str(), std::string(s.description).c_str());
  }
}

int run(const Args& a) {
  qmc::SequenceOptions options;
  options.kind = qmc::parse_sequence(a.sequence);
  options.dims = a.dims;
  options.seed = a.seed;
  options.padding = qmc::parse_padding(a.padding);
  // Hammersley is a point set: N defaults to the points printed, [start, start + count).
  options.points = a.points != 0 ? a.points : a.start + a.count;
  const qmc::Sequence seq(options);

  std::vector<double> row(a.dims);
  if (!a.discrepancy.empty()) {
    std::vector<double> all;
    all.reserve(a.count * a.dims);
    for (std::uint64_t k = 0; k < a.count; ++k) {
      seq.point(a.start + k, row);
      all.insert(all.end(), row.begin(), row.end());
    }
    const double d = a.discrepancy == "l2star" ? qmc::l2_star_discrepancy(all, a.dims) : qmc::star_discrepancy(all, a.dims);
    std::printf("%.17g\n", d);
    return 0;
  }
  std::string line;
  char buf[40];
  for (std::uint64_t k = 0; k < a.count; ++k) {
    seq.point(a.start + k, row);
    line.clear();
    for (std::uint32_t j = 0; j < a.dims; ++j) {
      if (a.as_float)
        std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(qmc::double_to_float(row[j])));
      else
        std::snprintf(buf, sizeof buf, "%.17g", row[j]);
      if (j) line += ' ';
      line += buf;
    }
    line += '\n';
    std::fputs(line.c_str(), stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"qmcrad-seq: print points of a low-discrepancy or pseudo-random sequence, or their discrepancy"};
  Args a;
  auto* list = app.add_flag("--list", a.list, "List every sequence name and exit (takes no other option)");
  app.add_option("--sequence", a.sequence, "Sequence name (see --list)")->capture_default_str();
  app.add_option("--dims", a.dims, "Dimensions per point")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--count", a.count, "Number of points")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--start", a.start, "Index of the first point")->capture_default_str();
  app.add_option("--seed", a.seed, "Randomisation seed (lcg/icg: stream offset; refused where it changes nothing)")
      ->capture_default_str();
  app.add_option("--points", a.points, "Hammersley only: the size N of the point set (default start + count)");
  app.add_option("--padding", a.padding,
                 "Past a sequence's dimension limit: none or scrambled-sobol "
                 "(scrambled-sobol needs --dims past the limit)")
      ->capture_default_str();
  auto* discrepancy =
      app.add_option("--discrepancy", a.discrepancy, "Print the discrepancy of the points instead: l2star or star")
          ->check(CLI::IsMember({"l2star", "star"}));
  app.add_flag("--float", a.as_float, "Print single-precision values (%.9g)")->excludes(discrepancy);
  // The rules that depend on values: --list alone; --points for Hammersley; --seed and
  // --padding only where they change a point.
  const auto rules = [&] {
    using qmcrad::apps::BadCommandLine, qmcrad::apps::given, qmcrad::apps::only_with;
    if (a.list)
      for (const CLI::Option* o : app.get_options())
        if (o != list && o->count() > 0 && o->get_name() != "--help")
          throw BadCommandLine("--list takes no other option (" + o->get_name() + " given)");
    qmc::SequenceOptions options;
    try {
      options.kind = qmc::parse_sequence(a.sequence);
      options.padding = qmc::parse_padding(a.padding);
    } catch (const qmc::QmcError& e) {
      throw BadCommandLine(e.what());
    }
    options.dims = a.dims;
    const auto& info = qmc::sequence_info(options.kind);
    const std::string name(info.name);
    only_with(app, "--points", options.kind == qmc::SequenceKind::Hammersley, "--sequence hammersley (a point set)");
    only_with(app, "--padding", options.padding == qmc::Padding::None || a.dims > info.max_dims,
              "--dims past " + name + "'s " + std::to_string(info.max_dims) + " dimensions");
    only_with(app, "--seed", qmc::seed_changes_points(options),
              "a randomised sequence, lcg or icg, or padding (" + name + " would not change)");
  };
  if (const auto exit = qmcrad::apps::parse_command_line(app, argc, argv, "qmcrad-seq", rules)) return *exit;
  if (a.list) {
    list_sequences();
    return 0;
  }
  return qmcrad::apps::run_guarded(
      "qmcrad-seq", [&] { return run(a); }, kExitFailure, qmcrad::apps::on<qmc::QmcError>(kExitBadCommandLine));
}
