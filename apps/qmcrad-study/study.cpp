#include "study.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <unistd.h>

#include <sys/utsname.h>

#include "qmcrad/scene/files.hpp"
#include "qmcrad/scene/validate.hpp"
#include "qmcrad/solver/replicates.hpp"
#include "qmcrad/solver/solution.hpp"
#include "qmcrad/solver/solve.hpp"

#include "common/ray_casting.hpp"

namespace fs = std::filesystem;

namespace qmcrad::study {

std::string scene_label(const std::string& path) {
  const fs::path p(path);
  if (p.filename() == "scene.toml" && p.has_parent_path() && !p.parent_path().filename().empty())
    return p.parent_path().filename().string();
  return p.stem().string();
}

std::unique_ptr<Prepared> prepare(const std::string& path, Setting setting) {
  auto p = std::make_unique<Prepared>(scene::load_scene(path).scene);
  p->path = path;
  p->label = scene_label(path);
  bool analytic = setting == Setting::Analytic;
  if (setting == Setting::AnalyticIfNoLight) {
    analytic = true;
    for (std::size_t t = 0; t < p->scene.triangle_count(); ++t)
      if (p->scene.material_of(t).emission.max() > 0) analytic = false;
  }
  if (analytic) scene::make_analytic(p->scene, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  p->analytic = analytic;
  p->fingerprint = p->scene.fingerprint();
  if (!p->scene.has_light()) throw scene::SceneError(scene::SceneError::Kind::Invalid, {path}, scene::kNoLightHint);
  p->caster = std::make_unique<scene::RayCaster>(p->scene, apps::ray_caster_options());
  p->pass = std::make_unique<solver::ParticlePass>(p->scene, *p->caster);
  return p;
}

image::Image mean_of(const image::Image& a, const image::Image& b) {
  image::Image m(a.width(), a.height());
  for (std::uint32_t y = 0; y < a.height(); ++y)
    for (std::uint32_t x = 0; x < a.width(); ++x) {
      const auto& p = a.at(x, y);
      const auto& q = b.at(x, y);
      m.at(x, y) = {(p.r + q.r) / 2, (p.g + q.g) / 2, (p.b + q.b) / 2};
    }
  return m;
}

solver::Solution solution_of(const Prepared& p, const solver::Tallies& tallies) {
  solver::SolverSettings settings;
  settings.analytic = p.analytic;
  return solver::solution_of(*p.pass, tallies, settings, p.fingerprint);
}

bool replicable(const std::string& name) {
  const auto kind = qmc::parse_sequence(name);
  return qmc::sequence_info(kind).randomised || kind == qmc::SequenceKind::Lcg || kind == qmc::SequenceKind::Icg;
}

MeanCi mean_ci(const std::vector<double>& v) {
  MeanCi m;
  m.n = v.size();
  if (v.empty()) {
    m.mean = std::nan("");
    return m;
  }
  double s = 0;
  for (const double x : v) s += x;
  m.mean = s / static_cast<double>(v.size());
  if (v.size() < 2) return m;
  double q = 0;
  for (const double x : v) q += (x - m.mean) * (x - m.mean);
  const double sd = std::sqrt(q / static_cast<double>(v.size() - 1));
  m.half_width = solver::student_t_975(static_cast<unsigned>(v.size() - 1)) * sd / std::sqrt(static_cast<double>(v.size()));
  return m;
}

double log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  double n = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!(x[i] > 0) || !(y[i] > 0)) continue;
    const double a = std::log(x[i]), b = std::log(y[i]);
    sx += a;
    sy += b;
    sxx += a * a;
    sxy += a * b;
    n += 1;
  }
  const double d = n * sxx - sx * sx;
  if (n < 2 || d == 0) return std::nan("");
  return (n * sxy - sx * sy) / d;
}

std::string num(double v, int precision) {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

std::string count_with_ci(const MeanCi& m) {
  auto round3 = [](double v) {
    if (!(v > 0)) return std::string("0");
    const double scale = std::pow(10.0, std::floor(std::log10(v)) - 2);
    return std::to_string(static_cast<long long>(std::llround(std::max(1.0, std::round(v / scale) * scale))));
  };
  if (std::isnan(m.mean)) return "-";
  return m.n < 2 ? round3(m.mean) : round3(m.mean) + " ± " + round3(m.half_width);
}

std::string with_ci(const MeanCi& m) {
  if (m.n < 2) return num(m.mean);
  return num(m.mean) + " ± " + num(m.half_width, 2);
}

std::string power_of_ten(std::uint64_t n) {
  std::uint64_t p = 1;
  for (int e = 0; e < 20; ++e, p *= 10)
    if (p == n) return e == 0 ? "1" : "10^" + std::to_string(e);
  return std::to_string(n);
}

std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::string s = "|";
  for (const auto& h : header) s += " " + h + " |";
  s += "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) s += "---|";
  s += "\n";
  for (const auto& r : rows) {
    s += "|";
    for (const auto& c : r) s += " " + c + " |";
    s += "\n";
  }
  return s;
}

Progress::Progress(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO) != 0) {}

void Progress::step(const std::string& what) {
  ++done_;
  if (tty_) std::fprintf(stderr, "\r\033[Kqmcrad-study: [%zu/%zu] %s", done_, total_, what.c_str());
}

Progress::~Progress() {
  if (tty_ && done_ > 0) std::fprintf(stderr, "\r\033[K");
}

Output::Output(const std::string& dir) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "plots", ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the directory: " + ec.message());
}

void Output::write(const std::string& name, const std::string& text) {
  const std::string path = (fs::path(dir_) / name).string();
  scene::write_file_atomic(path, text);
  written_.push_back(path);
}

namespace {

std::optional<std::string> find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::stringstream ss(path);
  for (std::string dir; std::getline(ss, dir, ':');) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return std::nullopt;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string gp_string(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

}  // namespace

std::vector<std::string> Output::draw(const std::string& mode, const std::vector<Plot>& plots) {
  std::string gp = "# Drawn by qmcrad-study; run in this directory: gnuplot " + mode +
                   ".gp\n"
                   "set terminal pngcairo size 900,600 enhanced font 'sans,11'\nset grid\nset key outside right\n";
  for (std::size_t p = 0; p < plots.size(); ++p) {
    const Plot& plot = plots[p];
    const std::string data = mode + "-" + std::to_string(p) + ".dat";
    std::string dat;
    gp += "\nset output " + gp_string("../" + plot.png) + "\nset title " + gp_string(plot.title) + "\nset xlabel " +
          gp_string(plot.xlabel) + "\nset ylabel " + gp_string(plot.ylabel) + "\n";
    gp += plot.logx ? "set logscale x\nset format x '10^{%L}'\n" : "unset logscale x\nset format x\n";
    gp += plot.logy ? "set logscale y\nset format y '10^{%L}'\n" : "unset logscale y\nset format y\n";
    std::string cmd = "plot";
    std::size_t block = 0;
    for (const Series& s : plot.series) {
      bool any = false;
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!plot.logy || s.y[i] > 0) && (!plot.logx || s.x[i] > 0)) {
          dat += num(s.x[i], 10) + " " + num(s.y[i], 10) + "\n";
          any = true;
        }
      if (!any) continue;
      dat += "\n\n";
      cmd += std::string(block ? "," : "") + " " + gp_string(data) + " index " + std::to_string(block) + " using 1:2 with " +
             (s.points_only ? "points pt 7" : "linespoints") + (s.dashed ? " dashtype 2" : "") +
             (s.color > 0 ? " linecolor " + std::to_string(s.color) : std::string()) + " linewidth 2 title " + gp_string(s.title);
      ++block;
    }
    if (block == 0) cmd = "plot NaN notitle";
    gp += cmd + "\n";
    write("plots/" + data, dat);
  }
  write("plots/" + mode + ".gp", gp);
  const auto gnuplot = find_on_path("gnuplot");
  if (!gnuplot) {
    note = "gnuplot not found on PATH: no PNG plots drawn (apt-get install gnuplot-nox, then run gnuplot " + mode + ".gp in " +
           (fs::path(dir_) / "plots").string() + ")";
    return {};
  }
  const std::string command = "cd " + quoted((fs::path(dir_) / "plots").string()) + " && " + quoted(*gnuplot) + " " +
                              quoted(mode + ".gp") + " > " + quoted(mode + ".log") + " 2>&1";
  const int rc = std::system(command.c_str());
  if (rc != 0) {
    note = "gnuplot failed (exit " + std::to_string(rc) + ") on " + (fs::path(dir_) / "plots" / (mode + ".gp")).string() +
           ": see " + (fs::path(dir_) / "plots" / (mode + ".log")).string();
    return {};
  }
  std::vector<std::string> drawn;
  for (const Plot& plot : plots) {
    drawn.push_back(plot.png);
    written_.push_back((fs::path(dir_) / plot.png).string());
  }
  return drawn;
}

void Output::report(const std::string& mode, const std::vector<Plot>& plots, std::string md) {
  const auto drawn = draw(mode, plots);
  if (!drawn.empty()) {
    md += "\n## Plots\n\n";
    for (const auto& png : drawn) md += "![" + png + "](" + png + ")\n";
  }
  write(mode + ".md", md);
}

std::string machine_description() {
  std::string cpu;
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  utsname u{};
  uname(&u);
  return std::to_string(std::thread::hardware_concurrency()) + " cores" + (cpu.empty() ? "" : " (" + cpu + ")") + ", " +
         u.sysname + " " + u.release;
}

}  // namespace qmcrad::study
