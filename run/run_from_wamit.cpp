#include "run/run_from_wamit.hpp"

#include <algorithm>
#include <cctype>

#include "core/error.hpp"
#include "meshes/gdf_io.hpp"
#include "rao/wamit_inputs.hpp"

namespace hydrobem::run {
namespace fs = std::filesystem;
namespace {

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

// IOPTN(1-9) of the .frc (WAMIT User Manual v7, sec. 4.3): 0 leaves an output out. Missing
// trailing values count as 0. (1) .1, (2) .2, (3) .3 with .3fk and .3sc, (4) the RAOs and .4,
// (8) and (9) the mean drift by momentum (.8) and pressure (.9), of the freely floating body, so
// only with the motions. (5) pressure and elevation, (6) velocities and (7) the control-surface
// drift are not outputs hydrobem writes: a note says so.
void apply_output_switches(const rao::ForceControl& frc, const fs::path& file, RunSpec& spec) {
  const auto option = [&](std::size_t i) { return i <= frc.ioptn.size() ? frc.ioptn[i - 1] : 0; };
  rao::WamitFileSwitches& on = spec.wamit_files;
  on.radiation = option(1) != 0;
  on.haskind = option(2) != 0;
  on.diffraction = option(3) != 0;
  on.motions = option(4) != 0;
  on.far_field_drift = option(8) != 0;
  on.near_field_drift = option(9) != 0;
  const auto note = [&](const std::string& text) { spec.notes.push_back(file.string() + ": " + text); };
  if (on.far_field_drift || on.near_field_drift) {
    if (on.motions) {
      spec.mean_drift = true;
    } else {
      note("IOPTN(8)/(9) ask for the mean drift of the freely floating body, which needs its "
           "motions, and IOPTN(4) = 0: no drift computed");
    }
  }
  const std::pair<int, const char*> unsupported[] = {
      {5, "the pressure and free-surface elevation"},
      {6, "the fluid velocity"},
      {7, "the mean drift by control-surface integration (.7; IOPTN(8) and (9) give .8 and .9)"}};
  for (const auto& [i, what] : unsupported) {
    if (option(static_cast<std::size_t>(i)) != 0) {
      note("IOPTN(" + std::to_string(i) + ") = " + std::to_string(option(static_cast<std::size_t>(i))) +
           " asks for " + what + ", which hydrobem does not write");
    }
  }
}

}  // namespace

bool is_wamit_input(const fs::path& path) {
  return upper(path.extension().string()) == ".POT" ||
         upper(path.filename().string()) == "FNAMES.WAM";
}

RunSpec run_spec_from_wamit(const fs::path& fnames_or_pot, const fs::path& output_folder) {
  const rao::WamitInputSet set = rao::read_wamit_input_set(fnames_or_pot);
  const std::string pot_file = fnames_or_pot.string();
  const auto& p = set.parameters;
  const auto& pot = set.pot;
  const auto reject = [&](const std::string& field, const std::string& message) {
    throw InputError(pot_file, 0, field, message);
  };
  if (pot.bodies.size() != 1) {
    reject("NBODY", std::to_string(pot.bodies.size()) + " bodies: hydrobem runs one body");
  }
  if (p.ilowhi != 0) {
    reject("ILOWHI", "higher-order panels (ILOWHI = 1) are not supported: give a low-order .gdf "
                     "(ILOWHI = 0)");
  }
  // The old POT layout gives IRR itself (lines 2-3), the standard one takes it from the .cfg.
  const int irr = pot.irr.value_or(p.irr);
  if (irr != 0 && irr != 1 && irr != 3) {
    reject("IRR", std::to_string(irr) + " is not supported (0, 1 or 3)");
  }
  const rao::PotBody& body = pot.bodies.front();
  for (int mode = 0; mode < 6; ++mode) {
    if (body.imode[mode] != 1) {
      reject("IMODE(" + std::to_string(mode + 1) + ")", "fixed modes are not supported (all 1)");
    }
  }

  RunSpec spec;
  spec.source = fnames_or_pot;
  spec.title = pot.title;
  if (body.gdf.empty()) reject("GDF", "the .pot names no geometry file");
  const fs::path gdf(body.gdf);
  const auto found =
      rao::find_file_ignoring_case(set.folder / gdf.parent_path(), gdf.filename().string());
  if (!found) reject("GDF", "no such file: " + (set.folder / gdf).string());
  spec.mesh.file = *found;
  // The .gdf is in body coordinates; XBODY puts the body in place (rao/body_frame.hpp).
  spec.mesh.body_frame = rao::BodyFrame{{body.xbody[0], body.xbody[1], body.xbody[2]}, body.xbody[3]};
  spec.mesh.position_key = "XBODY(1-4)";
  spec.mesh.lid_in_file = irr == 1;
  spec.g = meshes::read_gdf(spec.mesh.file->string()).gravity;
  spec.depth = pot.water_depth();

  const rao::PotFrequencies f = rao::omega_from_pot_values(pot, p.iperin, spec.g);
  for (double omega : f.omega) {
    if (omega > 0.0) spec.omega.push_back(omega);
  }
  std::sort(spec.omega.begin(), spec.omega.end());
  spec.omega.erase(std::unique(spec.omega.begin(), spec.omega.end()), spec.omega.end());
  if (spec.omega.empty()) reject("PER", "no finite frequency to solve");
  spec.frequency_limits = f.zero_frequency || f.infinite_frequency;
  spec.headings_deg = pot.heading_deg;
  if (spec.headings_deg.empty()) reject("NBETA", "no heading to solve");

  spec.remove_irregular_frequencies = irr != 0;
  spec.hydrostatics = meshes::HydrostaticsIntegration::PanelCentroid;
  if (set.frc) {
    const rao::ForceControl& frc = *set.frc;
    apply_output_switches(frc, set.frc_path, spec);
    if (frc.rho) spec.rho = *frc.rho;
    if (frc.layout == rao::FrcLayout::GyrationRadii) {
      spec.mass.cog = Eigen::Vector3d(0.0, 0.0, frc.vcg);
      spec.mass.radii_about_origin = frc.radii_of_gyration;
    } else {
      spec.mass.cog = frc.center_of_gravity;
      if (frc.mass) spec.mass.mass_matrix = *frc.mass;
      if (frc.external_damping) spec.external_damping = *frc.external_damping;
      if (frc.external_stiffness) spec.external_stiffness = *frc.external_stiffness;
    }
  }
  spec.output_folder = output_folder;
  // WAMIT names its outputs after the .pot file.
  const fs::path pot_path = upper(fnames_or_pot.extension().string()) == ".POT"
                                ? fnames_or_pot
                                : *rao::read_wamit_file_names(fnames_or_pot).pot;
  spec.output_prefix = pot_path.stem().string();
  spec.wamit_header = p.numhdr == 1;
  return spec;
}

}  // namespace hydrobem::run
