// qmcrad-bench-qmc: points per second of every sequence, single thread, 64 dimensions
// by default, as a Markdown table with the ratio to the `random` generator measured in the
// same run. Each sequence runs for at least --seconds, best of --repeats.
//
//   build/bench/qmcrad-bench-qmc [--dims 64] [--seconds 0.3] [--repeats 3] [--start I]

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "qmcrad/qmc/error.hpp"
#include "qmcrad/qmc/sequence.hpp"

namespace qmc = qmcrad::qmc;

namespace {

struct Result {
  std::string name;
  double points_per_second;  // 0 when the sequence refused the range
  std::string note;
};

double measure(const qmc::Sequence& seq, std::uint64_t start, double seconds, int repeats, double& sink) {
  std::vector<double> p(seq.dims());
  double best = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    std::uint64_t n = 0;
    double elapsed = 0;
    do {
      for (int k = 0; k < 256; ++k, ++n) {
        seq.point(start + n, p);
        sink += p[0] + p[seq.dims() - 1];
      }
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    } while (elapsed < seconds);
    best = std::max(best, static_cast<double>(n) / elapsed);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"qmcrad-bench-qmc: points/s of every sequence against the random generator"};
  std::uint32_t dims = 64;
  double seconds = 0.3;
  int repeats = 3;
  std::uint64_t start = 0;
  app.add_option("--dims", dims, "Dimensions per point")->capture_default_str();
  app.add_option("--seconds", seconds, "Minimum time per measurement")->capture_default_str();
  app.add_option("--repeats", repeats, "Measurements per sequence (best is kept)")->capture_default_str();
  app.add_option("--start", start, "First point index (large values exercise long digit expansions)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  double sink = 0;
  std::vector<Result> results;
  double baseline = 0;
  for (const auto& info : qmc::sequence_catalogue()) {
    try {
      const qmc::Sequence seq({.kind = info.kind, .dims = dims, .seed = 1, .points = start + (1ULL << 40)});
      const double pps = measure(seq, start, seconds, repeats, sink);
      if (info.kind == qmc::SequenceKind::Random) baseline = pps;
      results.push_back({std::string(info.name), pps, ""});
    } catch (const qmc::QmcError& e) {  // e.g. lcg/icg past their period at a large --start
      results.push_back({std::string(info.name), 0, e.what()});
    }
    std::fprintf(stderr, "%s done\n", std::string(info.name).c_str());
  }
  std::printf("| sequence | points/s (%u dims) | ns/point | ratio to random |\n|---|---:|---:|---:|\n", dims);
  for (const auto& r : results) {
    if (r.points_per_second == 0)
      std::printf("| %s | refused: %s | | |\n", r.name.c_str(), r.note.c_str());
    else
      std::printf("| %s | %.3g | %.0f | %.2f |\n", r.name.c_str(), r.points_per_second, 1e9 / r.points_per_second,
                  r.points_per_second / baseline);
  }
  std::fprintf(stderr, "(checksum %g)\n", sink);
  return 0;
}
