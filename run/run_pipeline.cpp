#include "run/run_pipeline.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.hpp"
#include "meshes/gdf_io.hpp"
#include "meshes/generators.hpp"
#include "meshes/mesh_io.hpp"
#include "meshes/mesh_quality.hpp"
#include "meshes/placement_checks.hpp"
#include "meshes/tanker_hull.hpp"
#include "panel/boundary_surface.hpp"
#include "panel/field_points.hpp"
#include "panel/mean_drift.hpp"
#include "panel/mesh_resolution.hpp"
#include "panel/source_formulation.hpp"
#include "rao/body_frame.hpp"
#include "rao/csv_tables.hpp"
#include "rao/netcdf_dataset.hpp"
#include "rao/plots.hpp"
#include "rao/rigid_body_mass.hpp"
#include "rao/wamit_out_writer.hpp"
#include "rao/wamit_writer.hpp"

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
      return meshes::generate_tanker(o);
    }
    case Kind::EssoOsaka: {
      meshes::EssoOsakaModel model = meshes::esso_osaka(m.panels, half);
      preset_mass = model.mass;
      return std::move(model.mesh);
    }
  }
  throw InputError("", 0, "mesh.generator", "unknown generator");
}

// The run's mass properties for the hydrostatics: the run file's keys, else the preset's, else
// mass = rho V (0), COG at the origin, no inertia.
meshes::MassProperties mass_properties(const RunSpec& spec,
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

rao::HydroDatabase to_database(const RunSpec& spec, const meshes::Mesh& mesh,
                               const panel::SweepResult& sweep, const meshes::Hydrostatics& hs) {
  rao::HydroDatabase db;
  db.name = spec.output_prefix;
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
  db.restoring = Eigen::MatrixXd(hs.restoring);
  if (spec.mass.mass_matrix) {
    db.mass = *spec.mass.mass_matrix;
  } else if (spec.mass.radii_about_origin) {
    db.mass = rao::rigid_body_mass_matrix(hs.mass, hs.cog, *spec.mass.radii_about_origin);
  } else {
    db.mass = Eigen::MatrixXd(hs.mass_matrix);
  }
  db.displaced_volumes = hs.volume_estimates;
  db.center_of_buoyancy = hs.center_of_buoyancy;
  db.center_of_gravity = hs.cog;
  return db;
}

// Mean drift per solved frequency from its potentials and the RAOs just computed (the free body
// of the run, its moorings included). The far field has surge, sway and yaw only: the database
// keeps 0 for the other modes (rao/hydro_database.hpp), as WAMIT's .8 leaves them out.
void add_mean_drift(const panel::BoundarySurface& surface, const panel::SweepResult& sweep,
                    const panel::SolverOptions& options, rao::HydroDatabase& db) {
  const panel::Matrix6d mass = *db.mass;
  for (std::size_t k = 0; k < sweep.solved.size(); ++k) {
    const panel::MeanDrift drift = panel::compute_mean_drift(surface, sweep.solved[k],
                                                             db.heading_deg, db.rao[k], mass, options);
    if (!std::isfinite(options.depth)) {  // the far field is derived for deep water only
      Eigen::MatrixXd far = drift.far_field;
      far.middleRows(2, 3).setZero();  // heave, roll, pitch: no far-field expression
      db.mean_drift_far_field.push_back(far);
    }
    db.mean_drift_near_field.push_back(drift.near_field);
  }
}

// Pressure and elevation at the field points for every solved frequency, with the RAOs, and the
// fluid velocity from the source formulation when asked for.
rao::FieldPointTable field_point_table(const panel::BoundarySurface& surface,
                                       const panel::SweepResult& sweep,
                                       const std::vector<Eigen::Vector3d>& points, bool velocities,
                                       const panel::SolverOptions& options,
                                       const rao::HydroDatabase& db) {
  rao::FieldPointTable table;
  table.points = points;
  table.omega = db.omega;
  table.heading_deg = db.heading_deg;
  for (std::size_t k = 0; k < sweep.solved.size(); ++k) {
    const panel::FieldPointValues values = panel::field_point_values(
        panel::field_point_potentials(surface, sweep.solved[k], db.heading_deg, points, options),
        db.rao[k], options.rho, options.g);
    table.diffraction_pressure.push_back(values.diffraction_pressure);
    table.pressure.push_back(values.pressure);
    table.elevation.push_back(values.elevation);
    if (!velocities) continue;
    const panel::SourceSolution sources =
        panel::solve_source_formulation(surface, sweep.solved[k].omega, db.heading_deg, options);
    const panel::FieldPointVelocities v = panel::field_point_velocities(
        panel::source_field(surface, sources, points, options), sources, points, db.rao[k], options);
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
// from it).
rao::WamitOutInfo wamit_out_info(const RunSpec& spec, const RunResult& result) {
  rao::WamitOutInfo info;
  std::string gdf = spec.output_prefix + "_mesh.gdf";
  if (spec.mesh.file) {
    const std::string ext = spec.mesh.file->extension().string();
    if (ext == ".gdf" || ext == ".GDF") gdf = spec.mesh.file->filename().string();
  }
  std::replace_if(
      gdf.begin(), gdf.end(), [](unsigned char c) { return std::isspace(c) || c == '/'; }, '_');
  info.geometry_file = gdf;
  info.geometry_title = result.mesh.name;
  info.run_title = spec.title;
  info.body_panels = result.body_panels;
  info.lid_panels = result.lid_panels;
  info.warnings = result.warnings;
  for (const auto& f : result.failed) {
    info.warnings.push_back("omega = " + std::to_string(f.omega) + " rad/s failed: " + f.reason);
  }
  return info;
}

std::string position_text(const rao::BodyFrame& frame) {
  std::ostringstream text;
  text.precision(6);
  text << "(" << frame.origin.x() << ", " << frame.origin.y() << ", " << frame.origin.z()
       << ") m with heading " << frame.heading_deg << " deg";
  return text.str();
}

[[noreturn]] void reject_placement(const RunSpec& spec, const std::string& problem) {
  throw InputError(spec.source.string(), 0, spec.mesh.position_key,
                   "the body placed at " + position_text(*spec.mesh.body_frame) +
                       " makes no sense, so nothing was solved: " + problem);
}

// The run states the body's mass (else it is rho V and floats by construction).
bool states_mass(const RunSpec& spec) {
  return spec.mass.mass.has_value() || spec.mass.mass_matrix.has_value();
}

// External stiffness in heave (a mooring or tendons) may hold a body whose mass is not rho V.
bool held_in_heave(const RunSpec& spec) {
  return spec.external_stiffness.size() > 0 && spec.external_stiffness(2, 2) != 0.0;
}

// The body's size about the global origin for the plausibility guards: mirror images keep the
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

}  // namespace

BuiltMesh build_mesh(const RunSpec& spec) {
  BuiltMesh built;
  built.mesh = spec.mesh.given  ? *spec.mesh.given
               : spec.mesh.file ? meshes::read_mesh(spec.mesh.file->string())
                                : generate(spec.mesh, built.preset_mass);
  if (spec.mesh.body_frame) {
    if (!spec.mesh.transform.is_identity()) {
      throw InputError(spec.source.string(), 0, "mesh.transform",
                       "a body placed by its own position is not transformed as well");
    }
    const rao::BodyFrame& frame = *spec.mesh.body_frame;
    meshes::TransformOptions level;
    level.translation = {0.0, 0.0, frame.origin.z()};
    built.body_axes = meshes::place_body(built.mesh, level);
    meshes::TransformOptions placement;
    placement.heading_deg = frame.heading_deg;
    placement.translation = frame.origin;
    built.mesh = meshes::place_body(built.mesh, placement);
  } else if (!spec.mesh.transform.is_identity()) {
    built.mesh = meshes::transform(built.mesh, spec.mesh.transform);
  }
  return built;
}

meshes::MainDimensions run_file_main_dimensions(const std::filesystem::path& run_file) {
  return meshes::wetted_main_dimensions(build_mesh(read_run_file(run_file)).mesh);
}

RunResult run_case(const RunSpec& spec, const panel::SweepProgress& progress,
                   const Cancellation* cancel) {
  RunResult result;
  result.warnings = spec.notes;
  BuiltMesh built = build_mesh(spec);
  result.mesh = std::move(built.mesh);
  const std::optional<rao::BodyFrame>& frame = spec.mesh.body_frame;
  if (frame) {
    if (auto problem = meshes::wetted_surface_problem(result.mesh, spec.mesh.lid_in_file)) {
      reject_placement(spec, *problem);
    }
  }
  const meshes::QualityReport quality = meshes::require_solvable(result.mesh);
  result.warnings.insert(result.warnings.end(), quality.warnings.begin(), quality.warnings.end());

  meshes::HydrostaticsOptions hs_options;
  hs_options.rho = spec.rho;
  hs_options.g = spec.g;
  hs_options.mass = mass_properties(spec, built.preset_mass);
  hs_options.integration = spec.hydrostatics;
  if (frame) hs_options.reference = Eigen::Vector3d(0.0, 0.0, frame->origin.z());
  result.hydrostatics =
      meshes::compute_hydrostatics(built.body_axes ? *built.body_axes : result.mesh, hs_options);
  for (const auto& w : result.hydrostatics.warnings) result.warnings.push_back(w);
  if (frame && states_mass(spec) && !held_in_heave(spec)) {
    if (auto problem = meshes::equilibrium_problem(result.hydrostatics)) {
      reject_placement(spec, *problem);
    }
  }

  panel::SolverOptions options;
  options.rho = spec.rho;
  options.g = spec.g;
  options.depth = spec.depth;
  options.use_symmetry = spec.mesh.use_symmetry;
  options.remove_irregular_frequencies = spec.remove_irregular_frequencies;
  options.validate();
  const panel::BoundarySurface surface = panel::build_boundary_surface(result.mesh, options);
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

  panel::SweepRequest request;
  request.omega = spec.omega;
  request.headings_deg = spec.headings_deg;
  request.zero_frequency_limit = spec.frequency_limits;
  request.infinite_frequency_limit = spec.frequency_limits;
  const auto start = std::chrono::steady_clock::now();
  const panel::SweepResult sweep = panel::solve_sweep(surface, request, options, progress, cancel);
  result.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.failed = sweep.failed;
  if (cancel && cancel->requested()) {
    throw Cancelled(spec.omega.size(), spec.omega.size(), "frequencies");
  }

  result.database = to_database(spec, result.mesh, sweep, result.hydrostatics);
  // About the global origin, as solved; throws for an impossible added mass, before any file.
  result.plausibility = rao::check_plausibility(
      result.database, body_scale(result.mesh, resolved, result.lid_panels > 0));
  for (const auto& w : result.plausibility) result.warnings.push_back(w.message);
  const bool global_frame = !frame || frame->is_global();
  if (!global_frame) rao::express_in_body_frame(result.database, *frame);
  if (result.database.frequency_count() > 0) {
    if (spec.wamit_files.motions) {
      rao::MotionModel model;
      model.external_damping = spec.external_damping;
      model.external_stiffness = spec.external_stiffness;
      model.quadratic_damping = spec.quadratic_damping;
      model.wave_amplitude = spec.wave_amplitude;
      result.raos = rao::compute_raos(result.database, model);
    } else if (spec.mean_drift || !spec.field_points.empty()) {
      throw InputError(spec.source.string(), 0, "motions",
                       "the mean drift and the field points need the motions of the body");
    }
    if (!global_frame && (spec.mean_drift || !spec.field_points.empty())) {
      result.warnings.push_back(
          "the mean drift and the field points are computed for a body at the global origin "
          "only: not computed for this body, placed at " + position_text(*frame));
    } else if (spec.mean_drift) {
      add_mean_drift(surface, sweep, options, result.database);
    }
    if (global_frame && !spec.field_points.empty()) {
      result.field_points = field_point_table(surface, sweep, spec.field_points,
                                              spec.field_point_velocities, options, result.database);
    }
  }
  return result;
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
  }
  return files;
}

}  // namespace hydrobem::run
