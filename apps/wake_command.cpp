// `hydrobem wake CASE.toml [-o DIR] [--quiet] [--json]`: the passing ship (wake/). Reads a case
// file (below), computes the Kelvin wake of the passing hull (Michell thin-ship theory), the
// elevation series at each gauge and at the origin of the ship it passes, the origin's series as
// directional plane-wave components, and the slender-body suction force on the ship it passes,
// and writes, into the output folder (default: [output] folder next to the case file):
//
//   PREFIX_gauges.csv       t_s, <gauge>_m ..., origin_m   (spec/measured-data.md record columns)
//   PREFIX_spectrum.csv     f_Hz, <gauge>_m ..., origin_m   one-sided DFT amplitude (m)
//   PREFIX_components.toml  [waves] type = "components" + [[waves.component]] (hydrobem simulate)
//   PREFIX_free_waves.csv   the pattern's plane waves: theta_deg, k, omega, |A|, arg A, weight
//   PREFIX_suction.csv      t, F1..F6 (N, N m) on the ship passed   (hydrobem simulate, type "force")
//   PREFIX_wake.svg         gauge series, spectra, the components' headings, the suction force
//
// The case file: SI units; the [passing_ship] keys are those of spec/measured-data.md.
//
//   title = "..."                 water_depth_m = 0.82 (or "infinite")
//   density_kg_m3 = 1000.0        gravity_m_s2 = 9.81
//   [passing_ship]  length_m, beam_m, draft_m, mass_kg | block_coefficient, speed_m_s,
//                   track_y_m, direction_deg, abeam_time_s
//   [moored_ship]   length_m, beam_m, draft_m, mass_kg | block_coefficient   (optional: suction)
//   [[gauges]]      name, x_m, y_m
//   [record]        start_s (>= 0), duration_s, sample_rate_hz
//   [wake]          max_frequency_hz | max_angle_deg, taper_deg, points_per_oscillation
//   [components]    minimum_relative_amplitude, ramp_s
//   [output]        folder, prefix
//
//   hydrobem wake cases/esso-osaka/passing-ship.toml
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "apps/command_registry.hpp"
#include "apps/output.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/toml_reader.hpp"
#include "experiments/spectral.hpp"
#include "rao/plots.hpp"
#include "wake/kelvin_wake.hpp"
#include "wake/passing_track.hpp"
#include "wake/steady_waves.hpp"
#include "wake/suction_force.hpp"

namespace hydrobem::app {
namespace {

namespace fs = std::filesystem;
constexpr double pi = std::numbers::pi;

struct Gauge {
  std::string name;
  double x = 0.0, y = 0.0;
};

struct WakeCase {
  fs::path path;
  std::string title;
  double depth = std::numeric_limits<double>::infinity();
  double density = 1000.0, g = 9.81;
  wake::HullForm passing;
  wake::PassingTrack track;
  std::optional<wake::HullForm> moored;
  std::vector<Gauge> gauges;
  wake::TimeGrid grid;
  std::optional<double> max_frequency;  // rad/s
  wake::WakeOptions wake;
  wake::ComponentOptions components;
  double ramp = 0.0;
  fs::path folder;
  std::string prefix = "passing_ship";
};

wake::HullForm read_hull(const TomlReader& r, const toml::table& t, const std::string& prefix, double density,
                         std::initializer_list<std::string_view> allowed) {
  r.only_keys(t, prefix, allowed);
  const double length = r.required_number(t, prefix, "length_m"), beam = r.required_number(t, prefix, "beam_m");
  const double draft = r.required_number(t, prefix, "draft_m");
  const auto mass = r.number(t, prefix, "mass_kg");
  const auto cb = r.number(t, prefix, "block_coefficient");
  if (mass.has_value() == cb.has_value()) r.fail(t, prefix, "give exactly one of mass_kg and block_coefficient");
  wake::HullForm hull;
  r.checked(t, prefix, [&] {
    const double coefficient = cb ? *cb : wake::block_coefficient_from_mass(*mass, density, length, beam, draft);
    hull = wake::hull_from_block_coefficient(length, beam, draft, coefficient);
  });
  return hull;
}

WakeCase read_case(const fs::path& path) {
  const TomlReader r(path);
  const toml::table& root = r.root();
  r.only_keys(root, "", {"title", "water_depth_m", "density_kg_m3", "gravity_m_s2", "passing_ship", "moored_ship",
                         "gauges", "record", "wake", "components", "output"});
  WakeCase c;
  c.path = fs::absolute(path);
  c.title = r.text(root, "", "title").value_or("");
  c.depth = r.depth(root, "", "water_depth_m").value_or(c.depth);
  c.density = r.positive(root, "", "density_kg_m3", "kg/m^3").value_or(c.density);
  c.g = r.positive(root, "", "gravity_m_s2", "m/s^2").value_or(c.g);

  const toml::table& passing = r.required_table(root, "", "passing_ship");
  c.passing = read_hull(r, passing, "passing_ship", c.density,
                        {"length_m", "beam_m", "draft_m", "mass_kg", "block_coefficient", "speed_m_s", "track_y_m",
                         "direction_deg", "abeam_time_s"});
  c.track.speed = r.required_number(passing, "passing_ship", "speed_m_s");
  c.track.track_y = r.required_number(passing, "passing_ship", "track_y_m");
  c.track.direction_deg = r.required_number(passing, "passing_ship", "direction_deg");
  c.track.abeam_time = r.required_number(passing, "passing_ship", "abeam_time_s");
  r.checked(passing, "passing_ship", [&] { c.track.validate(); });
  if (const toml::table* moored = r.table(root, "", "moored_ship"))
    c.moored = read_hull(r, *moored, "moored_ship", c.density, {"length_m", "beam_m", "draft_m", "mass_kg", "block_coefficient"});
  const toml::node& depth_node = root.get("water_depth_m") ? *root.get("water_depth_m") : static_cast<const toml::node&>(root);
  if (!(c.depth > std::max(c.passing.draft, c.moored ? c.moored->draft : 0.0)))
    r.fail(depth_node, "water_depth_m", "must exceed the drafts of both ships");
  if (!(wake::depth_froude_number(c.track.speed, c.g, c.depth) < 1.0))
    r.fail(passing, "passing_ship.speed_m_s",
           "gives a depth Froude number U / sqrt(g h) of 1 or more: the steady wave pattern needs F_h < 1");

  for (const toml::table* g : r.tables(root, "", "gauges")) {
    r.only_keys(*g, "gauges", {"name", "x_m", "y_m"});
    Gauge gauge{r.text(*g, "gauges", "name").value_or(""), r.required_number(*g, "gauges", "x_m"),
                r.required_number(*g, "gauges", "y_m")};
    if (gauge.name.empty() || gauge.name.find_first_of(", \t") != std::string::npos)
      r.fail(*g, "gauges.name", "is required: a name without commas or spaces (it heads a CSV column)");
    c.gauges.push_back(gauge);
  }

  const toml::table& record = r.required_table(root, "", "record", "start_s, duration_s, sample_rate_hz");
  r.only_keys(record, "record", {"start_s", "duration_s", "sample_rate_hz"});
  const double start = r.number(record, "record", "start_s").value_or(0.0);
  const double duration = r.required_positive(record, "record", "duration_s", "s");
  const double rate = r.required_positive(record, "record", "sample_rate_hz", "Hz");
  if (start < 0.0) r.fail(record, "record.start_s", "must not be negative (the stepper's time starts at 0)");
  c.grid = {start, 1.0 / rate, static_cast<int>(std::floor(duration * rate + 1e-9)) + 1};
  if (c.grid.count > 200000) r.fail(record, "record", "asks for more than 200000 samples");

  if (const toml::table* w = r.table(root, "", "wake")) {
    r.only_keys(*w, "wake", {"max_frequency_hz", "max_angle_deg", "taper_deg", "points_per_oscillation"});
    const auto frequency = r.number(*w, "wake", "max_frequency_hz");
    const auto angle = r.number(*w, "wake", "max_angle_deg");
    if (frequency && angle) r.fail(*w, "wake", "give max_frequency_hz or max_angle_deg, not both");
    if (frequency) c.max_frequency = 2.0 * pi * *frequency;
    if (angle) c.wake.max_angle_deg = *angle;
    c.wake.taper_deg = r.number(*w, "wake", "taper_deg").value_or(c.wake.taper_deg);
    c.wake.points_per_oscillation = r.number(*w, "wake", "points_per_oscillation").value_or(c.wake.points_per_oscillation);
    if (c.max_frequency) {
      r.checked(*w, "wake", [&] {
        c.wake.max_angle_deg = wake::steady_wave_angle(*c.max_frequency, c.track.speed, c.g, c.depth) * 180.0 / pi;
      });
      if (c.wake.taper_deg >= c.wake.max_angle_deg)
        r.fail(*w, "wake.taper_deg", "must be below the largest angle kept (" + std::to_string(c.wake.max_angle_deg) + " deg)");
    }
    r.checked(*w, "wake", [&] { c.wake.validate(); });
  }
  if (const toml::table* comp = r.table(root, "", "components")) {
    r.only_keys(*comp, "components", {"minimum_relative_amplitude", "ramp_s"});
    c.components.minimum_relative_amplitude =
        r.number(*comp, "components", "minimum_relative_amplitude").value_or(c.components.minimum_relative_amplitude);
    c.ramp = r.number(*comp, "components", "ramp_s").value_or(0.0);
    if (c.ramp < 0.0) r.fail(*comp, "components.ramp_s", "must not be negative");
    r.checked(*comp, "components", [&] { c.components.validate(); });
  }
  c.folder = c.path.parent_path() / "results";
  if (const toml::table* out = r.table(root, "", "output")) {
    r.only_keys(*out, "output", {"folder", "prefix"});
    if (auto folder = r.text(*out, "output", "folder")) c.folder = c.path.parent_path() / *folder;
    c.prefix = r.text(*out, "output", "prefix").value_or(c.prefix);
  }
  return c;
}

// The one-sided DFT amplitude (m) of a series with its mean removed, bins 0 .. n/2
// (experiments/spectral.hpp).
std::vector<double> amplitude_spectrum(const std::vector<double>& series) {
  Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(series.data(), static_cast<Eigen::Index>(series.size()));
  x.array() -= x.mean();
  return experiments::amplitude_spectrum(x);
}

struct Arguments {
  std::string file;
  std::string output;
  bool quiet = false;
  bool json = false;
};

void run_wake(const Arguments& args) {
  const auto clock_start = std::chrono::steady_clock::now();
  WakeCase c = read_case(args.file);
  const fs::path folder = args.output.empty() ? c.folder : fs::path(args.output);
  fs::create_directories(folder);

  // Points that see the wake: the gauges and the origin of the ship passed.
  std::vector<Gauge> points = c.gauges;
  points.push_back({"origin", 0.0, 0.0});
  // The ship-frame extent those points sweep in the record (linear in t: its ends bound it).
  for (const Gauge& p : points) {
    for (double t : {c.grid.time(0), c.grid.time(c.grid.count - 1)}) {
      const Eigen::Vector2d local = c.track.to_ship_frame(p.x, p.y, t);
      c.wake.max_x = std::max(c.wake.max_x, std::abs(local.x()));
      c.wake.max_y = std::max(c.wake.max_y, std::abs(local.y()));
    }
  }
  const wake::KelvinWake pattern(c.passing, c.track.speed, c.g, c.depth, c.wake);
  std::vector<std::vector<double>> series;
  for (const Gauge& p : points) series.push_back(wake::elevation_series(pattern, c.track, p.x, p.y, c.grid));
  const wake::DirectionalDecomposition split =
      wake::directional_components(series.back(), c.grid, c.track, 0.0, 0.0, c.g, c.depth, c.components);
  std::vector<wake::SuctionForce> suction;
  if (c.moored) {
    const wake::SuctionModel model(c.passing, *c.moored, c.density, c.depth);
    suction = wake::suction_series(model, c.track, c.grid);
  }

  const fs::path gauges_csv = folder / (c.prefix + "_gauges.csv"), spectrum_csv = folder / (c.prefix + "_spectrum.csv");
  const fs::path components_toml = folder / (c.prefix + "_components.toml");
  const fs::path free_waves_csv = folder / (c.prefix + "_free_waves.csv"), suction_csv = folder / (c.prefix + "_suction.csv");
  const fs::path plot_svg = folder / (c.prefix + "_wake.svg");
  std::vector<fs::path> written{gauges_csv, spectrum_csv, components_toml, free_waves_csv};

  write_file_atomically(gauges_csv, [&](std::ostream& out) {
    out << "# " << c.title << ": wave elevation (m) of the passing ship's Kelvin wake (hydrobem wake)\nt_s";
    for (const Gauge& p : points) out << ',' << p.name << "_m";
    out << '\n' << std::setprecision(10);
    for (int i = 0; i < c.grid.count; ++i) {
      out << c.grid.time(i);
      for (const auto& s : series) out << ',' << s[i];
      out << '\n';
    }
  });
  std::vector<std::vector<double>> spectra;
  for (const auto& s : series) spectra.push_back(amplitude_spectrum(s));
  const double bin_hz = 1.0 / (c.grid.count * c.grid.step);
  write_file_atomically(spectrum_csv, [&](std::ostream& out) {
    out << "# one-sided DFT amplitude (m) of each series, mean removed\nf_Hz";
    for (const Gauge& p : points) out << ',' << p.name << "_m";
    out << '\n' << std::setprecision(10);
    for (std::size_t m = 0; m < spectra.front().size(); ++m) {
      out << m * bin_hz;
      for (const auto& s : spectra) out << ',' << s[m];
      out << '\n';
    }
  });
  write_file_atomically(components_toml, [&](std::ostream& out) {
    out << "# " << c.title << "\n# The passing ship's wake at the origin of the ship it passes, as plane waves each from its own\n"
        << "# direction (hydrobem wake; wake/passing_track.hpp). Valid from t = " << c.grid.time(0) << " s to "
        << c.grid.time(c.grid.count - 1) << " s (the decomposition repeats with the record's length).\n"
        << "# " << split.components.size() << " components hold " << 100.0 * split.kept_variance_fraction
        << " % of the record's variance; the tables must cover their headings. Paste into a simulation file.\n"
        << "[waves]\ntype = \"components\"\nramp = " << c.ramp << "\n" << std::setprecision(10);
    for (const auto& w : split.components)
      out << "\n[[waves.component]]\namplitude = " << w.amplitude << "\nomega = " << w.omega << "\nheading = " << w.heading_deg
          << "\nphase_deg = " << w.phase * 180.0 / pi << "\n";
  });
  write_file_atomically(free_waves_csv, [&](std::ostream& out) {
    out << "# the pattern's free waves in the passing ship's frame: eta = Re sum A e^{i k (x cos + y sin)} weight\n"
        << "theta_deg,k_rad_m,omega_rad_s,abs_A_m_rad,arg_A_deg,weight_rad\n" << std::setprecision(10);
    for (const auto& w : pattern.free_waves())
      out << w.theta * 180.0 / pi << ',' << w.wave_number << ',' << w.omega << ',' << std::abs(w.amplitude) << ','
          << std::arg(w.amplitude) * 180.0 / pi << ',' << w.weight << '\n';
  });
  if (c.moored) {
    written.push_back(suction_csv);
    write_file_atomically(suction_csv, [&](std::ostream& out) {
      out << "# slender-body suction of the passing ship on the ship passed (N, N m about its midship)\nt,F1,F2,F3,F4,F5,F6\n"
          << std::setprecision(10);
      for (int i = 0; i < c.grid.count; ++i)
        out << c.grid.time(i) << ',' << suction[i].surge << ',' << suction[i].sway << ",0,0,0," << suction[i].yaw << '\n';
    });
  }

  // The figure: series, spectra, frequency-direction, suction.
  std::vector<double> times(static_cast<std::size_t>(c.grid.count)), hz;
  for (int i = 0; i < c.grid.count; ++i) times[i] = c.grid.time(i);
  for (std::size_t m = 0; m < spectra.front().size(); ++m) hz.push_back(m * bin_hz);
  rao::PlotPanel elevation{"Wave elevation", "t (s)", "eta (m)", {}}, spectrum{"Amplitude spectrum", "f (Hz)", "|eta| (m)", {}};
  for (std::size_t p = 0; p < points.size(); ++p) {
    elevation.curves.push_back({points[p].name, times, series[p], points[p].name == "origin"});
    spectrum.curves.push_back({points[p].name, hz, spectra[p], points[p].name == "origin"});
  }
  rao::PlotPanel headings{"Components at the origin", "f (Hz)", "heading (deg)", {}};
  rao::PlotCurve heading_curve{"beta = gamma + theta", {}, {}, false};
  for (const auto& w : split.components) {
    heading_curve.x.push_back(w.omega / (2.0 * pi));
    heading_curve.y.push_back(w.heading_deg);
  }
  headings.curves.push_back(heading_curve);
  rao::PlotFigure figure{c.title.empty() ? "Passing ship" : c.title, {elevation, spectrum, headings}, 2};
  if (c.moored) {
    rao::PlotPanel forces{"Suction on the ship passed", "t (s)", "N, N m", {}};
    std::vector<double> surge, sway, yaw;
    for (const auto& f : suction) {
      surge.push_back(f.surge);
      sway.push_back(f.sway);
      yaw.push_back(f.yaw);
    }
    forces.curves = {{"surge (N)", times, surge, false}, {"sway (N)", times, sway, false}, {"yaw (N m)", times, yaw, true}};
    figure.panels.push_back(forces);
  }
  rao::write_svg(figure, plot_svg);
  written.push_back(plot_svg);

  // Summary.
  const double froude = wake::depth_froude_number(c.track.speed, c.g, c.depth);
  const double wedge = wake::wedge_half_angle(froude) * 180.0 / pi;
  const double transverse = 2.0 * pi / wake::steady_wave_number(0.0, c.track.speed, c.g, c.depth);
  double heading_min = 360.0, heading_max = 0.0;
  for (const auto& w : split.components) {
    heading_min = std::min(heading_min, w.heading_deg);
    heading_max = std::max(heading_max, w.heading_deg);
  }
  double peak_sway = 0.0, peak_surge = 0.0, peak_yaw = 0.0;
  for (const auto& f : suction) {
    peak_sway = std::max(peak_sway, std::abs(f.sway));
    peak_surge = std::max(peak_surge, std::abs(f.surge));
    peak_yaw = std::max(peak_yaw, std::abs(f.yaw));
  }
  std::vector<std::string> warnings;
  if (split.no_free_wave_variance_fraction > 0.05)
    warnings.push_back(std::to_string(100.0 * split.no_free_wave_variance_fraction) +
                       " % of the origin's variance lies below the slowest steady wave (" +
                       std::to_string(split.slowest_free_wave_omega) + " rad/s) and has no direction: lengthen the record");
  for (const auto& w : warnings) print_warning(w);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  std::vector<std::string> files;
  for (const auto& f : written) files.push_back(f.string());
  if (args.json) {
    print_json({{"file", args.file},
                {"depth_froude_number", froude},
                {"wedge_half_angle_deg", wedge},
                {"transverse_wavelength_m", transverse},
                {"max_angle_deg", c.wake.max_angle_deg},
                {"free_waves", pattern.free_waves().size()},
                {"components", split.components.size()},
                {"component_heading_range_deg", {heading_min, heading_max}},
                {"kept_variance_fraction", split.kept_variance_fraction},
                {"peak_suction", {{"surge_N", peak_surge}, {"sway_N", peak_sway}, {"yaw_N_m", peak_yaw}}},
                {"files", files},
                {"warnings", warnings},
                {"wall_time_s", seconds}});
    return;
  }
  if (args.quiet) return;
  std::cout << "passing ship: U = " << c.track.speed << " m/s, F_h = " << froude << ", wedge half-angle " << wedge
            << " deg, transverse waves " << transverse << " m long\n"
            << "wake: " << pattern.free_waves().size() << " plane waves up to " << c.wake.max_angle_deg << " deg from the track\n"
            << "origin: " << split.components.size() << " components, headings " << heading_min << " to " << heading_max
            << " deg, " << 100.0 * split.kept_variance_fraction << " % of the variance\n";
  if (c.moored)
    std::cout << "suction peaks: surge " << peak_surge << " N, sway " << peak_sway << " N, yaw " << peak_yaw << " N m\n";
  for (const auto& f : files) std::cout << "wrote " << f << "\n";
  std::cout << "in " << seconds << " s\n";
}

void add_wake_command(CLI::App& app) {
  static Arguments args;
  auto* cmd = app.add_subcommand("wake", "Kelvin wake and suction force of a passing ship (gauge series, components, forces)");
  cmd->add_option("file", args.file, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args.output, "Output folder (default: [output] folder next to the case file)");
  cmd->add_flag("--quiet", args.quiet, "Print nothing but warnings and errors");
  cmd->add_flag("--json", args.json, "Print one JSON summary on stdout");
  cmd->callback([] { run_wake(args); });
}

const RegisterCommand registration{"wake", 65, &add_wake_command};

}  // namespace
}  // namespace hydrobem::app
