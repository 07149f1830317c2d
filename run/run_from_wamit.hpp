#pragma once
// A RunSpec (run/run_file.hpp) from a WAMIT input set, so that `hydrobem solve case.pot` or
// `hydrobem solve fnames.wam` runs a WAMIT user's case unchanged (WAMIT User Manual v7.4,
// chapter 4; readers in rao/wamit_inputs.hpp):
//
//   .pot  HBOT -> depth; PER (units per IPERIN, .cfg) -> omega, PER = 0 / < 0 -> the limits;
//         BETA -> headings; NBODY bodies (standard layout; the old one has one by its form), each
//         with IMODE (0 holds the body in that mode) and its .gdf (looked up case-insensitively beside the .pot, as
//         WAMIT on Windows finds it), in body coordinates, put in place by XBODY (origin x, y, z
//         and heading): coefficients about the body origin in body axes, as WAMIT gives them
//         (rao/body_frame.hpp); a placement that makes no sense is refused
//         (meshes/placement_checks.hpp). The old layout (IALTPOT = 1, with ISOR and IRR in the
//         .pot) names no .gdf: it is the one fnames.wam names, as WAMIT takes it, also when the
//         .pot is given directly (the fnames.wam beside it)
//   .cfg  IRR: 0 no lid, 1 the lid panels of the .gdf (those in the free surface once the body
//         is placed), 3 a generated lid; NUMHDR -> header line
//   .frc  IALTFRC = 1: VCG and the radii of gyration XPRDCT about the body origin, mass = rho V;
//         IALTFRC = 2: RHO, XCG, the mass matrix and the external damping and stiffness; one
//         block per body for NBODY > 1 (VCG and XPRDCT, or XCG; 6 NBODY square matrices whose
//         blocks between bodies couple them);
//         IOPTN(1-9) decide what is computed and written: (1) .1, (2) .2, (3) .3 .3fk .3sc,
//         (4) the RAOs and .4 (0: none computed, so no inertia is needed), (8) .8 and (9) .9, the
//         mean drift of the free body (with the motions only); (5)-(7) are noted as not written
//   .gdf  GRAV -> g, ULEN -> the length scale of the output files
//
// Outputs are named as WAMIT's (prefix.1, .3, .hst, .4, ... with prefix the .pot's stem) in
// `output_folder`. Hydrostatics use WAMIT's one-point-per-panel rule so that .hst matches
// WAMIT's. rho is the .frc's RHO, else 1025 kg/m^3 (WAMIT's non-dimensional files do not depend on
// it). What hydrobem cannot run as WAMIT would is an InputError naming the file and the WAMIT
// parameter: higher-order panels (ILOWHI = 1), IRR other than 0, 1, 3, a mass matrix coupling
// two bodies. Several bodies: their modes 6 (b - 1) + 1 .. 6 b, each about its own origin.
#include <filesystem>

#include "run/run_file.hpp"

namespace hydrobem::run {

RunSpec run_spec_from_wamit(const std::filesystem::path& fnames_or_pot,
                            const std::filesystem::path& output_folder);

// True when `path` names a WAMIT input set (.pot, or a file called fnames.wam), any case.
bool is_wamit_input(const std::filesystem::path& path);

}  // namespace hydrobem::run
