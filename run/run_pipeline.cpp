#include "run/run_pipeline.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <exception>
#include <numbers>
#include <sstream>

#include "core/error.hpp"
#include "meshes/gdf_io.hpp"
#include "meshes/generators.hpp"
#include "meshes/mesh_io.hpp"
#include "meshes/mesh_operations.hpp"
#include "meshes/mesh_quality.hpp"
#include "meshes/placement_checks.hpp"
#include "meshes/tanker_hull.hpp"
#include "panel/boundary_surface.hpp"
#include "panel/field_points.hpp"
#include "panel/mean_drift.hpp"
#include "panel/mesh_resolution.hpp"
#include "panel/source_formulation.hpp"
#include "rao/body_connections.hpp"
#include "rao/body_frame.hpp"
#include "rao/csv_tables.hpp"
#include "rao/netcdf_dataset.hpp"
#include "rao/plots.hpp"
#include "rao/rigid_body_mass.hpp"
#include "rao/wamit_out_writer.hpp"
#include "rao/wamit_writer.hpp"
#include "run/frequency_distribution.hpp"

namespace hydrobem::run {
namespace {

template <class Options>
void set_if(const std::optional<double>& value, double Options::*field, Options& options) {
  if (value) options.*field = *value;
}

meshes::Mesh generate(const MeshSpec& m, std::optional<meshes::MassProperties>& preset_mass) {
  using Kind = meshes::GeneratorKind;
  const auto& d = m.dimensions;
  const bool half = m.use_symmetry;
  switch (*m.generator) {
    case Kind::Hemisphere: {
      meshes::HemisphereOptions o;
      o.panels = m.panels;
      o.half = half;
      set_if(d.radius, &meshes::HemisphereOptions::radius, o);
      return meshes::generate_hemisphere(o);
    }
    case Kind::Cylinder: {
      meshes::CylinderOptions o;
      o.panels = m.panels;
      o.half = half;
      set_if(d.radius, &meshes::CylinderOptions::radius, o);
      set_if(d.draft, &meshes::CylinderOptions::draft, o);
      return meshes::generate_cylinder(o);
    }
    case Kind::Barge: {
      meshes::BargeOptions o;
      o.panels = m.panels;
      o.half = half;
      set_if(d.length, &meshes::BargeOptions::length, o);
      set_if(d.beam, &meshes::BargeOptions::beam, o);
      set_if(d.draft, &meshes::BargeOptions::draft, o);
      return meshes::generate_barge(o);
    }
    case Kind::Wigley: {
      meshes::WigleyOptions o;
      o.panels = m.panels;
      o.half = half;
      set_if(d.length, &meshes::WigleyOptions::length, o);
      set_if(d.beam, &meshes::WigleyOptions::beam, o);
      set_if(d.draft, &meshes::WigleyOptions::draft, o);
      return meshes::generate_wigley(o);
    }
    case Kind::Tanker: {
      meshes::TankerOptions o;
      o.panels = m.panels;
      o.half = half;
      set_if(d.length, &meshes::TankerOptions::length, o);
      set_if(d.beam, &meshes::TankerOptions::beam, o);
      set_if(d.draft, &meshes::TankerOptions::draft, o);
      set_if(d.block_coefficient, &meshes::TankerOptions::block_coefficient, o);
      set_if(d.bilge_radius, &meshes::TankerOptions::bilge_radius, o);
      set_if(d.bow_length, &meshes::TankerOptions::bow_length, o);
      set_if(d.stern_length, &meshes::TankerOptions::stern_length, o);
      set_if(d.stern_fullness, &meshes::TankerOptions::stern_fullness, o);
      o.even_panels = m.even_panels;
      return meshes::generate_tanker(o);
    }
    case Kind::EssoOsaka: {
      meshes::EssoOsakaModel model = meshes::esso_osaka(m.panels, half, m.even_panels);
      preset_mass = model.mass;
      return std::move(model.mesh);
    }
  }
  throw InputError("", 0, "mesh.generator", "unknown generator");
}

// The run's mass properties for the hydrostatics: the run file's keys, else the preset's, else
// mass = rho V (0), COG at the origin, no inertia.
meshes::MassProperties mass_properties(const BodySpec& spec,
                                       const std::optional<meshes::MassProperties>& preset) {
  meshes::MassProperties p = preset.value_or(meshes::MassProperties{});
  if (spec.mass.mass) p.mass = *spec.mass.mass;
  if (spec.mass.cog) p.cog = *spec.mass.cog;
  if (spec.mass.gyration_radii) {
    p.gyration_radii = *spec.mass.gyration_radii;
    p.inertia.reset();
  }
  if (spec.mass.inertia) {
    p.inertia = *spec.mass.inertia;
    p.gyration_radii.reset();
  }
  if (spec.mass.radii_about_origin) {  // inertia comes from the .frc radii instead
    p.gyration_radii.reset();
    p.inertia.reset();
  }
  if (spec.mass.mass_matrix) {
    p.mass = (*spec.mass.mass_matrix)(0, 0);
    p.gyration_radii.reset();
    p.inertia.reset();
  }
  return p;
}

// Block diagonal of one 6 x 6 matrix per body (or zero where a body's is empty).
Eigen::MatrixXd block_diagonal(const std::vector<Eigen::MatrixXd>& blocks) {
  const auto n = static_cast<Eigen::Index>(6 * blocks.size());
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    if (blocks[b].size() == 0) continue;
    out.block<6, 6>(static_cast<Eigen::Index>(6 * b), static_cast<Eigen::Index>(6 * b)) = blocks[b];
  }
  return out;
}

// The body's mass matrix about its origin: the .frc's 6 x 6, or from its radii about the origin
// (WAMIT form 1), or the hydrostatics' from the mass properties.
Eigen::MatrixXd mass_matrix(const BodySpec& body, const meshes::Hydrostatics& hs) {
  if (body.mass.mass_matrix) return *body.mass.mass_matrix;
  if (body.mass.radii_about_origin) {
    return rao::rigid_body_mass_matrix(hs.mass, hs.cog, *body.mass.radii_about_origin);
  }
  return Eigen::MatrixXd(hs.mass_matrix);
}

rao::HydroDatabase to_database(const RunSpec& spec, const meshes::Mesh& mesh,
                               const panel::SweepResult& sweep,
                               const std::vector<meshes::Hydrostatics>& hs) {
  rao::HydroDatabase db;
  db.name = spec.output_prefix;
  db.modes = static_cast<int>(6 * spec.bodies.size());
  db.rho = spec.rho;
  db.g = spec.g;
  db.depth = spec.depth;
  db.length_scale = mesh.length_scale;
  db.heading_deg = spec.headings_deg;
  for (const auto& f : sweep.solved) {
    db.omega.push_back(f.omega);
    db.added_mass.emplace_back(f.added_mass);
    db.damping.emplace_back(f.damping);
    db.excitation.push_back(f.excitation);
    db.froude_krylov.push_back(f.froude_krylov);
    db.scattering.push_back(f.scattering);
    db.haskind.push_back(f.haskind);
  }
  if (sweep.added_mass_zero) db.added_mass_zero = Eigen::MatrixXd(*sweep.added_mass_zero);
  if (sweep.added_mass_infinite) db.added_mass_infinite = Eigen::MatrixXd(*sweep.added_mass_infinite);
  std::vector<Eigen::MatrixXd> restoring, mass;
  for (std::size_t b = 0; b < spec.bodies.size(); ++b) {
    restoring.emplace_back(hs[b].restoring);
    mass.push_back(mass_matrix(spec.bodies[b], hs[b]));
  }
  db.restoring = block_diagonal(restoring);
  db.mass = block_diagonal(mass);
  if (spec.bodies.size() == 1) {
    db.displaced_volumes = hs.front().volume_estimates;
    db.center_of_buoyancy = hs.front().center_of_buoyancy;
    db.center_of_gravity = hs.front().cog;
    return db;
  }
  for (std::size_t b = 0; b < spec.bodies.size(); ++b) {
    rao::HydroDatabase::Body body;
    body.name = spec.bodies[b].name;
    const rao::BodyFrame frame = spec.bodies[b].mesh.body_frame.value_or(rao::BodyFrame{});
    body.origin = frame.origin;
    body.heading_deg = frame.heading_deg;
    body.displaced_volumes = hs[b].volume_estimates;
    body.center_of_buoyancy = hs[b].center_of_buoyancy;
    body.center_of_gravity = hs[b].cog;
    db.bodies.push_back(std::move(body));
  }
  return db;
}

// The coupled bodies' motion model: each body's external matrices and quadratic damping on its
// diagonal block, the .frc's blocks between bodies, the connections (rao/body_connections.hpp)
// and the held modes.
rao::MotionModel motion_model(const RunSpec& spec) {
  rao::MotionModel model;
  std::vector<Eigen::MatrixXd> damping, stiffness;
  std::vector<rao::BodyFrame> frames;
  bool any_damping = false, any_stiffness = false, any_quadratic = false;
  for (const BodySpec& body : spec.bodies) {
    damping.push_back(body.external_damping);
    stiffness.push_back(body.external_stiffness);
    any_damping |= body.external_damping.size() > 0;
    any_stiffness |= body.external_stiffness.size() > 0;
    any_quadratic |= body.quadratic_damping.size() > 0;
    frames.push_back(body.mesh.body_frame.value_or(rao::BodyFrame{}));
    for (bool held : body.fixed) model.fixed_modes.push_back(held);
  }
  if (std::find(model.fixed_modes.begin(), model.fixed_modes.end(), true) == model.fixed_modes.end()) {
    model.fixed_modes.clear();
  }
  if (any_damping || spec.coupling_damping.size() || !spec.connections.empty()) {
    model.external_damping = block_diagonal(damping);
  }
  if (any_stiffness || spec.coupling_stiffness.size() || !spec.connections.empty()) {
    model.external_stiffness = block_diagonal(stiffness);
  }
  if (spec.coupling_damping.size()) model.external_damping += spec.coupling_damping;
  if (spec.coupling_stiffness.size()) model.external_stiffness += spec.coupling_stiffness;
  if (!spec.connections.empty()) {
    const rao::ConnectionMatrices c = rao::connection_matrices(spec.connections, frames);
    model.external_damping += c.damping;
    model.external_stiffness += c.stiffness;
  }
  if (any_quadratic) {
    model.quadratic_damping = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * spec.bodies.size()));
    for (std::size_t b = 0; b < spec.bodies.size(); ++b) {
      if (spec.bodies[b].quadratic_damping.size()) {
        model.quadratic_damping.segment<6>(static_cast<Eigen::Index>(6 * b)) = spec.bodies[b].quadratic_damping;
      }
    }
  }
  model.wave_amplitude = spec.wave_amplitude;
  return model;
}

// Mean drift per solved frequency from its potentials and the RAOs just computed (the free
// bodies of the run, their moorings and connections included). The panel library works about
// the global origin in global axes: the RAOs go there with T = `to_global`
// (rao/body_frame.hpp; the identity for bodies at the origin), the mass matrix as
// T^-T M T^-1, and each body's near-field force and moment come back about its own origin in
// its own axes as T^T F, as WAMIT's .9 gives them (rows 6b + j). The far field is the total on
// all bodies, surge, sway and yaw only (heave, roll, pitch 0, as WAMIT's .8 leaves them out):
// for one body about its origin in its axes like the near field; for several about the global
// origin in global axes in body 1's rows 1, 2, 6 (the other rows 0), the momentum flux giving
// no body's share.
void add_mean_drift(const panel::BoundarySurface& surface, const panel::SweepResult& sweep,
                    const panel::SolverOptions& options, const Eigen::MatrixXd& to_global,
                    rao::HydroDatabase& db) {
  const Eigen::MatrixXd inverse = to_global.inverse();
  const Eigen::MatrixXd mass = inverse.transpose() * *db.mass * inverse;
  const Eigen::MatrixXd to_body = to_global.transpose();
  const bool several = db.modes > 6;
  for (std::size_t k = 0; k < sweep.solved.size(); ++k) {
    const Eigen::MatrixXcd motions = to_global.cast<std::complex<double>>() * db.rao[k];
    const panel::MeanDrift drift =
        panel::compute_mean_drift(surface, sweep.solved[k], db.heading_deg, motions, mass, options);
    if (!std::isfinite(options.depth)) {  // the far field is derived for deep water only
      Eigen::MatrixXd total = drift.far_field;
      total.middleRows(2, 3).setZero();  // heave, roll, pitch: no far-field expression
      Eigen::MatrixXd far = Eigen::MatrixXd::Zero(db.modes, total.cols());
      far.topRows(6) = several ? total : Eigen::MatrixXd(to_body * total);
      far.middleRows(2, 3).setZero();  // roll and pitch about the body origin: no far field either
      db.mean_drift_far_field.push_back(far);
    }
    db.mean_drift_near_field.push_back(to_body * drift.near_field);
  }
}

// Pressure and elevation at the field points for every solved frequency, with the RAOs (taken
// about the global origin in global axes by T = `to_global`, rao/body_frame.hpp), and the fluid
// velocity from the source formulation when asked for. Several bodies: the whole problem's field.
rao::FieldPointTable field_point_table(const panel::BoundarySurface& surface,
                                       const panel::SweepResult& sweep,
                                       const std::vector<Eigen::Vector3d>& points, bool velocities,
                                       const panel::SolverOptions& options,
                                       const Eigen::MatrixXd& to_global,
                                       const rao::HydroDatabase& db) {
  rao::FieldPointTable table;
  table.points = points;
  table.omega = db.omega;
  table.heading_deg = db.heading_deg;
  for (std::size_t k = 0; k < sweep.solved.size(); ++k) {
    const Eigen::MatrixXcd motions = to_global.cast<std::complex<double>>() * db.rao[k];
    const panel::FieldPointValues values = panel::field_point_values(
        panel::field_point_potentials(surface, sweep.solved[k], db.heading_deg, points, options),
        motions, options.rho, options.g);
    table.diffraction_pressure.push_back(values.diffraction_pressure);
    table.pressure.push_back(values.pressure);
    table.elevation.push_back(values.elevation);
    if (!velocities) continue;
    const panel::SourceSolution sources =
        panel::solve_source_formulation(surface, sweep.solved[k].omega, db.heading_deg, options);
    const panel::FieldPointVelocities v = panel::field_point_velocities(
        panel::source_field(surface, sources, points, options), sources, points, motions, options);
    std::array<Eigen::MatrixXcd, 3> components;
    for (int d = 0; d < 3; ++d) {
      components[static_cast<std::size_t>(d)].resize(static_cast<Eigen::Index>(points.size()),
                                                      static_cast<Eigen::Index>(db.heading_deg.size()));
      for (std::size_t h = 0; h < v.total.size(); ++h) {
        components[static_cast<std::size_t>(d)].col(static_cast<Eigen::Index>(h)) = v.total[h].col(d);
      }
    }
    table.velocity.push_back(components);
  }
  return table;
}

// What the .out reports besides the tables. Its geometry file is the run's .gdf, or the mesh
// file this run writes (<prefix>_mesh.gdf), blanks and '/' made '_' (readers take the body name
// from it); for several bodies, each body's.
rao::WamitOutInfo wamit_out_info(const RunSpec& spec, const RunResult& result) {
  rao::WamitOutInfo info;
  const auto geometry_file = [&](const BodySpec& body) {
    std::string gdf = (spec.bodies.size() == 1 ? spec.output_prefix : spec.output_prefix + "_" + body.name) +
                      "_mesh.gdf";
    if (body.mesh.file) {
      const std::string ext = body.mesh.file->extension().string();
      if (ext == ".gdf" || ext == ".GDF") gdf = body.mesh.file->filename().string();
    }
    std::replace_if(
        gdf.begin(), gdf.end(), [](unsigned char c) { return std::isspace(c) || c == '/'; }, '_');
    return gdf;
  };
  info.geometry_file = geometry_file(spec.bodies.front());
  if (spec.bodies.size() > 1) {
    for (const BodySpec& body : spec.bodies) info.body_geometry_files.push_back(geometry_file(body));
  }
  info.geometry_title = result.mesh.name;
  info.run_title = spec.title;
  info.body_panels = result.body_panels;
  info.lid_panels = result.lid_panels;
  info.warnings = result.warnings;
  for (const auto& f : result.failed) {
    info.warnings.push_back("omega = " + std::to_string(f.omega) + " rad/s failed: " + f.reason);
  }
  for (const auto& report : result.solver_reports) info.solver_lines.push_back(solver_report_text(report));
  return info;
}

std::string position_text(const rao::BodyFrame& frame) {
  std::ostringstream text;
  text.precision(6);
  text << "(" << frame.origin.x() << ", " << frame.origin.y() << ", " << frame.origin.z()
       << ") m with heading " << frame.heading_deg << " deg";
  return text.str();
}

[[noreturn]] void reject_placement(const RunSpec& spec, const BodySpec& body,
                                   const std::string& problem) {
  throw InputError(spec.source.string(), 0, body.mesh.position_key,
                   "the body " + (body.name.empty() ? std::string() : "\"" + body.name + "\" ") +
                       "placed at " + position_text(*body.mesh.body_frame) +
                       " makes no sense, so nothing was solved: " + problem);
}

// The run states the body's mass (else it is rho V and floats by construction).
bool states_mass(const BodySpec& body) {
  return body.mass.mass.has_value() || body.mass.mass_matrix.has_value();
}

// External stiffness in heave (a mooring or tendons) may hold a body whose mass is not rho V;
// so may a connection to another body or holding it in heave.
bool held_in_heave(const RunSpec& spec, std::size_t b) {
  const BodySpec& body = spec.bodies[b];
  if (body.fixed[2]) return true;
  if (body.external_stiffness.size() > 0 && body.external_stiffness(2, 2) != 0.0) return true;
  for (const rao::BodyConnection& c : spec.connections) {
    if (c.body_a == b || c.body_b == b) return true;
  }
  return spec.coupling_stiffness.size() > 0 && !spec.coupling_stiffness.isZero(0.0);
}

// The bodies' size about the global origin for the plausibility guards: mirror images keep the
// distance from the origin and the depth, so the stored part of a symmetric mesh is enough.
rao::BodyScale body_scale(const meshes::Mesh& mesh, double resolved_omega, bool lid) {
  rao::BodyScale scale;
  scale.resolved_omega = resolved_omega;
  scale.lid = lid;
  for (const meshes::Panel& p : mesh.panels) {
    if (p.kind != meshes::PanelKind::Body) continue;
    for (int v : p.vertex) {
      const Eigen::Vector3d& x = mesh.vertices[static_cast<std::size_t>(v)];
      scale.radius = std::max(scale.radius, x.norm());
      scale.draft = std::max(scale.draft, -x.z());
    }
  }
  return scale;
}

// The mean drift or the field points: they need the potentials on the body of every frequency.
bool wants_drift_or_points(const RunSpec& spec) {
  return spec.mean_drift || !spec.field_points.empty();
}

}  // namespace

BuiltMesh build_mesh(const RunSpec& spec, const BodySpec& body) {
  BuiltMesh built;
  built.mesh = body.mesh.given  ? *body.mesh.given
               : body.mesh.file ? meshes::read_mesh(body.mesh.file->string())
                                : generate(body.mesh, built.preset_mass);
  if (body.mesh.body_frame) {
    if (!body.mesh.transform.is_identity()) {
      throw InputError(spec.source.string(), 0, body.key + ".transform",
                       "a body placed by its own position is not transformed as well");
    }
    const rao::BodyFrame& frame = *body.mesh.body_frame;
    meshes::TransformOptions level;
    level.translation = {0.0, 0.0, frame.origin.z()};
    built.body_axes = meshes::place_body(built.mesh, level);
    meshes::TransformOptions placement;
    placement.heading_deg = frame.heading_deg;
    placement.translation = frame.origin;
    built.mesh = meshes::place_body(built.mesh, placement);
  } else if (!body.mesh.transform.is_identity()) {
    built.mesh = meshes::transform(built.mesh, body.mesh.transform);
  }
  return built;
}

meshes::MainDimensions run_file_main_dimensions(const std::filesystem::path& run_file) {
  const RunSpec spec = read_run_file(run_file);
  return meshes::wetted_main_dimensions(build_mesh(spec, spec.bodies.front()).mesh);
}

namespace {

// What every process of a run builds before its share of the sweep: the surface and its options.
struct PreparedRun {
  panel::SolverOptions options;
  panel::BoundarySurface surface;
  std::vector<rao::BodyFrame> frames;
  bool all_global = true;
  double resolved = 0.0;  // the highest frequency the mesh resolves (rad/s)
};

// The meshes, their checks and hydrostatics into `result`, and the surface to solve on.
PreparedRun prepare_run(const RunSpec& spec, RunResult& result) {
  result.warnings = spec.notes;
  const bool several = spec.bodies.size() > 1;
  std::vector<meshes::Mesh> placed;
  std::vector<rao::BodyFrame> frames;
  bool all_global = true;
  for (std::size_t b = 0; b < spec.bodies.size(); ++b) {
    const BodySpec& body = spec.bodies[b];
    const std::string who = several ? "body \"" + body.name + "\": " : "";
    BuiltMesh built = build_mesh(spec, body);
    const std::optional<rao::BodyFrame>& frame = body.mesh.body_frame;
    if (frame) {
      if (auto problem = meshes::wetted_surface_problem(built.mesh, body.mesh.lid_in_file)) {
        reject_placement(spec, body, *problem);
      }
    }
    const meshes::QualityReport quality = meshes::require_solvable(built.mesh);
    for (const auto& w : quality.warnings) result.warnings.push_back(who + w);

    meshes::HydrostaticsOptions hs_options;
    hs_options.rho = spec.rho;
    hs_options.g = spec.g;
    hs_options.mass = mass_properties(body, built.preset_mass);
    hs_options.integration = spec.hydrostatics;
    if (frame) hs_options.reference = Eigen::Vector3d(0.0, 0.0, frame->origin.z());
    meshes::Hydrostatics hs =
        meshes::compute_hydrostatics(built.body_axes ? *built.body_axes : built.mesh, hs_options);
    for (const auto& w : hs.warnings) result.warnings.push_back(who + w);
    if (frame && states_mass(body) && !held_in_heave(spec, b)) {
      if (auto problem = meshes::equilibrium_problem(hs)) reject_placement(spec, body, *problem);
    }
    result.hydrostatics.push_back(std::move(hs));
    frames.push_back(frame.value_or(rao::BodyFrame{}));
    all_global = all_global && frames.back().is_global();
    placed.push_back(std::move(built.mesh));
  }

  panel::SolverOptions options;
  options.rho = spec.rho;
  options.g = spec.g;
  options.depth = spec.depth;
  options.use_symmetry = std::all_of(spec.bodies.begin(), spec.bodies.end(),
                                     [](const BodySpec& body) { return body.mesh.use_symmetry; });
  options.remove_irregular_frequencies = spec.remove_irregular_frequencies;
  options.lid_panel_size = spec.lid_panel_size;
  options.method = spec.solver_method;
  options.validate();
  panel::BoundarySurface surface = several ? panel::build_boundary_surface(placed, options)
                                           : panel::build_boundary_surface(placed.front(), options);
  result.mesh = several ? meshes::join(placed) : std::move(placed.front());
  if (several) result.body_meshes = std::move(placed);
  const int copies = surface.symmetry.copies();
  result.body_panels = surface.body.count() * copies;
  result.lid_panels = surface.lid.count() * copies;
  result.unknowns = surface.unknowns();
  const double resolved = panel::highest_resolved_omega(surface, options);
  if (!spec.omega.empty() && *std::max_element(spec.omega.begin(), spec.omega.end()) > resolved) {
    std::ostringstream w;
    w << "frequencies above " << resolved << " rad/s (" << resolved / (2 * std::numbers::pi)
      << " Hz) have waves shorter than 6 median panels: their damping and excitation are "
         "under-resolved (B may turn negative); refine the mesh to go higher";
    result.warnings.push_back(w.str());
  }
  return PreparedRun{options, std::move(surface), std::move(frames), all_global, resolved};
}

// The tables from the sweep, their guards, the RAOs, the mean drift and the field points.
void finish_run(const RunSpec& spec, const PreparedRun& run, const panel::SweepResult& sweep,
                RunResult& result) {
  result.failed = sweep.failed;
  for (const panel::FrequencyResult& f : sweep.solved) result.solver_reports.push_back({f.omega, f.solver});
  result.database = to_database(spec, result.mesh, sweep, result.hydrostatics);
  // About the global origin, as solved; throws for an impossible added mass, before any file.
  result.plausibility = rao::check_plausibility(
      result.database, body_scale(result.mesh, run.resolved, result.lid_panels > 0));
  for (const auto& w : result.plausibility) result.warnings.push_back(w.message);
  if (!run.all_global) rao::express_in_body_frames(result.database, run.frames);
  if (result.database.frequency_count() == 0) return;
  if (spec.wamit_files.motions) {
    result.raos = rao::compute_raos(result.database, motion_model(spec));
  } else if (wants_drift_or_points(spec)) {
    throw InputError(spec.source.string(), 0, "motions",
                     "the mean drift and the field points need the motions of the body");
  }
  const Eigen::MatrixXd to_global = rao::body_to_global_motions(run.frames);
  if (spec.mean_drift) add_mean_drift(run.surface, sweep, run.options, to_global, result.database);
  if (!spec.field_points.empty()) {
    result.field_points = field_point_table(run.surface, sweep, spec.field_points,
                                            spec.field_point_velocities, run.options, to_global,
                                            result.database);
  }
}

}  // namespace

std::optional<RunResult> run_case(const RunSpec& spec, const ProcessGroup& processes,
                                  const panel::SweepProgress& progress,
                                  const Cancellation* cancel, SweepCheckpoint* checkpoint) {
  HYDROBEM_VERIFY(!checkpoint || processes.size() == 1, "a checkpoint of several processes");
  RunResult result;
  std::optional<PreparedRun> run;
  panel::SweepRequest request;
  request.omega = spec.omega;
  request.headings_deg = spec.headings_deg;
  request.zero_frequency_limit = spec.frequency_limits;
  request.infinite_frequency_limit = spec.frequency_limits;
  // Every process builds the surface (an error on any of them stops all, rank 0 saying why),
  // whose method decides how the frequencies are chained and therefore shared.
  std::exception_ptr error;
  try {
    run.emplace(prepare_run(spec, result));
  } catch (...) {
    error = std::current_exception();
  }
  throw_errors_together(processes, error);
  const auto start = std::chrono::steady_clock::now();
  const std::optional<panel::SweepResult> sweep =
      checkpoint ? std::optional(checkpointed_sweep(*checkpoint, run->surface, request,
                                                    run->options, wants_drift_or_points(spec),
                                                    progress, cancel))
                 : distributed_sweep(
                       processes, request, panel::warm_start_chain(run->surface, run->options),
                       wants_drift_or_points(spec), [&](const panel::SweepRequest& share) {
                         return panel::solve_sweep(run->surface, share, run->options, progress,
                                                   cancel);
                       });
  if (!sweep) return std::nullopt;  // another rank than 0: its share is with rank 0
  result.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (cancel && cancel->requested()) {
    throw Cancelled(spec.omega.size(), spec.omega.size(), "frequencies");
  }
  finish_run(spec, *run, *sweep, result);
  return result;
}

RunResult run_case(const RunSpec& spec, const panel::SweepProgress& progress,
                   const Cancellation* cancel, SweepCheckpoint* checkpoint) {
  return std::move(*run_case(spec, SingleProcess(), progress, cancel, checkpoint));
}

std::string solver_report_text(const RunResult::FrequencySolverReport& report) {
  const panel::SolverReport& s = report.solver;
  std::ostringstream text;
  text.precision(6);
  text << "omega = " << report.omega << " rad/s: " << panel::to_string(s.method);
  text.precision(3);
  if (s.method == panel::SolveMethod::Iterative || s.direct_fallback) {
    text << (s.direct_fallback ? " after GMRES did not converge: iterations" : ", GMRES iterations");
    for (int it : s.iterations) text << ' ' << it;
    text << " (per symmetry class), largest residual " << s.max_residual;
  }
  text << ", compression ratio " << s.compression_ratio << ", operators "
       << s.operator_memory_bytes / 1e6 << " MB";
  return text.str();
}

std::vector<std::filesystem::path> write_outputs(const RunSpec& spec, const RunResult& result) {
  std::vector<std::filesystem::path> files;
  const rao::HydroDatabase& db = result.database;
  if (db.frequency_count() == 0) return files;
  std::error_code error;
  std::filesystem::create_directories(spec.output_folder, error);
  if (error) {
    throw InputError(spec.source.string(), 0, "output.folder",
                     "cannot create " + spec.output_folder.string() + ": " + error.message());
  }
  const std::filesystem::path prefix = spec.output_folder / spec.output_prefix;
  const auto with = [&](const std::string& suffix) {
    return std::filesystem::path(prefix.string() + suffix);
  };
  if (spec.wants(OutputFormat::Wamit)) {
    rao::WamitWriteOptions options;
    options.header = spec.wamit_header;
    options.files = spec.wamit_files;
    rao::write_wamit_tables(db, prefix, options);
    const rao::WamitFileSwitches& on = spec.wamit_files;
    const std::pair<const char*, bool> written[] = {
        {".1", on.radiation},
        {".2", on.haskind && !db.haskind.empty()},
        {".3", on.diffraction && !db.excitation.empty()},
        {".3fk", on.diffraction && !db.froude_krylov.empty()},
        {".3sc", on.diffraction && !db.scattering.empty()},
        {".4", on.motions && !db.rao.empty()},
        {".8", on.far_field_drift && !db.mean_drift_far_field.empty()},
        {".9", on.near_field_drift && !db.mean_drift_near_field.empty()},
        {".hst", db.restoring.has_value()},   {".mmx", db.mass.has_value()}};
    for (const auto& [ext, present] : written) {
      if (present) files.push_back(with(ext));
    }
    rao::write_wamit_out(db, with(".out"), wamit_out_info(spec, result));
    files.push_back(with(".out"));
  }
  if (spec.wants(OutputFormat::Csv)) {
    rao::write_database_csv(db, prefix);
    files.push_back(with("_radiation.csv"));
    if (!db.excitation.empty()) files.push_back(with("_excitation.csv"));
    if (!db.rao.empty()) files.push_back(with("_rao.csv"));
  }
  if (!result.field_points.points.empty()) {
    rao::write_field_point_csv(result.field_points, with("_field_points.csv"));
    files.push_back(with("_field_points.csv"));
  }
  if (spec.wants(OutputFormat::Plots)) {
    for (auto& file : rao::write_database_plots(db, prefix)) files.push_back(std::move(file));
  }
  if (spec.wants(OutputFormat::Netcdf)) {
    rao::write_netcdf(db, with(".nc"), rao::NetcdfOptions{});
    files.push_back(with(".nc"));
  }
  if (spec.wants(OutputFormat::Mesh)) {
    meshes::write_gdf(result.mesh, with("_mesh.gdf").string());
    files.push_back(with("_mesh.gdf"));
    for (std::size_t b = 0; b < result.body_meshes.size(); ++b) {  // as the .out names them
      const auto path = with("_" + spec.bodies[b].name + "_mesh.gdf");
      meshes::write_gdf(result.body_meshes[b], path.string());
      files.push_back(path);
    }
  }
  return files;
}

}  // namespace hydrobem::run
