#pragma once
// Assembly of the influence matrices of the low-order potential formulation (Green's second
// identity, as WAMIT's low-order method: Lee & Newman 2005, "Computation of wave effects using
// the panel method", in Numerical Models in Fluid-Structure Interaction, WIT Press, sec. 3).
//
// With n the unit normal out of the body into the fluid and G = 1/r + 1/r' + G_wave
// (green/wave_green.hpp), a potential phi that satisfies the free-surface and radiation
// conditions obeys, at a collocation point x_i on the body (fluid-side limit),
//     4 pi phi(x_i) - int_S phi dG/dn_xi dS = - int_S G dphi/dn dS,
// where the fluid-side limit of the dipole integral over the panel holding x_i contributes its
// solid angle 2 pi (green/rankine_panel.hpp), leaving the classical 2 pi phi on the left. Constant
// panels and collocation at the centroids give (4 pi I - D) phi = -S q with
//     D_ij = int_{S_j} dG(x_i, xi)/dn_xi dS,   S_ij = int_{S_j} G(x_i, xi) dS.
//
// Irregular frequencies (extended boundary integral equation; the approach of Lee, Newman & Zhu
// 1996, "An extended boundary integral equation method for the removal of irregular frequency
// effects", Int. J. Numer. Meth. Fluids 23:637-660, in our own derivation): an extra unknown mu
// on the interior waterplane S_i (lid) enters through the layer V(x) = int_{S_i} mu dG/dzeta dS =
// K int_{S_i} mu G dS (dG/dzeta = K G on zeta = 0), and the equation at a lid point x_l is the
// statement that the body's Green integral vanishes inside the body:
//     body rows:  (4 pi I - D) phi + V          = -S q
//     lid rows:        - D    phi + 4 pi mu + V  = -S q
// The true solution has mu = 0. For the homogeneous system, W = int phi dG/dn - V vanishes
// inside the body and obeys dW/dz = K (1 - 4 pi / alpha) W = 0 on the lid for alpha = 4 pi, so
// the interior problem has no eigenvalues and the system is uniquely solvable at every frequency.
//
// Symmetry planes (panel/symmetry_group.hpp): one system per class c, with the images' influences
// added with the class characters.
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "green/finite_depth.hpp"
#include "panel/boundary_surface.hpp"
#include "panel/symmetry_group.hpp"

namespace hydrobem::panel {

// Which Green function the matrices are built from.
struct GreenFunctionChoice {
  enum class Kind {
    Wave,               // 1/r + 1/r' + G_wave(K)        (a finite frequency)
    ZeroFrequency,      // 1/r + 1/r'                    (K -> 0: rigid free surface)
    InfiniteFrequency,  // 1/r - 1/r'                    (K -> inf: phi = 0 on z = 0)
  };
  // In finite depth the limits add the sea-bed images (green/finite_depth_limits.hpp; K -> 0 in
  // its renormalised form, which fixes the otherwise divergent heave/roll/pitch A(0)).
  Kind kind = Kind::Wave;
  double K = 0.0;  // omega^2 / g (1/m), for Kind::Wave
  double depth = std::numeric_limits<double>::infinity();  // water depth (m)
  double quadrature_tolerance = 1e-4;
};

// The assembled system of one symmetry class: unknowns are the body potentials followed by the lid
// strengths (rows likewise: body collocation points, then lid ones).
struct ClassSystem {
  Eigen::MatrixXcd system;  // (Nb + Nl) x (Nb + Nl)
  Eigen::MatrixXcd source;  // (Nb + Nl) x Nb: S of the body panels at every collocation point
  // (Nb + Nl) x m: S times the class's source multipliers, when the assembly was asked for the
  // products only (then `source` is empty).
  Eigen::MatrixXcd source_product;
};

// Uses the lid only for Kind::Wave (the limits have no irregular frequencies). Multithreaded
// (OpenMP) over pairs of square tiles (I, J), (J, I) of the matrices, written column by column;
// in deep water an entry and its reciprocal share the wave terms of the centroid rule
// (G_wave(M x_i, c_j) = G_wave(M x_j, c_i) for every mirror M when the collocation points are the
// area centroids), which halves the wave-function evaluations.
std::vector<ClassSystem> assemble_influence_matrices(const BoundarySurface& surface,
                                                     const SymmetryGroup& group,
                                                     const GreenFunctionChoice& green);

// The same, but of S it keeps only the products S * source_multipliers[c] (real, Nb x m_c, one per
// class) in ClassSystem::source_product; ClassSystem::source stays empty. With the generalised
// normals of the class's modes as multipliers these are the radiation right-hand sides (up to
// sign), and the (Nb + Nl) x Nb matrix S is never stored: half the memory the assembly would
// write and fault in. Summed in a fixed order (column tiles in turn), so the result does not
// depend on the threads.
std::vector<ClassSystem> assemble_influence_matrices(
    const BoundarySurface& surface, const SymmetryGroup& group, const GreenFunctionChoice& green,
    const std::vector<Eigen::MatrixXd>& source_multipliers);

// The part of every entry of the matrices that does not depend on the frequency: the Rankine
// potentials 1/r + 1/r' of the body columns and 2/r of the lid ones (real), at every image of
// every collocation point, in the tiled assembly's own order. A sweep computes them once and
// every frequency's assembly (Kind::Wave, deep or finite depth) adds only its wave parts: about a
// fifth of a frequency's work on a 1,000-panel mesh (bench/RESULTS.md, issue 19). The matrices
// are bit for bit those assembled without it. Holds a reference to `surface`, which must
// outlive it; only that surface's assembly may use it. Multithreaded (OpenMP); thread-safe (const).
class RankineInfluences {
 public:
  RankineInfluences(const BoundarySurface& surface, const SymmetryGroup& group);
  ~RankineInfluences();
  RankineInfluences(const RankineInfluences&) = delete;
  RankineInfluences& operator=(const RankineInfluences&) = delete;
  // What it holds for this surface and symmetry, before it is built (bytes).
  static double memory_bytes(const BoundarySurface& surface, const SymmetryGroup& group);
  struct Impl;  // the values, in panel/influence_matrices.cpp

 private:
  std::unique_ptr<Impl> impl_;
  friend std::vector<ClassSystem> assemble_influence_matrices(
      const BoundarySurface&, const SymmetryGroup&, const GreenFunctionChoice&,
      const std::vector<Eigen::MatrixXd>&, const RankineInfluences&);
};

// assemble_influence_matrices(surface, group, green, source_multipliers) with the Rankine parts
// taken from `rankine` (built for this surface and group) instead of computed; green.kind must
// be Kind::Wave.
std::vector<ClassSystem> assemble_influence_matrices(
    const BoundarySurface& surface, const SymmetryGroup& group, const GreenFunctionChoice& green,
    const std::vector<Eigen::MatrixXd>& source_multipliers, const RankineInfluences& rankine);

// The entries of every class's system and S at any rows x columns (a block of the matrices),
// without assembling them: what a compressed operator samples. Nodes (rows and columns) number as
// in ClassSystem: body panels, then lid panels (Kind::Wave only). The entries are those of
// assemble_influence_matrices, from the same kernel, except that the assembly's reciprocal
// entries share their deep-water wave terms (a difference of rounding, below 1e-10 relative).
// A lid column has no S entry (S has body columns only): 0 there. Holds references to `surface`,
// which must outlive it. Thread-safe (const).
class InfluenceEntries {
 public:
  InfluenceEntries(const BoundarySurface& surface, const SymmetryGroup& group,
                   const GreenFunctionChoice& green);
  ~InfluenceEntries();
  InfluenceEntries(const InfluenceEntries&) = delete;
  InfluenceEntries& operator=(const InfluenceEntries&) = delete;

  Eigen::Index unknowns() const;       // Nb + Nl
  Eigen::Index body_unknowns() const;  // Nb
  int classes() const;
  const std::vector<Eigen::Vector3d>& points() const;  // the nodes' collocation points

  // For the classes first_class .. last_class (c): system[c - first_class](i, j) = the system
  // entry of class c at (rows[i], cols[j]), and source[...] likewise for S (null: not wanted).
  // The outputs are resized; the images' influences are evaluated once for all these classes.
  void block(std::span<const Eigen::Index> rows, std::span<const Eigen::Index> cols,
             int first_class, int last_class, Eigen::MatrixXcd* system,
             Eigen::MatrixXcd* source) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// (G_wave, dG_wave/dn_xi): the wave part at the field point x of a unit source at xi and its
// derivative along the source normal n, d/dxi_h = -dG/dR (x - xi)_h / R and d/dzeta (deep water:
// dG/dv; finite depth: from the same evaluation, green/finite_depth.hpp wave_and_source_terms).
// `finite` is the finite-depth function, or null for deep water at K (1/m).
Eigen::Vector2cd wave_green_and_source_derivative(const green::FiniteDepthGreen* finite, double K,
                                                  const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                                                  const Eigen::Vector3d& n);

// (int G_wave dS, int dG_wave/dn_xi dS) over a flat panel in deep water (green/deep_water.hpp)
// by the centroid rule with its second-moment correction: for a smooth g,
//     int g dS = A g(c) + (1/2) Q_ij d_i d_j g(c) + O(third moments of the panel),
// with A the area, c the area centroid and Q = int (xi - c)(xi - c)^T dS (m^4, global frame), and
// likewise for n . grad_xi g, whose correction needs the third derivatives. All derivatives of
// G_wave(R, v) up to the third follow from (G, G_R, G_v) at the centroid: the free-surface
// identity G_v = K G + 2K / r' (r' = sqrt(R^2 + v^2), v = z + zeta; Newman 1985's dF/dY = -F - 2/rho)
// and its derivatives, and Laplace's equation G_RR + G_R / R + G_vv = 0 (axisymmetric). Like the
// 2 x 2 Gauss rule it integrates quadratics exactly, for one evaluation of the Green function
// instead of four. Derivatives with respect to the SOURCE point xi; x is the field point
// (z <= 0), normal the panel's unit normal.
Eigen::Vector2cd deep_water_wave_centroid_rule(const Eigen::Vector3d& x,
                                               const Eigen::Vector3d& centroid, double area,
                                               const Eigen::Matrix3d& second_moment,
                                               const Eigen::Vector3d& normal, double K);

// Bytes the matrices of one solve_frequency need (all classes: the systems, the source products,
// the solve's single-precision copy).
double influence_memory_bytes(const BoundarySurface& surface, const SymmetryGroup& group);

}  // namespace hydrobem::panel
