#pragma once
// The experiment folder of measured data, exactly as ../shared/spec/measured-data.md fixes it:
//
//   my-experiment/experiment.toml   metadata: water, ship, gauges, passing ship, decay tests, runs
//   my-experiment/decay/*.csv       free-decay records, one test a file
//   my-experiment/runs/*.csv        wave-induced records, one repeat a file
//
// CSV records: first line the column names, first column `t_s` (s, strictly increasing); wave
// gauges `<gauge>_m` (free-surface elevation, m); motions about the ship's reference point
// `surge_m`, `sway_m`, `heave_m`, `roll_deg`, `pitch_deg`, `yaw_deg`; comma separated, '.' as
// decimal point, '#' starts a comment line.
//
// In memory everything is SI: motions in m and rad (the file's degrees are converted once, here),
// positions in ship coordinates (x forward, y port, z up, origin on the waterplane).
//
// Refused with an InputError naming the file, the line and the column (or the key): a missing
// required key, a wrong unit name (a key or column whose name is a known one with another unit,
// e.g. `mass_g` or `roll_rad`), a non-numeric or empty cell, a time column that is not strictly
// increasing, a NaN or infinite value, a record with no data, a file named but absent. Returned as
// warnings (data, never printed here): non-uniform sampling (the record is then resampled to its
// mean step by linear interpolation, and the warning says so), columns that are neither gauges
// nor motions (ignored), gauge columns with no [[gauges]] entry.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hydrobem::experiments {

// The six rigid-body modes, in the order of rao/hydro_database.hpp (0..5).
enum class Mode { Surge = 0, Sway, Heave, Roll, Pitch, Yaw };
std::string to_string(Mode mode);              // "surge" ... "yaw"
Mode mode_from_string(const std::string& text);  // throws InputError naming the allowed names
int index(Mode mode);                          // 0..5
Mode mode_at(int index);                       // inverse of index()
bool is_rotation(Mode mode);                   // roll, pitch, yaw
std::string column_name(Mode mode);            // "surge_m" ... "roll_deg" ...
std::string si_unit(Mode mode);                // "m" or "rad"

// A record on a uniform time grid t_k = start + k step.
struct Record {
  std::filesystem::path file;
  double start = 0.0;                         // s
  double step = 0.0;                          // s
  std::size_t samples = 0;
  std::map<std::string, Eigen::VectorXd> gauges;       // name (without "_m") -> elevation (m)
  std::array<std::optional<Eigen::VectorXd>, 6> motions;  // per mode, m or rad

  Eigen::VectorXd time() const;
  bool has(Mode mode) const { return motions[static_cast<std::size_t>(index(mode))].has_value(); }
  // Throws InputError naming the file when the record has no such column.
  const Eigen::VectorXd& motion(Mode mode) const;
  const Eigen::VectorXd& gauge(const std::string& name) const;
};

// Reads one CSV record with every check above; warnings are appended to `warnings`.
Record read_record(const std::filesystem::path& file, std::vector<std::string>& warnings);

struct Gauge {
  std::string name;
  double x = 0.0, y = 0.0;  // m, ship coordinates
};

struct PassingShip {
  double length = 0.0, beam = 0.0, draft = 0.0;  // m
  double speed = 0.0;                            // m/s
  double track_y = 0.0;                          // m: its track is the line y = track_y
  double direction_deg = 0.0;                    // direction of travel, CCW from +x
  std::optional<double> abeam_time;              // s: when its midship passes x = 0
};

// The measured body. Radii of gyration are about the centre of gravity (roll, pitch, yaw).
struct ShipDescription {
  std::optional<std::filesystem::path> run_file;       // absolute: a hydrobem run file
  std::optional<std::filesystem::path> tables_prefix;  // absolute: WAMIT-format tables prefix
  double mass = 0.0;                                   // kg
  Eigen::Vector3d center_of_gravity = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d gyration_radii = Eigen::Vector3d::Zero();     // m, about the COG
  // Main dimensions (optional keys length_m, beam_m, draft_m beyond the spec's, which allows
  // extra keys): the passing-ship suction needs the hull's size.
  std::optional<double> length, beam, draft;                    // m
  // Where length, beam and draft came from when [ship] does not state them (the caller fills
  // them, e.g. from the run file's mesh: `hydrobem diagnose`, run::run_file_main_dimensions);
  // empty when stated.
  std::string dimensions_source;
  // Fills the main dimensions [ship] left out with these (m, all > 0), `source` saying where they
  // came from; nothing when all three are stated or a value is not positive.
  void take_missing_dimensions(double l, double b, double t, const std::string& source);
};

struct DecayTest {
  Mode mode = Mode::Roll;
  Record record;
};

struct Run {
  std::optional<double> heading_deg;  // nominal incidence (propagation direction, CCW from +x)
  Record record;
};

struct Experiment {
  std::filesystem::path folder;
  std::string name;
  double depth = 0.0;   // m; infinity = deep water
  double rho = 1000.0;  // kg/m^3
  double g = 9.81;      // m/s^2
  ShipDescription ship;
  std::vector<Gauge> gauges;
  std::optional<PassingShip> passing_ship;
  std::vector<DecayTest> decay;
  std::vector<Run> runs;
  std::vector<std::string> warnings;

  // Throws InputError naming experiment.toml when there is no [[gauges]] entry of that name.
  const Gauge& gauge(const std::string& name) const;
};

// Loads `folder`/experiment.toml and every record it names.
Experiment load_experiment(const std::filesystem::path& folder);

}  // namespace hydrobem::experiments
