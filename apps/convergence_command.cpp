// `hydrobem convergence RUN.toml --panels 1000,2000,4000,6748 [-o DIR] [--json] [--quiet]`:
// the same run (a generator mesh) at several panel counts, and for every frequency, heading and
// mode the diagonal added mass A_ii and damping B_ii, |X_i| and |xi_i| against panel count, with
// the observed order and the Richardson-extrapolated value from the three finest meshes
// (rao/richardson.hpp, h ~ N^(-1/2)).
//
// Files in the run's output folder: PREFIX_convergence.csv (one row per quantity, mode,
// frequency and heading: the value per panel count, order, extrapolated value) and
// PREFIX_convergence.svg (A33, A55, B33, B55, |xi3|, |xi4|, |xi5| against omega at the first
// heading, a curve per mesh: |xi4| is the seed's Figure 8).
// The summary gives per quantity and mode the largest relative change between the two finest
// meshes and the median observed order.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "apps/command_registry.hpp"
#include "apps/output.hpp"
#include "run/run_file.hpp"
#include "run/run_pipeline.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "rao/plots.hpp"
#include "rao/richardson.hpp"

namespace hydrobem::app {
namespace {

using run::RunResult;
using run::RunSpec;
using run::read_run_file;
using run::run_case;

struct ConvergenceArguments {
  std::string run;
  std::vector<std::size_t> panels;
  std::string output;
  bool quiet = false;
  bool json = false;
};

enum class Quantity { AddedMass, Damping, Excitation, Rao };
constexpr Quantity kQuantities[] = {Quantity::AddedMass, Quantity::Damping, Quantity::Excitation,
                                    Quantity::Rao};
std::string to_string(Quantity q) {
  switch (q) {
    case Quantity::AddedMass: return "added_mass";
    case Quantity::Damping: return "damping";
    case Quantity::Excitation: return "excitation_abs";
    case Quantity::Rao: return "rao_abs";
  }
  return "";
}
bool per_heading(Quantity q) { return q == Quantity::Excitation || q == Quantity::Rao; }

double value(const rao::HydroDatabase& db, Quantity q, int mode, std::size_t f, std::size_t h) {
  const auto m = static_cast<Eigen::Index>(mode), hh = static_cast<Eigen::Index>(h);
  switch (q) {
    case Quantity::AddedMass: return db.added_mass[f](m, m);
    case Quantity::Damping: return db.damping[f](m, m);
    case Quantity::Excitation: return std::abs(db.excitation[f](m, hh));
    case Quantity::Rao: return std::abs(db.rao[f](m, hh));
  }
  return NAN;
}

// One row: a quantity at one mode, frequency and heading, per mesh (coarse to fine).
struct Row {
  Quantity quantity;
  int mode;
  double omega, heading_deg;
  std::vector<double> values;
  std::optional<rao::RichardsonEstimate> estimate;
  double finest_change = NAN;  // |f_fine - f_medium| / |f_fine|
};

struct Study {
  std::vector<std::size_t> panels;  // body panels actually generated, ascending
  std::vector<rao::HydroDatabase> databases;
  std::vector<Row> rows;
};

Study run_study(const RunSpec& base, const std::vector<std::size_t>& requested, bool show) {
  Study study;
  for (std::size_t k = 0; k < requested.size(); ++k) {
    RunSpec spec = base;
    spec.bodies.front().mesh.panels = requested[k];
    const std::string label = "mesh " + std::to_string(k + 1) + " of " +
                              std::to_string(requested.size()) + " (" +
                              std::to_string(requested[k]) + " panels): frequency";
    Progress progress(label, spec.omega.size() + (spec.frequency_limits ? 2 : 0), show);
    RunResult r = run_case(spec, [&](std::size_t done, std::size_t) { progress.update(done); });
    progress.finish();
    for (const auto& w : r.warnings) print_warning(w);
    if (!r.failed.empty()) {
      throw NumericalError(std::to_string(r.failed.size()) + " frequencies failed at " +
                           std::to_string(requested[k]) + " panels (first: omega " +
                           std::to_string(r.failed.front().omega) + " rad/s: " +
                           r.failed.front().reason + "); a study needs every frequency");
    }
    study.panels.push_back(r.body_panels);
    study.databases.push_back(std::move(r.database));
  }
  const auto& finest = study.databases.back();
  const std::size_t n = study.databases.size();
  for (Quantity q : kQuantities) {
    const std::size_t headings = per_heading(q) ? finest.heading_count() : 1;
    for (int mode = 0; mode < 6; ++mode) {
      for (std::size_t f = 0; f < finest.frequency_count(); ++f) {
        for (std::size_t h = 0; h < headings; ++h) {
          Row row{q, mode, finest.omega[f], per_heading(q) ? finest.heading_deg[h] : NAN, {}, {},
                  NAN};
          for (const auto& db : study.databases) row.values.push_back(value(db, q, mode, f, h));
          if (n >= 2) {
            row.finest_change = std::abs(row.values[n - 1] - row.values[n - 2]) /
                                std::abs(row.values[n - 1]);
          }
          if (n >= 3) {
            const auto size = [&](std::size_t i) { return 1.0 / std::sqrt(double(study.panels[i])); };
            row.estimate = rao::richardson_estimate(size(n - 1), row.values[n - 1], size(n - 2),
                                                    row.values[n - 2], size(n - 3),
                                                    row.values[n - 3]);
          }
          study.rows.push_back(std::move(row));
        }
      }
    }
  }
  return study;
}

// Per quantity and mode: largest finest-mesh change and median monotone order over the rows
// whose value is not negligible (|f| > 1e-6 of the largest of that quantity and mode).
struct Summary {
  Quantity quantity;
  int mode;
  double largest = 0.0, max_change = 0.0, median_order = NAN;
  std::size_t rows = 0, ordered = 0;
};

std::vector<Summary> summarise(const Study& study) {
  std::vector<Summary> out;
  for (Quantity q : kQuantities) {
    for (int mode = 0; mode < 6; ++mode) {
      Summary s{q, mode};
      std::vector<const Row*> rows;
      for (const auto& r : study.rows) {
        if (r.quantity == q && r.mode == mode) {
          rows.push_back(&r);
          s.largest = std::max(s.largest, std::abs(r.values.back()));
        }
      }
      std::vector<double> orders;
      for (const Row* r : rows) {
        if (!(std::abs(r->values.back()) > 1e-6 * s.largest)) continue;
        ++s.rows;
        if (std::isfinite(r->finest_change)) s.max_change = std::max(s.max_change, r->finest_change);
        if (r->estimate && r->estimate->monotone) orders.push_back(r->estimate->order);
      }
      s.ordered = orders.size();
      if (!orders.empty()) {
        std::nth_element(orders.begin(), orders.begin() + orders.size() / 2, orders.end());
        s.median_order = orders[orders.size() / 2];
      }
      out.push_back(s);
    }
  }
  return out;
}

void write_csv(const Study& study, const std::filesystem::path& path) {
  write_file_atomically(path, [&](std::ostream& out) {
    out.precision(12);
    out << "quantity,mode,omega_rad_s,heading_deg";
    for (std::size_t p : study.panels) out << ",panels_" << p;
    out << ",observed_order,extrapolated,monotone,finest_relative_change\n";
    for (const auto& r : study.rows) {
      out << to_string(r.quantity) << "," << r.mode + 1 << "," << r.omega << ",";
      if (std::isfinite(r.heading_deg)) out << r.heading_deg;
      for (double v : r.values) out << "," << v;
      if (r.estimate) {
        out << "," << r.estimate->order << "," << r.estimate->extrapolated << ","
            << (r.estimate->monotone ? "true" : "false");
      } else {
        out << ",,,";
      }
      out << "," << r.finest_change << "\n";
    }
  });
}

void write_plot(const Study& study, const std::filesystem::path& path) {
  rao::PlotFigure figure;
  figure.title = "Convergence with panel count";
  const std::pair<Quantity, int> shown[] = {{Quantity::AddedMass, 2}, {Quantity::AddedMass, 4},
                                            {Quantity::Damping, 2},   {Quantity::Damping, 4},
                                            {Quantity::Rao, 2},       {Quantity::Rao, 3},
                                            {Quantity::Rao, 4}};
  for (const auto& [q, mode] : shown) {
    rao::PlotPanel panel;
    panel.title = to_string(q) + " mode " + std::to_string(mode + 1) +
                  (per_heading(q) ? " (first heading)" : "");
    panel.x_label = "omega (rad/s)";
    panel.y_label = to_string(q);
    for (std::size_t k = 0; k < study.databases.size(); ++k) {
      const auto& db = study.databases[k];
      rao::PlotCurve curve;
      curve.label = "N = " + std::to_string(study.panels[k]);
      for (std::size_t f = 0; f < db.frequency_count(); ++f) {
        curve.x.push_back(db.omega[f]);
        curve.y.push_back(value(db, q, mode, f, 0));
      }
      panel.curves.push_back(std::move(curve));
    }
    figure.panels.push_back(std::move(panel));
  }
  rao::write_svg(figure, path);
}

void run_convergence(const ConvergenceArguments& args) {
  RunSpec spec = read_run_file(args.run);
  if (spec.bodies.size() != 1) {
    throw InputError(args.run, 0, "bodies", "a convergence study is made for one body");
  }
  if (!spec.bodies.front().mesh.generator) {
    throw InputError(args.run, 0, "mesh.generator",
                     "a convergence study needs a generator mesh (its panel count is varied)");
  }
  std::vector<std::size_t> panels = args.panels;
  std::sort(panels.begin(), panels.end());
  panels.erase(std::unique(panels.begin(), panels.end()), panels.end());
  if (panels.size() < 2) throw InputError("", 0, "--panels", "give at least two panel counts");
  if (!args.output.empty()) spec.output_folder = args.output;
  const Study study = run_study(spec, panels, progress_wanted(args.quiet));
  const auto summary = summarise(study);

  std::filesystem::create_directories(spec.output_folder);
  const auto csv = spec.output_folder / (spec.output_prefix + "_convergence.csv");
  const auto svg = spec.output_folder / (spec.output_prefix + "_convergence.svg");
  write_csv(study, csv);
  write_plot(study, svg);

  if (args.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& s : summary) {
      rows.push_back({{"quantity", to_string(s.quantity)},
                      {"mode", s.mode + 1},
                      {"max_relative_change_finest", s.max_change},
                      {"median_observed_order",
                       std::isfinite(s.median_order) ? nlohmann::json(s.median_order) : nlohmann::json()},
                      {"rows", s.rows}});
    }
    print_json({{"run", args.run}, {"panels", study.panels}, {"summary", rows},
                {"files", {csv.string(), svg.string()}}});
    return;
  }
  std::printf("hydrobem convergence %s: body panels", args.run.c_str());
  for (std::size_t p : study.panels) std::printf(" %zu", p);
  std::printf("\n%-15s %4s %22s %14s\n", "quantity", "mode", "max change (2 finest)",
              "median order");
  for (const auto& s : summary) {
    if (s.rows == 0) continue;
    std::printf("%-15s %4d %22.3e %14s\n", to_string(s.quantity).c_str(), s.mode + 1,
                s.max_change,
                std::isfinite(s.median_order) ? std::to_string(s.median_order).substr(0, 5).c_str()
                                              : "-");
  }
  std::printf("files: %s, %s\n", csv.string().c_str(), svg.string().c_str());
}

void add_convergence_command(CLI::App& app) {
  static ConvergenceArguments args;
  auto* cmd = app.add_subcommand(
      "convergence", "Run a TOML run file at several panel counts: tables, order, extrapolation");
  cmd->add_option("RUN", args.run, "Run file (.toml) with a generator mesh")->required();
  cmd->add_option("--panels", args.panels, "Panel counts, e.g. 1000,2000,4000,6748")
      ->required()
      ->delimiter(',');
  cmd->add_option("-o,--output", args.output, "Output folder (default: the run file's)");
  cmd->add_flag("--quiet", args.quiet, "No progress line");
  cmd->add_flag("--json", args.json, "Print the summary as one JSON object on stdout");
  cmd->callback([] { run_convergence(args); });
}

const RegisterCommand registration{"convergence", 110, &add_convergence_command};

}  // namespace
}  // namespace hydrobem::app
