// The synthesis file of `hydrobem synthesize SPEC.toml` (diagnosis/synthesize.hpp). Every key is
// checked (unknown keys are errors), paths are relative to the file's folder, and an error names
// the file, the line and the key:
//
//   name = "roll-damping"                 # optional: the experiment's name (default: the output folder's)
//   [model]                               # the nominal ship: an experiment folder's ...
//   experiment = "../esso/experiment"     #   its tables, depth, water, mass, gauges, passing ship
//   # ... or tables and mass properties:
//   tables = "tables/fpso"                #   WAMIT-format prefix (ULEN = 1)
//   water_depth_m = "infinite"            #   or metres (must be the tables' depth)
//   density_kg_m3 = 1025.0
//   gravity_m_s2 = 9.80665
//   mass_kg = 9.0e7
//   cog_m = [0.0, 0.0, -1.0]
//   gyration_radii_m = [16.3, 54.0, 54.0] #   about the COG
//   restoring_vcg_m = -1.0                #   optional: the VCG the .hst was made with
//   length_m = 200.0                      # optional either way: main dimensions (the suction needs them)
//   beam_m = 44.0
//   draft_m = 12.0
//   [[gauges]]                            # name, x_m, y_m (replace the experiment's)
//   [passing_ship]                        # length_m, beam_m, draft_m, speed_m_s, track_y_m, direction_deg,
//                                         # abeam_time_s; block_coefficient or mass_kg (default Cb 4/9);
//                                         # speed_spread_m_s, track_spread_m (per-repeat jitter)
//   [waves]                               # kind = "spectrum" | "wave_groups" | "passing_ship", heading_deg;
//                                         # spectrum = "jonswap" | "pierson_moskowitz", significant_height_m,
//                                         # peak_period_s, gamma, omega_min_rad_s, omega_max_rad_s,
//                                         # component_count; group_omega_rad_s, group_bandwidth_rad_s,
//                                         # group_components
//   [[effects]]                           # cause = "...", then its parameters by name (cause.hpp)
//   [noise]                               # gauge_fraction, motion_fraction
//   [output]                              # folder (required), repeats, duration_s, sample_rate_hz,
//                                         # time_step_s, warm_up_s, seed, decay_tests,
//                                         # method = "time_domain" (default) | "exact_frequency"
//                                         # (diagnosis/exact_synthesis.hpp: spectrum waves only)
#include <functional>
#include <optional>
#include <string>

#include "core/toml_reader.hpp"
#include "diagnosis/synthesize.hpp"
#include "rao/wamit_reader.hpp"
#include "wake/hull_form.hpp"

namespace hydrobem::diagnosis {
namespace {

ShipModel model_from_tables(const TomlReader& r, const toml::table& m, SynthesisSpec& spec) {
  const std::filesystem::path prefix = *r.relative_path(m, "model", "tables");
  if (!std::filesystem::is_regular_file(prefix.string() + ".1")) r.fail(*m.get("tables"), "model.tables", "no WAMIT table " + prefix.string() + ".1");
  if (!m.get("water_depth_m")) r.fail(m, "model.water_depth_m", "is required (metres, or \"infinite\")");
  spec.depth = *r.depth(m, "model", "water_depth_m");
  const double rho = r.required_positive(m, "model", "density_kg_m3", "kg/m^3");
  const double g = r.required_positive(m, "model", "gravity_m_s2", "m/s^2");
  rao::HydroDatabase table;
  r.checked(*m.get("tables"), "model.tables", [&] { table = rao::read_wamit_tables(prefix, rao::WamitScaling{rho, g, 1.0}); });
  table.depth = spec.depth;
  ShipModel ship;
  r.checked(*m.get("tables"), "model.tables", [&] { ship.hydrodynamics = prepare_hydrodynamics(std::move(table), prefix.string()); });
  ship.mass.mass = r.required_positive(m, "model", "mass_kg", "kg");
  const auto cog = r.vector<3>(m, "model", "cog_m"), radii = r.vector<3>(m, "model", "gyration_radii_m");
  if (!cog) r.fail(m, "model.cog_m", "is required");
  if (!radii) r.fail(m, "model.gyration_radii_m", "is required");
  ship.mass.center_of_gravity = *cog;
  ship.mass.gyration_radii = *radii;
  ship.restoring_vcg = r.number(m, "model", "restoring_vcg_m");
  r.checked(m, "model", [&] { ship.mass.validate(); });
  return ship;
}

void read_model(const TomlReader& r, SynthesisSpec& spec) {
  const toml::table& m = r.required_table(r.root(), "", "model", "(experiment = FOLDER, or tables and mass properties)");
  if (m.get("experiment")) {
    r.only_keys(m, "model", {"experiment", "length_m", "beam_m", "draft_m"});
    const std::filesystem::path folder = *r.relative_path(m, "model", "experiment");
    Experiment e;
    r.checked(*m.get("experiment"), "model.experiment", [&] {
      e = load_experiment(folder);
      spec.ship = ship_model_from_experiment(e);
    });
    spec.depth = e.depth;
    if (spec.gauges.empty()) spec.gauges = e.gauges;
    if (!spec.passing_ship) spec.passing_ship = e.passing_ship;
    spec.ship_length = e.ship.length, spec.ship_beam = e.ship.beam, spec.ship_draft = e.ship.draft;
  } else if (m.get("tables")) {
    r.only_keys(m, "model", {"tables", "water_depth_m", "density_kg_m3", "gravity_m_s2", "mass_kg", "cog_m", "gyration_radii_m",
                             "restoring_vcg_m", "length_m", "beam_m", "draft_m"});
    spec.ship = model_from_tables(r, m, spec);
  } else {
    r.fail(m, "model", "needs `experiment` (an experiment folder) or `tables` (a WAMIT-format prefix) with mass properties");
  }
  for (auto [key, value] : {std::pair{"length_m", &spec.ship_length}, std::pair{"beam_m", &spec.ship_beam}, std::pair{"draft_m", &spec.ship_draft}})
    if (auto given = r.positive(m, "model", key, "m")) *value = given;
}

void read_gauges(const TomlReader& r, SynthesisSpec& spec) {
  const std::vector<const toml::table*> gauges = r.tables(r.root(), "", "gauges");
  if (gauges.empty()) return;
  spec.gauges.clear();
  for (const toml::table* t : gauges) {
    r.only_keys(*t, "gauges", {"name", "x_m", "y_m"});
    spec.gauges.push_back({r.required_text(*t, "gauges", "name"), r.required_number(*t, "gauges", "x_m"), r.required_number(*t, "gauges", "y_m")});
  }
}

// The passing ship; its mass_kg (when given instead of block_coefficient) is returned, to be
// turned into a block coefficient once the model's density is known.
std::optional<double> read_passing_ship(const TomlReader& r, SynthesisSpec& spec) {
  const toml::table* t = r.table(r.root(), "", "passing_ship");
  if (!t) return std::nullopt;
  r.only_keys(*t, "passing_ship", {"length_m", "beam_m", "draft_m", "speed_m_s", "track_y_m", "direction_deg", "abeam_time_s",
                                   "block_coefficient", "mass_kg", "speed_spread_m_s", "track_spread_m"});
  PassingShip p;
  p.length = r.required_positive(*t, "passing_ship", "length_m", "m");
  p.beam = r.required_positive(*t, "passing_ship", "beam_m", "m");
  p.draft = r.required_positive(*t, "passing_ship", "draft_m", "m");
  p.speed = r.required_positive(*t, "passing_ship", "speed_m_s", "m/s");
  p.track_y = r.required_number(*t, "passing_ship", "track_y_m");
  p.direction_deg = r.required_number(*t, "passing_ship", "direction_deg");
  p.abeam_time = r.number(*t, "passing_ship", "abeam_time_s");
  spec.passing_ship = p;
  const auto cb = r.number(*t, "passing_ship", "block_coefficient");
  const auto mass = r.positive(*t, "passing_ship", "mass_kg", "kg");
  if (cb && mass) r.fail(*t, "passing_ship", "give block_coefficient or mass_kg, not both");
  if (cb) spec.passing_block_coefficient = *cb;
  spec.speed_spread = r.number(*t, "passing_ship", "speed_spread_m_s").value_or(0.0);
  spec.track_spread = r.number(*t, "passing_ship", "track_spread_m").value_or(0.0);
  return mass;
}

int integer_count(const TomlReader& r, const toml::table& t, std::string_view prefix, std::string_view key, int fallback) {
  const auto n = r.count(t, prefix, key);
  return n ? static_cast<int>(*n) : fallback;
}

void read_waves(const TomlReader& r, SynthesisSpec& spec) {
  const toml::table& t = r.required_table(r.root(), "", "waves");
  r.only_keys(t, "waves", {"kind", "heading_deg", "spectrum", "significant_height_m", "peak_period_s", "gamma", "omega_min_rad_s",
                           "omega_max_rad_s", "component_count", "group_omega_rad_s", "group_bandwidth_rad_s", "group_components"});
  SyntheticWaves& w = spec.waves;
  if (!t.get("kind")) r.fail(t, "waves.kind", "is required (spectrum, wave_groups or passing_ship)");
  w.kind = *r.choice(t, "waves", "kind", &synthetic_wave_kind_from_string);
  w.spectrum.heading_deg = r.number(t, "waves", "heading_deg").value_or(0.0);
  if (w.kind != SyntheticWaveKind::PassingShip && !t.get("heading_deg")) r.fail(t, "waves.heading_deg", "is required (deg, direction of propagation)");
  if (auto kind = r.choice(t, "waves", "spectrum", &timedomain::spectrum_kind_from_string)) w.spectrum.kind = *kind;
  w.spectrum.significant_height = r.number(t, "waves", "significant_height_m").value_or(w.spectrum.significant_height);
  w.spectrum.peak_period = r.number(t, "waves", "peak_period_s").value_or(w.spectrum.peak_period);
  w.spectrum.gamma = r.number(t, "waves", "gamma").value_or(w.spectrum.kind == timedomain::SpectrumKind::PiersonMoskowitz ? 1.0 : w.spectrum.gamma);
  w.spectrum.omega_min = r.number(t, "waves", "omega_min_rad_s").value_or(0.0);
  w.spectrum.omega_max = r.number(t, "waves", "omega_max_rad_s").value_or(0.0);
  w.spectrum.component_count = integer_count(r, t, "waves", "component_count", w.spectrum.component_count);
  w.group_omega = r.number(t, "waves", "group_omega_rad_s").value_or(0.0);
  w.group_bandwidth = r.number(t, "waves", "group_bandwidth_rad_s").value_or(0.0);
  w.group_components = integer_count(r, t, "waves", "group_components", w.group_components);
  if (w.kind == SyntheticWaveKind::WaveGroups) w.significant_height = r.number(t, "waves", "significant_height_m").value_or(0.0);
}

void read_effects(const TomlReader& r, SynthesisSpec& spec) {
  for (const toml::table* t : r.tables(r.root(), "", "effects")) {
    if (!t->get("cause")) r.fail(*t, "effects.cause", "is required");
    Effect effect;
    effect.cause = *r.choice(*t, "effects", "cause", &cause_from_string);
    const std::string prefix = to_string(effect.cause);
    for (const auto& [key, node] : *t) {
      const std::string name(key.str());
      if (name == "cause") continue;
      bool known = false;
      std::string names;
      for (const CauseParameter& p : cause_parameters(effect.cause)) {
        known = known || p.name == name;
        names += (names.empty() ? "" : ", ") + p.name;
      }
      if (!known) r.fail(node, TomlReader::dotted("effects", name), "not a parameter of " + prefix + " (its parameters: " + (names.empty() ? "none" : names) + ")");
      effect.parameters[name] = r.number_of(node, TomlReader::dotted("effects", name));
    }
    spec.hidden.push_back(effect);
  }
}

void read_noise(const TomlReader& r, SynthesisSpec& spec) {
  const toml::table* t = r.table(r.root(), "", "noise");
  if (!t) return;
  r.only_keys(*t, "noise", {"gauge_fraction", "motion_fraction"});
  spec.noise.gauge_fraction = r.number(*t, "noise", "gauge_fraction").value_or(0.0);
  spec.noise.motion_fraction = r.number(*t, "noise", "motion_fraction").value_or(0.0);
}

std::filesystem::path read_output(const TomlReader& r, SynthesisSpec& spec) {
  const toml::table& t = r.required_table(r.root(), "", "output", "(folder = where the experiment is written)");
  r.only_keys(t, "output", {"folder", "repeats", "duration_s", "sample_rate_hz", "time_step_s", "warm_up_s", "seed", "decay_tests", "method"});
  const auto folder = r.relative_path(t, "output", "folder");
  if (!folder) r.fail(t, "output.folder", "is required");
  spec.repeats = integer_count(r, t, "output", "repeats", spec.repeats);
  spec.duration = r.number(t, "output", "duration_s").value_or(spec.duration);
  spec.sample_rate = r.number(t, "output", "sample_rate_hz").value_or(spec.sample_rate);
  spec.time_step = r.number(t, "output", "time_step_s").value_or(0.0);
  spec.warm_up = r.number(t, "output", "warm_up_s");
  if (auto seed = r.integer(t, "output", "seed")) {
    if (*seed < 0) r.fail(*t.get("seed"), "output.seed", "must be >= 0");
    spec.seed = static_cast<std::uint64_t>(*seed);
  }
  spec.decay_tests = r.boolean(t, "output", "decay_tests").value_or(false);
  return std::filesystem::absolute(*folder).lexically_normal();
}

// The node and dotted key of a validation field ("waves.peak_period", "viscous_roll_damping.b44_linear"):
// the key of that section whose name is the field or the field and a unit ("peak_period_s").
std::pair<const toml::node*, std::string> locate(const TomlReader& r, std::string field) {
  const toml::table& root = r.root();
  if (field == "water_depth_m") field = "model.water_depth_m";
  const auto dot = field.find('.');
  if (dot == std::string::npos) return {&root, field};
  std::string section = field.substr(0, dot);
  const std::string name = field.substr(dot + 1);
  const auto find_key = [&](const toml::table& t, const std::string& prefix) -> std::pair<const toml::node*, std::string> {
    for (const auto& [key, node] : t) {
      const std::string k(key.str());
      if (k == name || (k.size() > name.size() && k.starts_with(name) && k[name.size()] == '_')) return {&node, TomlReader::dotted(prefix, k)};
    }
    return {&t, TomlReader::dotted(prefix, name)};
  };
  if (section == "ship") section = "model";
  if (const toml::table* t = root[section].as_table()) return find_key(*t, section);
  if (const toml::array* list = root[section].as_array())
    if (!list->empty() && list->front().is_table()) return {&list->front(), field};
  for (const toml::table* t : r.tables(root, "", "effects"))
    if (auto cause = t->get_as<std::string>("cause"); cause && cause->get() == section) return find_key(*t, "effects");
  return {&root, field};
}

}  // namespace

SynthesisFile read_synthesis_file(const std::filesystem::path& file) {
  const TomlReader r(file);
  r.only_keys(r.root(), "", {"name", "model", "gauges", "passing_ship", "waves", "effects", "noise", "output"});
  SynthesisFile out;
  out.source = std::filesystem::absolute(file);
  SynthesisSpec& spec = out.spec;
  // The model last: it is the expensive part (the radiation fit), so the rest is checked first.
  read_gauges(r, spec);
  const std::optional<double> passing_mass = read_passing_ship(r, spec);
  read_waves(r, spec);
  read_effects(r, spec);
  read_noise(r, spec);
  out.output_folder = read_output(r, spec);
  if (const auto method = r.text(*r.root()["output"].as_table(), "output", "method")) {
    if (*method != "time_domain" && *method != "exact_frequency")
      r.fail(*r.root()["output"]["method"].node(), "output.method", "'" + *method + "' is not one of: time_domain, exact_frequency");
    out.method = *method;
  }
  read_model(r, spec);
  if (passing_mass) {
    const PassingShip& p = *spec.passing_ship;
    r.checked(*r.root()["passing_ship"]["mass_kg"].node(), "passing_ship.mass_kg", [&] {
      spec.passing_block_coefficient = wake::block_coefficient_from_mass(*passing_mass, spec.ship.hydrodynamics->table.rho, p.length, p.beam, p.draft);
    });
  }
  spec.name = r.text(r.root(), "", "name").value_or(out.output_folder.filename().string());
  located_in(out, [&] { spec.validate(); });
  return out;
}

void located_in(const SynthesisFile& file, const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    if (!error.file().empty() || file.source.empty()) throw;
    const TomlReader r(file.source);
    const auto [node, key] = locate(r, error.field());
    r.fail(*node, key, error.message());
  }
}

void synthesize_experiment(const SynthesisFile& file, std::vector<std::string>* warnings) {
  located_in(file, [&] { synthesize_experiment(file.spec, file.output_folder, warnings); });
}

}  // namespace hydrobem::diagnosis
