#pragma once
// The TOML run file of `hydrobem solve` and `hydrobem convergence`, read into a plain RunSpec.
//
// Layout (every table and key optional unless marked; units SI, angles in degrees):
//
//   title = "Esso Osaka, seed experiment"
//   [mesh]                    required: `file` OR `generator`
//   file = "hull.gdf"         any format meshes/mesh_io.hpp reads; relative to the run file
//   generator = "esso-osaka"  hemisphere | cylinder | barge | wigley | tanker | esso-osaka, with
//   panels = 1000             the full-body panel count and the generator's dimensions:
//                             radius, draft, length, beam, block_coefficient, bilge_radius,
//                             bow_length, stern_length, stern_fullness (meshes/generators.hpp,
//                             meshes/tanker_hull.hpp; each generator accepts only its own)
//   symmetry = true           solve on the symmetry planes of the mesh (results are identical)
//   transform = {heel_deg = 0, trim_deg = 0, translate = [0, 0, 0]}  meshes/mesh_operations.hpp
//   [environment]  depth = "infinite" | metres (> 0),  rho = 1025.0,  g = 9.80665
//   [frequencies]  required: unit = "rad/s" | "Hz" | "s" (period), then
//                  values = [...]  OR  start, stop and one of step, count (both ends included)
//   [headings]     required: values = [...] OR start, stop, step|count; each in [-360, 360]
//   [mass]         mass (kg; default rho V), cog = [x, y, z] (m), gyration_radii = [r44, r55,
//                  r66] (m, about axes through the COG) OR inertia = 3x3 (kg m^2, about the COG).
//                  For generator = "esso-osaka" the keys left out take the preset's values.
//   [damping]      external = 6x6 (kg/s, ...), quadratic = [6] (N s^2/m^2, N m s^2), and
//                  wave_amplitude (m, > 0, default 1) for the equivalent linearisation
//   [stiffness]    external = 6x6 (N/m, ...), e.g. a mooring
//   [solver]       lid = true (remove irregular frequencies), limits = true (A(0) and A(inf)),
//                  hydrostatics = "exact" | "centroid" (meshes/hydrostatics.hpp),
//                  drift = false (mean drift, far and near field: panel/mean_drift.hpp; WAMIT .8 .9),
//                  method = "auto" | "direct" | "iterative" (the linear solver: dense LU, or GMRES
//                  with the near-field preconditioner; auto: iterative above
//                  panel::kIterativeSystemSizeDeep / ...FiniteDepth unknowns per symmetry class,
//                  the LU for a frequency whose GMRES stalls; panel/solver_options.hpp)
//   [[bodies]]     several bodies solved together instead of [mesh], [mass], [damping] external
//                  and quadratic, and [stiffness] (below); [damping] may keep wave_amplitude
//   [[connections]] linear springs and dampers between two bodies (rao/body_connections.hpp)
//   [field_points] points = [[x, y, z], ...] (m, z <= 0): pressure and elevation there, written
//                  to <prefix>_field_points.csv (panel/field_points.hpp, rao/field_point_csv.hpp);
//                  velocities = false: also the fluid velocity there, from the source formulation
//                  (panel/source_formulation.hpp: a second assembly and LU per frequency)
//   [output]       folder = "results" (relative to the run file), prefix (default: run file stem),
//                  formats = ["wamit", "csv", "plots", "mesh", "netcdf"] (default: all of them)
//
// Several bodies (WAMIT's NBODY > 1; each body's modes 6b + 1 .. 6b + 6 in the outputs, about its
// own origin in its own axes, as WAMIT writes them):
//   [[bodies]]     name = "float" (default "body1", "body2", ...; unique), file OR generator
//                  with panels and dimensions as in [mesh], symmetry (the planes are used only
//                  when every placed body keeps them), in the body's own coordinates
//   xbody = [x, y, z]   the body origin in global coordinates (m; WAMIT's XBODY(1-3))
//   phibody = 0.0       its x axis from the global X axis (deg; WAMIT's XBODY(4), PHIBODY)
//   modes = [1, 1, 1, 1, 1, 1]  WAMIT's IMODE: 0 holds the body in that mode; all 0 is a fixed
//                  body (a quay wall, a neighbour held still), which needs no mass
//   [bodies.mass]  as [mass], in the body's own coordinates
//   [bodies.damping] external = 6x6, quadratic = [6];  [bodies.stiffness] external = 6x6
//   Each body gets its own lid ([solver] lid). The mean drift: each body's by pressure (.9),
//                  the total on all bodies by momentum (.8); field points: the whole problem's.
//   [[connections]] bodies = ["float", "spar"] (names or 1-based numbers), points = [[x, y, z],
//                  [x, y, z]] (m, each in its own body's coordinates), stiffness = k (N/m),
//                  damping = c (N s/m), axis = [ex, ey, ez] (global axes; left out: every
//                  direction), as WEC-Sim's translational PTO
//
// Every problem is an InputError naming the run file, the line of the key and the dotted key:
// unknown keys, wrong types, out-of-range values, a missing mesh file.
#include <array>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "meshes/generators.hpp"
#include "meshes/hydrostatics.hpp"
#include "meshes/mass_properties.hpp"
#include "meshes/mesh.hpp"
#include "meshes/mesh_operations.hpp"
#include "panel/solver_options.hpp"
#include "rao/body_connections.hpp"
#include "rao/body_frame.hpp"
#include "rao/wamit_writer.hpp"

namespace hydrobem::run {

enum class FrequencyUnit { RadiansPerSecond, Hertz, PeriodSeconds };
std::string to_string(FrequencyUnit unit);                   // "rad/s", "Hz", "s"
FrequencyUnit frequency_unit_from_string(std::string_view text);  // InputError if unknown

enum class OutputFormat { Wamit, Csv, Plots, Mesh, Netcdf };
// "wamit", "csv", "plots", "mesh", "netcdf"
std::string to_string(OutputFormat format);
OutputFormat output_format_from_string(std::string_view text);

// Generator dimensions as the run file gives them; a dimension left out keeps the generator's
// default (meshes/generators.hpp, meshes/tanker_hull.hpp).
struct GeneratorDimensions {
  std::optional<double> radius, draft, length, beam, block_coefficient, bilge_radius, bow_length,
      stern_length, stern_fullness;
};

struct MeshSpec {
  std::optional<std::filesystem::path> file;  // absolute, or relative to the working directory
  std::optional<meshes::Mesh> given;          // a mesh built in code (python/), instead of a file
  std::optional<meshes::GeneratorKind> generator;
  std::size_t panels = 1000;                  // full-body target for a generator
  bool even_panels = false;                   // tanker, esso-osaka: meshes::TankerOptions::even_panels
  GeneratorDimensions dimensions;
  meshes::TransformOptions transform;
  bool use_symmetry = true;
  // A mesh in the body's own coordinates, put in place as WAMIT's XBODY does (set by the WAMIT
  // route, run/run_from_wamit.hpp): the lid is recognised after placing (meshes::place_body),
  // the coefficients are about the body origin in body axes (rao/body_frame.hpp) and the mass
  // properties are in body coordinates. Not combined with `transform`.
  std::optional<rao::BodyFrame> body_frame;
  bool lid_in_file = false;   // the file holds its lid panels (WAMIT IRR = 1)
  std::string position_key;   // where the position was given, named when it is refused
};

// Mass properties as given; what is absent is filled in by the pipeline (rho V, the preset).
struct MassSpec {
  std::optional<double> mass;                   // kg
  std::optional<Eigen::Vector3d> cog;           // m
  std::optional<Eigen::Vector3d> gyration_radii;  // m, about the COG
  std::optional<Eigen::Matrix3d> inertia;       // kg m^2, about the COG
  // A WAMIT .frc (IALTFRC = 1) gives radii of gyration about the ORIGIN (XPRDCT, signed
  // products); when set, the mass matrix is built from them (rao/rigid_body_mass.hpp).
  std::optional<Eigen::Matrix3d> radii_about_origin;
  std::optional<Eigen::MatrixXd> mass_matrix;   // a full 6x6 (WAMIT .frc IALTFRC = 2), about O
};

// One body of the run: its mesh and placement, the modes it may move in, its mass properties
// and its external matrices (about the body origin, in body axes when placed by a body frame).
struct BodySpec {
  std::string name;  // [[bodies]] name; "" for the one body of [mesh] or of a one-body .pot
  // Where it was given, named in errors: "mesh", "bodies[2]" (1-based), "body 2" (a .pot).
  std::string key = "mesh";
  MeshSpec mesh;
  MassSpec mass;
  std::array<bool, 6> fixed{};         // WAMIT IMODE = 0: held in that mode
  Eigen::MatrixXd external_damping;    // 6x6 or empty
  Eigen::MatrixXd external_stiffness;  // 6x6 or empty
  Eigen::VectorXd quadratic_damping;   // 6 or empty
  bool is_fixed() const;  // every mode held
};

struct RunSpec {
  std::filesystem::path source;  // the run file ("" when built from a WAMIT input set)
  std::string title;
  std::vector<BodySpec> bodies;  // one ([mesh]) or several ([[bodies]], NBODY > 1)
  std::vector<rao::BodyConnection> connections;  // between bodies ([[connections]])
  // External matrices coupling bodies (6N x 6N, zero diagonal blocks; or empty): the blocks
  // between two bodies of a WAMIT .frc's EXDAMP and EXSTIF.
  Eigen::MatrixXd coupling_damping, coupling_stiffness;
  double depth = std::numeric_limits<double>::infinity();  // m; inf = deep water
  double rho = 1025.0;
  double g = 9.80665;
  std::vector<double> omega;         // rad/s, ascending, distinct, > 0
  std::vector<double> headings_deg;  // in [-360, 360]
  double wave_amplitude = 1.0;         // m
  bool remove_irregular_frequencies = true;
  double lid_panel_size = 0.0;  // m, of a generated lid ([solver] lid_panel_size); 0 = automatic
  bool frequency_limits = true;
  bool mean_drift = false;  // [solver] drift: the mean drift force, far and near field
  panel::SolveMethod solver_method = panel::SolveMethod::Auto;  // [solver] method; WAMIT's ISOLVE
  std::vector<Eigen::Vector3d> field_points;  // [field_points] points (m), in the water
  bool field_point_velocities = false;        // [field_points] velocities
  meshes::HydrostaticsIntegration hydrostatics = meshes::HydrostaticsIntegration::Exact;
  std::filesystem::path output_folder;  // absolute, or relative to the working directory
  std::string output_prefix;
  std::vector<OutputFormat> formats{OutputFormat::Wamit, OutputFormat::Csv, OutputFormat::Plots,
                                    OutputFormat::Mesh, OutputFormat::Netcdf};
  // Names the WAMIT files as WAMIT does (prefix.1 ...) and writes a header line (NUMHDR = 1).
  bool wamit_header = false;
  // Which WAMIT tables are written, as a WAMIT .frc's IOPTN decides (run/run_from_wamit.hpp);
  // a run file writes every one it has. `wamit_files.motions` off: no RAOs are computed (so no
  // mass or inertia is needed), no .4 and no drift.
  rao::WamitFileSwitches wamit_files;
  // What the input asks for that this run does not do, with the reason (passed on as warnings).
  std::vector<std::string> notes;

  bool wants(OutputFormat format) const;
};

// Reads and checks a run file. Throws InputError (file, line, key, rule) for the first problem.
RunSpec read_run_file(const std::filesystem::path& path);

// Checks a RunSpec built in code (python/) by the rules read_run_file applies to a run file's
// values, each problem an InputError naming the run file's dotted key: one mesh source, omega
// finite, > 0, ascending and distinct, headings in [-360, 360], depth, rho, g, the mass and its
// radii, the 6x6 matrices, quadratic damping >= 0, wave_amplitude > 0, field points in the water.
void validate(const RunSpec& spec);

// The dimensions the generator `kind` accepts, by their run-file keys ("radius", ...).
std::vector<std::string_view> generator_dimensions(meshes::GeneratorKind kind);

// Sets mesh.dimensions' `key` for the generator mesh.generator; InputError (field `key`) when
// that generator has no such dimension or the value is not > 0 (bilge_radius may be 0).
void set_generator_dimension(MeshSpec& mesh, std::string_view key, double value);

// omega (rad/s) of a value in `unit`: Hz -> 2 pi f, period T (s) -> 2 pi / T.
double to_omega(double value, FrequencyUnit unit);

}  // namespace hydrobem::run
