#pragma once
// The run workflow of `hydrobem solve` and of python/'s `solve`: a RunSpec (run/run_file.hpp)
// in, every table and plot out.
//
//   mesh (file or generator, transform) -> quality check (meshes/mesh_quality.hpp)
//   -> hydrostatics (meshes/hydrostatics.hpp: C, V, COB, mass matrix)
//   -> boundary surface and frequency sweep (panel/)
//   -> rao::HydroDatabase (dimensional SI, DESIGN.md conventions) -> plausibility guards
//      (rao/plausibility.hpp) -> RAOs (rao/equations_of_motion)
//   -> mean drift (panel/mean_drift.hpp) and field points (panel/field_points.hpp) on request
//   -> files: WAMIT .out .1 .2 .3 .3fk .3sc .4 .8 .9 .hst .mmx, CSV tables (field points included),
//      SVG plots, the mesh as .gdf.
//
// Nothing here prints: warnings and failures come back as data and the caller
// (apps/solve_command.cpp, python/) shows them. Every file is written atomically
// (core/atomic_file.hpp), and only after the whole sweep, so an interrupted or failed run leaves
// no truncated file behind.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "run/run_file.hpp"
#include "run/sweep_checkpoint.hpp"
#include "core/cancellation.hpp"
#include "core/process_group.hpp"
#include "meshes/hydrostatics.hpp"
#include "meshes/mesh.hpp"
#include "meshes/mesh_operations.hpp"
#include "panel/frequency_sweep.hpp"
#include "rao/equations_of_motion.hpp"
#include "rao/field_point_csv.hpp"
#include "rao/hydro_database.hpp"
#include "rao/plausibility.hpp"

namespace hydrobem::run {

// The mesh of one body of the run, as stored (half when the generator makes use of symmetry),
// with its transform applied or put in place (MeshSpec::body_frame). Also returns the preset
// mass properties of the esso-osaka generator.
struct BuiltMesh {
  meshes::Mesh mesh;
  // With a body frame: the body in its own axes, moved vertically so that the free surface is
  // z = 0, for the hydrostatics about the body origin (0, 0, XBODY(3)).
  std::optional<meshes::Mesh> body_axes;
  std::optional<meshes::MassProperties> preset_mass;
};
BuiltMesh build_mesh(const RunSpec& spec, const BodySpec& body);

// The main dimensions of a run file's wetted hull (meshes::wetted_main_dimensions of its mesh
// as built; of its first body when it has several): what an experiment whose [ship] names the run file but states no length_m, beam_m
// and draft_m gives the passing-ship suction (`hydrobem diagnose`, python's diagnose).
meshes::MainDimensions run_file_main_dimensions(const std::filesystem::path& run_file);

struct RunResult {
  meshes::Mesh mesh;                  // as solved (stored half or quarter when symmetric); for
                                      // several bodies, their placed meshes joined into one
  std::vector<meshes::Mesh> body_meshes;  // several bodies: each placed mesh (written apart)
  std::size_t body_panels = 0;        // of the full body (of all bodies)
  std::size_t lid_panels = 0;         // of the full body, generated or from the mesh
  std::size_t unknowns = 0;           // per symmetry class, as solved
  std::vector<meshes::Hydrostatics> hydrostatics;  // one per body, about its origin
  rao::HydroDatabase database;        // solved frequencies only, RAOs filled in
  std::vector<panel::FailedFrequency> failed;
  // How each solved frequency's systems were solved, in the database's order.
  struct FrequencySolverReport {
    double omega = 0.0;  // rad/s
    panel::SolverReport solver;
  };
  std::vector<FrequencySolverReport> solver_reports;
  rao::RaoSweepSummary raos;
  // Pressure and elevation at the run's [field_points], with the RAOs; empty without points.
  rao::FieldPointTable field_points;
  // The plausibility guards that fired (rao/plausibility.hpp); their messages are in `warnings`.
  std::vector<rao::PlausibilityWarning> plausibility;
  std::vector<std::string> warnings;  // mesh quality, hydrostatics, plausibility, with numbers
  double solve_seconds = 0.0;         // wall time of the frequency sweep
};

// Builds, checks and solves the run. `progress` is called after each frequency (done, total).
// Throws InputError for a bad mesh or options, and for a placed body that makes no sense
// (meshes/placement_checks.hpp), NumericalError for an added mass no body can have
// (rao/plausibility.hpp); a frequency that fails is recorded in `failed`.
// With `cancel` (set on SIGINT or SIGTERM by apps/interruption.hpp, on Ctrl-C by python/), the
// run stops between frequencies, and once more before the mean drift and field points, throwing
// Cancelled (core/cancellation.hpp) with the frequencies finished; nothing is written then.
// With `checkpoint` (run/sweep_checkpoint.hpp: `hydrobem solve`), every finished unit of the
// sweep is kept in it as it finishes, and the units an interrupted run kept there are taken back
// instead of solved again (resumed: the same result, bit for bit); `progress` then counts them
// as done, and Cancelled counts the frequencies kept.
RunResult run_case(const RunSpec& spec, const panel::SweepProgress& progress = {},
                   const Cancellation* cancel = nullptr, SweepCheckpoint* checkpoint = nullptr);

// The same run spread over the processes of `processes` (`mpirun -n P hydrobem solve`): every
// process builds the meshes and the surface, solves its share of the frequencies and limits
// (run/frequency_distribution.hpp), and rank 0 gathers them and does the rest alone (tables,
// guards, RAOs, mean drift, field points), returning what run_case(spec) returns; the other
// ranks return std::nullopt. `progress` counts the process's own share. An error on any rank,
// in its preparation or its share, is thrown on rank 0 (the lowest rank's first), a
// cancellation with the frequencies every rank finished. A checkpoint is for one process only
// (an internal error with several).
std::optional<RunResult> run_case(const RunSpec& spec, const ProcessGroup& processes,
                                  const panel::SweepProgress& progress = {},
                                  const Cancellation* cancel = nullptr,
                                  SweepCheckpoint* checkpoint = nullptr);

// One line of a frequency's solver report, as the .out and the summary print it: "omega = 1.2
// rad/s: iterative, GMRES iterations 14 12 (per symmetry class), largest residual 3.1e-09,
// compression ratio 1, operators 12.5 MB".
std::string solver_report_text(const RunResult::FrequencySolverReport& report);

// Writes the outputs `spec.formats` asks for into spec.output_folder (created when missing) and
// returns the files written. Nothing is written when the database has no frequency.
std::vector<std::filesystem::path> write_outputs(const RunSpec& spec, const RunResult& result);

}  // namespace hydrobem::run
