// experiment.toml of an experiment folder (experiments/experiment_folder.hpp).
#include "experiments/experiment_folder.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/toml_reader.hpp"

namespace hydrobem::experiments {
namespace {

// Stems of the known keys: everything before the unit ("water_depth" of "water_depth_m",
// "gyration_radii" of "gyration_radii_m", "speed" of "speed_m_s").
std::size_t stem_length(std::string_view key) {
  for (std::string_view unit : {"_kg_m3", "_m_s2", "_m_s", "_kg", "_deg", "_m", "_s"})
    if (key.ends_with(unit)) return key.size() - unit.size();
  return key.size();
}

// Unknown keys are allowed (the spec), but a known key with another unit is refused: a key whose
// stem is the stem of a known key ("mass" of "mass_kg") and that is not the known key.
void check_units(const TomlReader& r, const toml::table& table, const std::string& prefix,
                 std::initializer_list<std::string_view> known) {
  for (const auto& [key, value] : table) {
    const std::string name(key.str());
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    for (std::string_view expected : known) {
      const std::string_view stem = expected.substr(0, stem_length(expected));
      if (name.size() > stem.size() && name.starts_with(stem) && name[stem.size()] == '_')
        r.fail(value, TomlReader::dotted(prefix, name), "wrong unit name: expected '" + std::string(expected) + "'");
    }
  }
}

// A required [x, y, z] (m).
Eigen::Vector3d required_vector3(const TomlReader& r, const toml::table& t, const std::string& prefix,
                                 std::string_view key) {
  if (auto v = r.vector<3>(t, prefix, key)) return *v;
  r.fail(t, TomlReader::dotted(prefix, key), "is required");
}

}  // namespace

const Gauge& Experiment::gauge(const std::string& gauge_name) const {
  for (const Gauge& g : gauges)
    if (g.name == gauge_name) return g;
  throw InputError((folder / "experiment.toml").string(), 0, "gauges", "no [[gauges]] entry named '" + gauge_name + "'");
}

Experiment load_experiment(const std::filesystem::path& folder) {
  const std::filesystem::path file = folder / "experiment.toml";
  if (!std::filesystem::is_regular_file(file)) throw InputError(file.string(), 0, "", "no experiment.toml in this folder");
  const TomlReader r(std::filesystem::absolute(file));
  const toml::table& root = r.root();
  Experiment e;
  e.folder = std::filesystem::absolute(folder);
  check_units(r, root, "", {"water_depth_m", "density_kg_m3", "gravity_m_s2"});
  e.name = r.text(root, "", "name").value_or(folder.filename().string());
  if (!root.get("water_depth_m")) r.fail(root, "water_depth_m", "is required (metres, or \"infinite\")");
  e.depth = *r.depth(root, "", "water_depth_m");
  e.rho = r.required_positive(root, "", "density_kg_m3", "kg/m^3");
  e.g = r.required_positive(root, "", "gravity_m_s2", "m/s^2");

  const toml::table& ship = r.required_table(root, "", "ship");
  check_units(r, ship, "ship", {"mass_kg", "cog_m", "gyration_radii_m", "length_m", "beam_m", "draft_m"});
  if (ship.get("run")) e.ship.run_file = r.existing_file(ship, "ship", "run");
  if (auto prefix = r.relative_path(ship, "ship", "tables")) {
    e.ship.tables_prefix = *prefix;
    if (!std::filesystem::is_regular_file(e.ship.tables_prefix->string() + ".1"))
      r.fail(*ship.get("tables"), "ship.tables", "no WAMIT table " + e.ship.tables_prefix->string() + ".1");
  }
  if (!e.ship.run_file && !e.ship.tables_prefix)
    r.fail(ship, "ship", "needs `run` (a hydrobem run file) or `tables` (a WAMIT-format tables prefix)");
  e.ship.mass = r.required_positive(ship, "ship", "mass_kg", "kg");
  e.ship.center_of_gravity = required_vector3(r, ship, "ship", "cog_m");
  e.ship.gyration_radii = required_vector3(r, ship, "ship", "gyration_radii_m");
  for (auto [key, value] : {std::pair{"length_m", &e.ship.length}, std::pair{"beam_m", &e.ship.beam}, std::pair{"draft_m", &e.ship.draft}})
    *value = r.positive(ship, "ship", key, "m");
  for (Eigen::Index i = 0; i < 3; ++i)
    if (!(e.ship.gyration_radii[i] > 0.0)) r.fail(*ship.get("gyration_radii_m"), "ship.gyration_radii_m", "each radius must be > 0 m");

  for (const toml::table* t : r.tables(root, "", "gauges")) {
    check_units(r, *t, "gauges", {"x_m", "y_m"});
    Gauge g{r.required_text(*t, "gauges", "name"), r.required_number(*t, "gauges", "x_m"),
            r.required_number(*t, "gauges", "y_m")};
    for (const Gauge& other : e.gauges)
      if (other.name == g.name) r.fail(*t, "gauges.name", "gauge '" + g.name + "' is listed twice");
    e.gauges.push_back(g);
  }

  if (const toml::table* passing = r.table(root, "", "passing_ship")) {
    const toml::table& t = *passing;
    check_units(r, t, "passing_ship", {"length_m", "beam_m", "draft_m", "speed_m_s", "track_y_m", "direction_deg", "abeam_time_s"});
    PassingShip p;
    p.length = r.required_positive(t, "passing_ship", "length_m", "m");
    p.beam = r.required_positive(t, "passing_ship", "beam_m", "m");
    p.draft = r.required_positive(t, "passing_ship", "draft_m", "m");
    p.speed = r.required_positive(t, "passing_ship", "speed_m_s", "m/s");
    p.track_y = r.required_number(t, "passing_ship", "track_y_m");
    p.direction_deg = r.required_number(t, "passing_ship", "direction_deg");
    p.abeam_time = r.number(t, "passing_ship", "abeam_time_s");
    e.passing_ship = p;
  }

  auto check_gauges = [&](const Record& record) {
    for (const auto& [gauge_name, values] : record.gauges) {
      bool known = false;
      for (const Gauge& g : e.gauges) known = known || g.name == gauge_name;
      if (!known)
        e.warnings.push_back(record.file.string() + ": gauge column " + gauge_name + "_m has no [[gauges]] entry (its position is unknown)");
    }
  };
  for (const toml::table* t : r.tables(root, "", "decay")) {
    DecayTest test;
    const std::string mode = r.required_text(*t, "decay", "mode");
    test.mode = *r.choice(*t, "decay", "mode", &mode_from_string);
    test.record = read_record(r.existing_file(*t, "decay", "file"), e.warnings);
    if (!test.record.has(test.mode))
      r.fail(*t->get("file"), "decay.file", "the record has no " + column_name(test.mode) + " column for this " + mode + " decay");
    check_gauges(test.record);
    e.decay.push_back(std::move(test));
  }
  for (const toml::table* t : r.tables(root, "", "runs")) {
    check_units(r, *t, "runs", {"heading_deg"});
    Run run;
    run.heading_deg = r.number(*t, "runs", "heading_deg");
    run.record = read_record(r.existing_file(*t, "runs", "file"), e.warnings);
    check_gauges(run.record);
    e.runs.push_back(std::move(run));
  }
  return e;
}

void ShipDescription::take_missing_dimensions(double l, double b, double t, const std::string& source) {
  if ((length && beam && draft) || !(l > 0.0 && b > 0.0 && t > 0.0)) return;
  if (!length) length = l;
  if (!beam) beam = b;
  if (!draft) draft = t;
  dimensions_source = source;
}

}  // namespace hydrobem::experiments
