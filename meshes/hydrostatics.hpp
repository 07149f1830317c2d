#pragma once
// Hydrostatics of a floating body from its wetted panels: displaced volume, centre of buoyancy,
// waterplane properties, metacentric heights, the restoring matrix C and the mass matrix.
//
// Units SI (m, kg, N). Axes as DESIGN.md: x forward, y port, z up, the calm waterplane is z = 0.
// The result is for the FULL body: a mesh stored as a half or quarter (Symmetry flags) is
// mirrored before integrating. Lid panels (PanelKind::Lid) are left out. Panels that reach above
// z = 0 are clipped at the waterline first (with a warning).
//
// Volume: the three divergence-theorem estimates over the wetted surface S with n out of the body,
//   V_x = ∬_S x n_x dS,  V_y = ∬_S y n_y dS,  V_z = ∬_S z n_z dS,
// WAMIT's VOLX, VOLY, VOLZ (WAMIT User Manual v7, section 3.1; WAMIT's normal points into the
// body, hence its minus signs). The waterplane z = 0 closing S adds nothing to any of them (there
// n = (0,0,1) and z = 0), so no lid is needed. `volume` is V_z, the estimate WAMIT uses for the
// hydrostatic coefficients; `volume_spread` = (max - min) / |V_z| shows how well the mesh closes.
//
// Waterplane integrals come from the wetted surface too (divergence theorem on (0, 0, f)):
//   ∬_Awp f dA = -∬_S f n_z dS, f in {1, x, y, x^2, y^2, xy}.
// Two quadratures (HydrostaticsIntegration):
//  - Exact (default): each panel is the bilinear surface through its corners, integrated with 2x2
//    Gauss points. That is exact for these integrands (the bilinear patch's r_u x r_v is linear in
//    u, v) and gives the same vector area as the mesh's diagonal normal, so the hydrostatics are
//    those of the panelled body exactly: a box comes out exact to rounding.
//  - PanelCentroid: one point per panel, f(centroid) n A (area centroid, diagonal normal and area
//    of meshes/mesh.hpp). This is what WAMIT does: it reproduces WAMIT's .hst and .out values
//    (VOLX/VOLY/VOLZ, C33, C44, C55) to their printed digits for the meshes in tests/data, where
//    the exact rule differs in the quadratic terms by O(h^2) (for the 400-panel hemisphere
//    C44/(rho g) = 2.92e-3 exact against WAMIT's 1.36e-3; the smooth body's value is 0).
//    The linear terms (V, Awp, first moments) agree between the two rules for flat panels.
// WAMIT's .out prints zB = (∭ z dV) / VOLX (checked on tests/data's semi-submersible, whose VOLX
// and VOLZ differ); here zB = (∭ z dV) / V_z. C uses ∭ z dV itself, as WAMIT's does.
//
// Restoring matrix, WAMIT User Manual v7, section 3.1 ("Hydrostatic data"), in WAMIT's .hst
// convention, about the origin, with m the body mass and (xG, yG, zG) its centre of gravity:
//   C33 = ρg Awp,             C34 = ρg ∬y dA,          C35 = -ρg ∬x dA,
//   C44 = ρg(∬y² dA + V zB) - m g zG,                   C45 = -ρg ∬xy dA,
//   C55 = ρg(∬x² dA + V zB) - m g zG,
//   C46 = -ρg V xB + m g xG,  C56 = -ρg V yB + m g yG,
// with C43 = C34, C53 = C35, C54 = C45; C64 = C65 = 0 (C is not symmetric when the COG and COB
// are not on one vertical; WAMIT likewise), every other entry 0.
//
// About a reference point R other than the origin (HydrostaticsOptions::reference: WAMIT's body
// origin, where a run places the body with XBODY(3) != 0), every position is taken relative to
// R, as WAMIT's body coordinates are: x, y, zB, zG above become x - xR, y - yR, zB - zR, zG - zR
// (the waterplane stays z = 0), the COG of `mass` is given relative to R, and the COB, the
// centre of flotation, the waterplane moments and the mass matrix are reported about R.
//
// Metacentric heights in the naval-architecture sense, about axes through the centre of
// flotation F: BM_T = ∬(y - yF)² dA / V, BM_L = ∬(x - xF)² dA / V, GM = KB + BM - KG, i.e.
// GM_T = zB + BM_T - zG and GM_L = zB + BM_L - zG.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "meshes/mass_properties.hpp"
#include "meshes/mesh.hpp"

namespace hydrobem::meshes {

enum class HydrostaticsIntegration { Exact, PanelCentroid };
std::string to_string(HydrostaticsIntegration integration);  // "exact", "centroid"
HydrostaticsIntegration hydrostatics_integration_from_string(const std::string& text);

struct HydrostaticsOptions {
  double rho = 1025.0;   // water density (kg/m^3); fresh water is 1000
  double g = 9.80665;    // gravity (m/s^2)
  MassProperties mass;   // body mass, COG and inertia; mass 0 means rho * V
  HydrostaticsIntegration integration = HydrostaticsIntegration::Exact;  // see above
  // The point about which moments and rotations are taken (m, in the mesh's coordinates); the
  // COG of `mass` and every position reported are relative to it (see above).
  Vec3 reference = Vec3::Zero();
  void validate() const; // rho > 0, g > 0, a finite reference; then mass.validate()
};

// Second moments of the waterplane area about the origin (m^4) and its first moments (m^3).
struct WaterplaneMoments {
  double first_x = 0.0;   // ∬ x dA
  double first_y = 0.0;   // ∬ y dA
  double second_xx = 0.0; // ∬ x² dA (longitudinal)
  double second_yy = 0.0; // ∬ y² dA (transverse)
  double second_xy = 0.0; // ∬ x y dA
};

struct Hydrostatics {
  double volume = 0.0;                              // V = V_z (m^3)
  Eigen::Vector3d volume_estimates = Eigen::Vector3d::Zero();  // V_x, V_y, V_z (m^3)
  double volume_spread = 0.0;                       // (max - min) / |V_z|
  Vec3 center_of_buoyancy = Vec3::Zero();           // (m, relative to the reference)
  double waterplane_area = 0.0;                     // Awp (m^2)
  Vec3 center_of_flotation = Vec3::Zero();          // waterplane centroid (m, rel. to reference)
  WaterplaneMoments waterplane;                     // about the reference's vertical
  double bm_transverse = 0.0;                       // (m)
  double bm_longitudinal = 0.0;                     // (m)
  double gm_transverse = 0.0;                       // (m)
  double gm_longitudinal = 0.0;                     // (m)
  Eigen::Matrix<double, 6, 6> restoring = Eigen::Matrix<double, 6, 6>::Zero();    // C (SI)
  Eigen::Matrix<double, 6, 6> mass_matrix = Eigen::Matrix<double, 6, 6>::Zero();  // about reference
  double mass = 0.0;                                // the mass used (kg)
  Vec3 cog = Vec3::Zero();                          // the COG used (m, relative to reference)
  double rho = 0.0;                                 // the density used (kg/m^3)
  double g = 0.0;                                   // the gravity used (m/s^2)
  std::size_t wetted_panels = 0;                    // body panels integrated (full body)
  std::vector<std::string> warnings;                // physics warnings, with numbers
};

// Throws InputError when the options are invalid, or when the mesh has no wetted body panel
// (empty, only lid panels, or entirely above the waterline).
Hydrostatics compute_hydrostatics(const Mesh& mesh, const HydrostaticsOptions& options);

}  // namespace hydrobem::meshes
