#include "run/run_file.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/toml_reader.hpp"
#include "rao/connection_table.hpp"

namespace hydrobem::run {

std::string to_string(FrequencyUnit unit) {
  switch (unit) {
    case FrequencyUnit::RadiansPerSecond: return "rad/s";
    case FrequencyUnit::Hertz: return "Hz";
    case FrequencyUnit::PeriodSeconds: return "s";
  }
  return "rad/s";
}

FrequencyUnit frequency_unit_from_string(std::string_view text) {
  for (auto unit : {FrequencyUnit::RadiansPerSecond, FrequencyUnit::Hertz,
                    FrequencyUnit::PeriodSeconds}) {
    if (text == to_string(unit)) return unit;
  }
  throw InputError("", 0, "unit", "\"" + std::string(text) + "\" is not one of rad/s, Hz, s");
}

std::string to_string(OutputFormat format) {
  switch (format) {
    case OutputFormat::Wamit: return "wamit";
    case OutputFormat::Csv: return "csv";
    case OutputFormat::Plots: return "plots";
    case OutputFormat::Mesh: return "mesh";
    case OutputFormat::Netcdf: return "netcdf";
  }
  return "wamit";
}

OutputFormat output_format_from_string(std::string_view text) {
  for (auto format : {OutputFormat::Wamit, OutputFormat::Csv, OutputFormat::Plots,
                      OutputFormat::Mesh, OutputFormat::Netcdf}) {
    if (text == to_string(format)) return format;
  }
  throw InputError("", 0, "formats",
                   "\"" + std::string(text) + "\" is not one of wamit, csv, plots, mesh, netcdf");
}

bool BodySpec::is_fixed() const {
  return std::find(fixed.begin(), fixed.end(), false) == fixed.end();
}

bool RunSpec::wants(OutputFormat format) const {
  return std::find(formats.begin(), formats.end(), format) != formats.end();
}

double to_omega(double value, FrequencyUnit unit) {
  switch (unit) {
    case FrequencyUnit::RadiansPerSecond: return value;
    case FrequencyUnit::Hertz: return 2.0 * std::numbers::pi * value;
    case FrequencyUnit::PeriodSeconds: return 2.0 * std::numbers::pi / value;
  }
  return value;
}

namespace {

// values = [...] or start, stop and step|count (both ends included), in the table's own units.
std::vector<double> read_list_or_range(const TomlReader& r, const toml::table& t,
                                       const std::string& prefix) {
  const auto values = r.numbers(t, prefix, "values");
  const auto start = r.number(t, prefix, "start");
  const auto stop = r.number(t, prefix, "stop");
  const auto step = r.number(t, prefix, "step");
  const auto count = r.count(t, prefix, "count");
  const bool has_range = start || stop || step || count;
  if (values) {
    if (has_range) r.fail(t, prefix, "give either values or start/stop/step|count, not both");
    return *values;
  }
  if (!start || !stop) r.fail(t, prefix, "needs values = [...] or start, stop and step|count");
  if (step.has_value() == count.has_value()) {
    r.fail(t, prefix, "a range needs exactly one of step and count");
  }
  std::vector<double> out;
  if (count) {
    const std::size_t n = *count;
    if (n == 1 && *start != *stop) r.fail(*t.get("count"), prefix + ".count", "must be >= 2 when start != stop");
    for (std::size_t i = 0; i < n; ++i) {
      out.push_back(n == 1 ? *start : *start + (*stop - *start) * double(i) / double(n - 1));
    }
    return out;
  }
  const toml::node& node = *t.get("step");
  if (!(*step > 0.0)) r.fail(node, prefix + ".step", "must be > 0");
  const double span = *stop - *start;
  if (span < 0.0) r.fail(t, prefix, "stop must not be below start for a range with a step");
  // Both ends included: the last value is taken when within 1e-9 steps of stop.
  const long n = static_cast<long>(std::floor(span / *step + 1e-9)) + 1;
  if (n > 100000) r.fail(node, prefix + ".step", "gives more than 100000 values");
  for (long i = 0; i < n; ++i) out.push_back(*start + double(i) * *step);
  return out;
}

// Every generator dimension's key (GeneratorDimensions).
constexpr std::string_view kDimensionKeys[] = {"radius",       "draft",        "length",
                                               "beam",         "block_coefficient",
                                               "bilge_radius", "bow_length",   "stern_length",
                                               "stern_fullness"};

// The mesh keys of [mesh] or of one [[bodies]] table `t` (named `prefix`); `extra` are the other
// keys the table may hold.
void read_mesh(const TomlReader& r, const toml::table& t, const std::string& prefix,
               std::initializer_list<std::string_view> extra, MeshSpec& mesh) {
  std::vector<std::string_view> keys = {"file", "generator", "panels", "even_panels", "symmetry"};
  keys.insert(keys.end(), std::begin(kDimensionKeys), std::end(kDimensionKeys));
  keys.insert(keys.end(), extra.begin(), extra.end());
  r.only_keys(t, prefix, keys);
  const bool has_file = t.get("file") != nullptr;
  mesh.generator = r.choice(t, prefix, "generator", &meshes::generator_kind_from_string);
  if (has_file == mesh.generator.has_value()) r.fail(t, prefix, "give exactly one of file and generator");
  if (has_file) {
    mesh.file = r.existing_file(t, prefix, "file");
    for (const std::string_view key : kDimensionKeys) {
      if (t.get(key)) r.fail(*t.get(key), TomlReader::dotted(prefix, key), "applies to a generator only");
    }
    for (const char* key : {"panels", "even_panels"}) {
      if (t.get(key)) r.fail(*t.get(key), TomlReader::dotted(prefix, key), "applies to a generator only");
    }
  } else {
    if (const auto panels = r.count(t, prefix, "panels")) mesh.panels = *panels;
    if (const auto even = r.boolean(t, prefix, "even_panels")) {
      using Kind = meshes::GeneratorKind;
      if (*mesh.generator != Kind::Tanker && *mesh.generator != Kind::EssoOsaka) {
        r.fail(*t.get("even_panels"), TomlReader::dotted(prefix, "even_panels"),
               "applies to the tanker and esso-osaka generators only");
      }
      mesh.even_panels = *even;
    }
    for (const std::string_view key : kDimensionKeys) {
      if (const auto value = r.number(t, prefix, key)) {
        r.checked(*t.get(key), prefix, [&] { set_generator_dimension(mesh, key, *value); });
      }
    }
  }
  if (const auto symmetry = r.boolean(t, prefix, "symmetry")) mesh.use_symmetry = *symmetry;
}

void read_single_mesh(const TomlReader& r, const toml::table& root, BodySpec& body) {
  const toml::table& t = r.required_table(root, "", "mesh", "the run file needs a [mesh] table (or [[bodies]]) with file or generator");
  read_mesh(r, t, "mesh", {"transform"}, body.mesh);
  if (const toml::table* tr = r.table(t, "mesh", "transform")) {
    r.only_keys(*tr, "mesh.transform", {"heel_deg", "trim_deg", "translate"});
    auto& transform = body.mesh.transform;
    transform.heel_deg = r.number(*tr, "mesh.transform", "heel_deg").value_or(transform.heel_deg);
    transform.trim_deg = r.number(*tr, "mesh.transform", "trim_deg").value_or(transform.trim_deg);
    if (const auto v = r.vector<3>(*tr, "mesh.transform", "translate")) transform.translation = *v;
    r.checked(*tr, "mesh.transform", [&] { transform.validate(); });
  }
}

void read_environment(const TomlReader& r, const toml::table& root, RunSpec& spec) {
  const toml::table* t = r.table(root, "", "environment");
  if (!t) return;
  r.only_keys(*t, "environment", {"depth", "rho", "g"});
  spec.depth = r.depth(*t, "environment", "depth").value_or(spec.depth);
  spec.rho = r.positive(*t, "environment", "rho", "kg/m^3").value_or(spec.rho);
  spec.g = r.positive(*t, "environment", "g", "m/s^2").value_or(spec.g);
}

void read_frequencies(const TomlReader& r, const toml::table& root, RunSpec& spec) {
  const toml::table& t = r.required_table(root, "", "frequencies", "the run file needs a [frequencies] table");
  r.only_keys(t, "frequencies", {"unit", "values", "start", "stop", "step", "count"});
  const auto unit = r.choice(t, "frequencies", "unit", &frequency_unit_from_string);
  if (!unit) r.fail(t, "frequencies.unit", "is required: \"rad/s\", \"Hz\" or \"s\" (period)");
  const toml::node& where = t.get("values") ? *t.get("values") : t;
  const std::string key = t.get("values") ? "frequencies.values" : "frequencies";
  for (double value : read_list_or_range(r, t, "frequencies")) {
    if (!(value > 0.0)) {
      r.fail(where, key, "every frequency or period must be > 0, not " + std::to_string(value));
    }
    spec.omega.push_back(to_omega(value, *unit));
  }
  std::sort(spec.omega.begin(), spec.omega.end());
  spec.omega.erase(std::unique(spec.omega.begin(), spec.omega.end()), spec.omega.end());
}

void read_headings(const TomlReader& r, const toml::table& root, RunSpec& spec) {
  const toml::table& t = r.required_table(root, "", "headings", "the run file needs a [headings] table (degrees)");
  r.only_keys(t, "headings", {"values", "start", "stop", "step", "count"});
  spec.headings_deg = read_list_or_range(r, t, "headings");
  const toml::node& where = t.get("values") ? *t.get("values") : t;
  const std::string key = t.get("values") ? "headings.values" : "headings";
  for (double beta : spec.headings_deg) {
    if (!(beta >= -360.0 && beta <= 360.0)) {
      r.fail(where, key, "heading " + std::to_string(beta) + " deg is outside [-360, 360]");
    }
  }
}

// [mass] of the one body, or [bodies.mass] of one of several: `prefix` names the table holding it.
void read_mass(const TomlReader& r, const toml::table& parent, const std::string& prefix,
               MassSpec& mass) {
  const toml::table* t = r.table(parent, prefix, "mass");
  if (!t) return;
  const std::string at = TomlReader::dotted(prefix, "mass");
  r.only_keys(*t, at, {"mass", "cog", "gyration_radii", "inertia"});
  mass.mass = r.positive(*t, at, "mass", "kg");
  mass.cog = r.vector<3>(*t, at, "cog");
  mass.gyration_radii = r.vector<3>(*t, at, "gyration_radii");
  if (mass.gyration_radii && mass.gyration_radii->minCoeff() < 0.0) {
    r.fail(*t->get("gyration_radii"), at + ".gyration_radii", "must be >= 0 m");
  }
  if (const auto inertia = r.matrix(*t, at, "inertia", 3, 3)) {
    if (mass.gyration_radii) {
      r.fail(*t->get("inertia"), at + ".inertia", "give either gyration_radii or inertia, not both");
    }
    mass.inertia = *inertia;
  }
}

// [damping] and [stiffness] of the one body (with the run's wave_amplitude), or of one of several
// bodies ([bodies.damping], [bodies.stiffness]; the wave amplitude stays in the root [damping]).
void read_damping_and_stiffness(const TomlReader& r, const toml::table& parent,
                                const std::string& prefix, BodySpec& body, RunSpec* spec) {
  const std::string at = TomlReader::dotted(prefix, "damping");
  if (const toml::table* t = r.table(parent, prefix, "damping")) {
    if (spec) {
      r.only_keys(*t, at, {"external", "quadratic", "wave_amplitude"});
    } else {
      r.only_keys(*t, at, {"external", "quadratic"});
    }
    if (auto m = r.matrix(*t, at, "external", 6, 6)) body.external_damping = *m;
    if (auto q = r.vector<6>(*t, at, "quadratic")) {
      if (q->minCoeff() < 0.0) r.fail(*t->get("quadratic"), at + ".quadratic", "must be >= 0");
      body.quadratic_damping = *q;
    }
    if (spec) {
      spec->wave_amplitude = r.positive(*t, at, "wave_amplitude", "m").value_or(spec->wave_amplitude);
    }
  }
  if (const toml::table* t = r.table(parent, prefix, "stiffness")) {
    const std::string st = TomlReader::dotted(prefix, "stiffness");
    r.only_keys(*t, st, {"external"});
    if (auto m = r.matrix(*t, st, "external", 6, 6)) body.external_stiffness = *m;
  }
}

// [[bodies]]: each body's mesh, placement, modes and mass properties (run_file.hpp). With them,
// the root may hold no [mesh], [mass] or [stiffness], and [damping] only wave_amplitude.
void read_bodies(const TomlReader& r, const toml::table& root, RunSpec& spec) {
  for (const char* single : {"mesh", "mass", "stiffness"}) {
    if (const toml::node* node = root.get(single)) {
      r.fail(*node, single,
             "give each body's in [[bodies]] (a [" + std::string(single) +
                 "] table is for a run of one body)");
    }
  }
  if (const toml::table* t = r.table(root, "", "damping")) {
    r.only_keys(*t, "damping", {"wave_amplitude"});
    spec.wave_amplitude = r.positive(*t, "damping", "wave_amplitude", "m").value_or(spec.wave_amplitude);
  }
  const std::vector<const toml::table*> tables = r.tables(root, "", "bodies");
  for (std::size_t b = 0; b < tables.size(); ++b) {
    const toml::table& t = *tables[b];
    BodySpec body;
    body.key = "bodies[" + std::to_string(b + 1) + "]";
    read_mesh(r, t, body.key, {"name", "xbody", "phibody", "modes", "mass", "damping", "stiffness"},
              body.mesh);
    body.name = r.text(t, body.key, "name").value_or("body" + std::to_string(b + 1));
    if (body.name.empty() || body.name.find_first_of(" \t/+") != std::string::npos) {
      r.fail(t.get("name") ? *t.get("name") : t, body.key + ".name",
             "must be a non-empty name without blanks, '/' or '+'");
    }
    for (const BodySpec& other : spec.bodies) {
      if (other.name == body.name) {
        r.fail(t.get("name") ? *t.get("name") : t, body.key + ".name",
               "\"" + body.name + "\" is the name of " + other.key + " as well");
      }
    }
    rao::BodyFrame frame;
    if (const auto x = r.vector<3>(t, body.key, "xbody")) frame.origin = *x;
    frame.heading_deg = r.number(t, body.key, "phibody").value_or(0.0);
    body.mesh.body_frame = frame;
    body.mesh.position_key = body.key + ".xbody";
    if (const auto modes = r.numbers(t, body.key, "modes", 6)) {
      for (std::size_t j = 0; j < 6; ++j) {
        const double m = (*modes)[j];
        if (m != 0.0 && m != 1.0) {
          r.fail(*t.get("modes"), body.key + ".modes",
                 "each entry is 1 (free) or 0 (held), as WAMIT's IMODE");
        }
        body.fixed[j] = m == 0.0;
      }
    }
    read_mass(r, t, body.key, body.mass);
    read_damping_and_stiffness(r, t, body.key, body, nullptr);
    spec.bodies.push_back(std::move(body));
  }
}

// [[connections]]: a spring and a damper between a point of each of two bodies (rao/connection_table.hpp).
void read_connections(const TomlReader& r, const toml::table& root, RunSpec& spec) {
  std::vector<std::string> names;
  for (const BodySpec& body : spec.bodies) names.push_back(body.name);
  spec.connections = rao::read_connections(r, root, names);
}

// [field_points] points = [[x, y, z], ...] (m), each in the water (z <= 0); velocities = bool.
void read_field_points(const TomlReader& r, const toml::table& root, RunSpec& spec) {
  const toml::table* t = r.table(root, "", "field_points");
  if (!t) return;
  r.only_keys(*t, "field_points", {"points", "velocities"});
  if (auto velocities = r.boolean(*t, "field_points", "velocities")) spec.field_point_velocities = *velocities;
  const auto points = r.matrix(*t, "field_points", "points", 0, 3);
  if (!points) return;
  for (Eigen::Index i = 0; i < points->rows(); ++i) {
    if ((*points)(i, 2) > 0.0) {
      r.fail(*t->get("points")->as_array()->get(static_cast<std::size_t>(i)), "field_points.points",
             "point " + std::to_string(i + 1) + " has z = " + std::to_string((*points)(i, 2)) +
                 " m: field points must lie in the water (z <= 0)");
    }
    spec.field_points.emplace_back(points->row(i).transpose());
  }
}

void read_solver_and_output(const TomlReader& r, const toml::table& root, RunSpec& spec) {
  if (const toml::table* t = r.table(root, "", "solver")) {
    r.only_keys(*t, "solver", {"lid", "lid_panel_size", "limits", "hydrostatics", "drift", "method"});
    if (auto lid = r.boolean(*t, "solver", "lid")) spec.remove_irregular_frequencies = *lid;
    if (auto size = r.positive(*t, "solver", "lid_panel_size", "m")) {
      if (!spec.remove_irregular_frequencies) {
        r.fail(*t->get("lid_panel_size"), "solver.lid_panel_size", "sizes a generated lid: it needs lid = true");
      }
      spec.lid_panel_size = *size;
    }
    if (auto limits = r.boolean(*t, "solver", "limits")) spec.frequency_limits = *limits;
    if (auto drift = r.boolean(*t, "solver", "drift")) spec.mean_drift = *drift;
    if (auto method = r.choice(*t, "solver", "method", &panel::solve_method_from_string)) {
      spec.solver_method = *method;
    }
    spec.hydrostatics = r.choice(*t, "solver", "hydrostatics", &meshes::hydrostatics_integration_from_string)
                            .value_or(spec.hydrostatics);
  }
  spec.output_folder = spec.source.parent_path() / "results";
  spec.output_prefix = spec.source.stem().string();
  if (const toml::table* t = r.table(root, "", "output")) {
    r.only_keys(*t, "output", {"folder", "prefix", "formats"});
    spec.output_folder = r.relative_path(*t, "output", "folder").value_or(spec.output_folder);
    if (auto prefix = r.text(*t, "output", "prefix")) {
      if (prefix->empty() || prefix->find('/') != std::string::npos) {
        r.fail(*t->get("prefix"), "output.prefix", "must be a plain file name without '/'");
      }
      spec.output_prefix = *prefix;
    }
    if (const toml::node* node = t->get("formats")) {
      const toml::array* array = node->as_array();
      if (!array) r.fail(*node, "output.formats", "must be an array of strings");
      spec.formats.clear();
      for (const auto& item : *array) {
        const auto name = item.value_exact<std::string>();
        if (!name) r.fail(item, "output.formats", "must be an array of strings");
        r.checked(item, "output", [&] { spec.formats.push_back(output_format_from_string(*name)); });
      }
    }
  }
}

}  // namespace

std::vector<std::string_view> generator_dimensions(meshes::GeneratorKind kind) {
  using Kind = meshes::GeneratorKind;
  switch (kind) {
    case Kind::Hemisphere: return {"radius"};
    case Kind::Cylinder: return {"radius", "draft"};
    case Kind::Barge:
    case Kind::Wigley: return {"length", "beam", "draft"};
    case Kind::Tanker:
      return {"length", "beam", "draft", "block_coefficient", "bilge_radius", "bow_length",
              "stern_length", "stern_fullness"};
    case Kind::EssoOsaka: return {};
  }
  return {};
}

void set_generator_dimension(MeshSpec& mesh, std::string_view key, double value) {
  const std::string field(key);
  const std::vector<std::string_view> allowed = generator_dimensions(*mesh.generator);
  if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
    throw InputError("", 0, field,
                     "is not a dimension of the " + meshes::to_string(*mesh.generator) +
                         " generator");
  }
  if (!std::isfinite(value) || !(value > 0.0 || (key == "bilge_radius" && value == 0.0))) {
    throw InputError("", 0, field, std::to_string(value) + " must be > 0");
  }
  GeneratorDimensions& d = mesh.dimensions;
  const std::pair<std::string_view, std::optional<double>*> targets[] = {
      {"radius", &d.radius}, {"draft", &d.draft}, {"length", &d.length}, {"beam", &d.beam},
      {"block_coefficient", &d.block_coefficient}, {"bilge_radius", &d.bilge_radius},
      {"bow_length", &d.bow_length}, {"stern_length", &d.stern_length},
      {"stern_fullness", &d.stern_fullness}};
  for (const auto& [name, target] : targets) {
    if (name == key) *target = value;
  }
}

void validate(const RunSpec& spec) {
  const std::string file = spec.source.string();
  const auto require = [&](bool ok, const std::string& key, const std::string& rule) {
    if (!ok) throw InputError(file, 0, key, rule);
  };
  require(!spec.bodies.empty(), "mesh", "give a mesh (or several bodies)");
  require(spec.depth > 0.0, "environment.depth",
          "must be > 0 m or infinite");
  require(std::isfinite(spec.rho) && spec.rho > 0.0, "environment.rho", "must be > 0 kg/m^3");
  require(std::isfinite(spec.g) && spec.g > 0.0, "environment.g", "must be > 0 m/s^2");
  require(!spec.omega.empty(), "frequencies", "at least one frequency is needed");
  for (std::size_t k = 0; k < spec.omega.size(); ++k) {
    require(std::isfinite(spec.omega[k]) && spec.omega[k] > 0.0, "frequencies",
            "every frequency must be finite and > 0, not " + std::to_string(spec.omega[k]));
    require(k == 0 || spec.omega[k] > spec.omega[k - 1], "frequencies",
            "must be ascending and distinct");
  }
  require(std::isfinite(spec.lid_panel_size) && spec.lid_panel_size >= 0.0, "solver.lid_panel_size",
          "must be >= 0 m (0: twice the median body panel)");
  require(spec.lid_panel_size == 0.0 || spec.remove_irregular_frequencies, "solver.lid_panel_size",
          "sizes a generated lid: it needs lid = true");
  require(!spec.headings_deg.empty(), "headings", "at least one heading is needed");
  for (const double beta : spec.headings_deg) {
    require(beta >= -360.0 && beta <= 360.0, "headings",
            "heading " + std::to_string(beta) + " deg is outside [-360, 360]");
  }
  for (const BodySpec& body : spec.bodies) {
    // [mesh] and [mass] for one body; bodies[i].mass etc. for several.
    const std::string at = body.key == "mesh" ? "" : body.key + ".";
    const MeshSpec& m = body.mesh;
    require(int(m.file.has_value()) + int(m.generator.has_value()) + int(m.given.has_value()) == 1,
            body.key, "give exactly one of a mesh file, a generator and a mesh");
    m.transform.validate();
    const MassSpec& mass = body.mass;
    require(!mass.mass || (std::isfinite(*mass.mass) && *mass.mass > 0.0), at + "mass.mass",
            "must be > 0 kg");
    require(!mass.cog || mass.cog->allFinite(), at + "mass.cog", "must be finite");
    require(!mass.gyration_radii || (mass.gyration_radii->allFinite() &&
                                     mass.gyration_radii->minCoeff() >= 0.0),
            at + "mass.gyration_radii", "must be >= 0 m");
    require(!(mass.gyration_radii && mass.inertia), at + "mass.inertia",
            "give either gyration_radii or inertia, not both");
    require(!mass.inertia || mass.inertia->allFinite(), at + "mass.inertia", "must be finite");
    const auto matrix6 = [&](const Eigen::MatrixXd& a, const std::string& key) {
      require(a.size() == 0 || (a.rows() == 6 && a.cols() == 6 && a.allFinite()), key,
              "must be a finite 6x6 matrix");
    };
    matrix6(body.external_damping, at + "damping.external");
    matrix6(body.external_stiffness, at + "stiffness.external");
    require(body.quadratic_damping.size() == 0 ||
                (body.quadratic_damping.size() == 6 && body.quadratic_damping.allFinite() &&
                 body.quadratic_damping.minCoeff() >= 0.0),
            at + "damping.quadratic", "must be 6 numbers >= 0");
  }
  require(std::isfinite(spec.wave_amplitude) && spec.wave_amplitude > 0.0,
          "damping.wave_amplitude", "must be > 0 m");
  for (std::size_t i = 0; i < spec.field_points.size(); ++i) {
    require(spec.field_points[i].allFinite() && spec.field_points[i].z() <= 0.0,
            "field_points.points",
            "point " + std::to_string(i + 1) + " must be finite and in the water (z <= 0)");
  }
}

RunSpec read_run_file(const std::filesystem::path& path) {
  const TomlReader r(path);
  const toml::table& root = r.root();
  r.only_keys(root, "",
              {"title", "mesh", "bodies", "connections", "environment", "frequencies", "headings",
               "mass", "damping", "stiffness", "solver", "output", "field_points"});
  RunSpec spec;
  spec.source = path;
  spec.title = r.text(root, "", "title").value_or("");
  if (root.get("bodies")) {
    read_bodies(r, root, spec);
  } else {
    BodySpec body;
    read_single_mesh(r, root, body);
    read_mass(r, root, "", body.mass);
    read_damping_and_stiffness(r, root, "", body, &spec);
    spec.bodies.push_back(std::move(body));
  }
  read_connections(r, root, spec);
  read_environment(r, root, spec);
  read_frequencies(r, root, spec);
  read_headings(r, root, spec);
  read_solver_and_output(r, root, spec);
  read_field_points(r, root, spec);
  return spec;
}

}  // namespace hydrobem::run
