#pragma once
// Equations of motion in regular waves and the response amplitude operators (RAOs).
//
// For every frequency omega and heading beta, per unit wave amplitude (DESIGN.md conventions:
// e^{iwt}, physical motion Re{xi e^{iwt}}, modes about the body origin, rotations in rad):
//
//   [ -omega^2 (M + A(omega)) + i omega (B(omega) + B_ext + B_eq) + C + C_ext ] xi = X(omega, beta)
//
// (WAMIT manual v7.4, eq. 3.15, with the external matrices of its .frc file added as WAMIT does.)
// C is db.restoring (hydrostatic + gravitational, WAMIT's .hst) when use_database_restoring.
//
// Quadratic damping F_j = -Bq_j |v_j| v_j per mode is replaced by its equivalent linear damping,
// the one that dissipates the same energy per cycle for a harmonic velocity of amplitude
// omega |xi_j| a (a = wave amplitude):  B_eq,j = 8/(3 pi) omega a |xi_j| Bq_j
// (Journee & Massie, Offshore Hydromechanics (2001), sec. 6.3.2, "equivalent linear damping").
// xi depends on B_eq, so each heading is iterated to convergence: a fixed point on the amplitudes
// |xi_j| with under-relaxation (amplitude_new = old + relaxation (computed - old)); for one mode
// at resonance the relaxed map contracts by at most 1/2 per step with relaxation = 0.5.
//
// A fixed mode (WAMIT's IMODE = 0: a body held in that mode, a quay wall or a neighbour held
// still with all six) has xi_j = 0: its row and column of the impedance are replaced by those of
// the identity and its force by 0, so the free modes solve the equations without it (the
// reaction that holds it is not computed). Such a mode needs no mass or stiffness.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rao/hydro_database.hpp"

namespace hydrobem::rao {

struct LinearisationOptions {
  int max_iterations = 200;   // fixed-point iterations per frequency and heading
  double tolerance = 1e-10;   // converged when max_j |change of |xi_j|| <= tolerance max_j |xi_j|
  double relaxation = 0.5;    // in (0, 1]: share of the new amplitude taken per iteration

  // Throws InputError naming the field, its value and the rule it breaks.
  void validate() const;
};

struct MotionModel {
  Eigen::MatrixXd mass;                // M (kg, kg m, kg m^2), modes x modes; empty: db.mass
  Eigen::MatrixXd external_damping;    // B_ext (kg/s, ...), modes x modes; empty: none
  Eigen::MatrixXd external_stiffness;  // C_ext (N/m, ...), modes x modes; empty: none
  // Bq per mode (N s^2/m^2 for translations, N m s^2/rad^2 for rotations); empty: none.
  Eigen::VectorXd quadratic_damping;
  std::vector<bool> fixed_modes;       // per mode, true: held (xi = 0); empty: every mode free
  double wave_amplitude = 1.0;         // a (m), the amplitude the linearisation is made for
  bool use_database_restoring = true;  // add db.restoring (required then)
  LinearisationOptions linearisation;

  // Throws InputError naming the field when a size does not match `modes`, a value is not
  // finite, Bq is negative, the wave amplitude is not > 0 or every mode is fixed.
  void validate(int modes) const;
};

// How the equivalent linearisation ended for one frequency and heading.
struct LinearisationReport {
  int iterations = 0;           // 0 when there is no quadratic damping (a linear solve)
  bool converged = true;
  double relative_change = 0.0;  // last max |change of |xi_j|| / max |xi_j|
  Eigen::VectorXd equivalent_damping;  // B_eq per mode at the end (kg/s, ...)
};

struct RaoAtFrequency {
  Eigen::MatrixXcd rao;                        // modes x headings, per unit wave amplitude
  std::vector<LinearisationReport> headings;   // one per heading
};

// Solves the equations of motion at db.omega[frequency_index] for every heading. Throws
// NumericalError (with omega) when the impedance matrix is singular, InputError for a bad model.
RaoAtFrequency solve_rao_with_report(const HydroDatabase& db, std::size_t frequency_index,
                                     const MotionModel& model);

// The RAOs alone (modes x headings). Throws NumericalError also when the linearisation did not
// converge, naming omega, heading and the iterations.
Eigen::MatrixXcd solve_rao(const HydroDatabase& db, std::size_t frequency_index,
                           const MotionModel& model);

// One frequency and heading the sweep could not solve, and why.
struct RaoFailure {
  double omega = 0.0;                  // rad/s
  std::optional<double> heading_deg;   // deg; empty when the whole frequency failed (singular matrix)
  std::string reason;
  // "omega = 0.5 rad/s, heading 30 deg: ..." or "omega = 0.5 rad/s, every heading: ...".
  std::string describe() const;
};

struct RaoSweepSummary {
  std::vector<RaoAtFrequency> frequencies;  // per db.omega
  std::vector<RaoFailure> failures;         // grouped here; the sweep went on
  int max_iterations = 0;                   // over all frequencies and headings
  bool all_converged() const { return failures.empty(); }
  std::string brief_report() const;         // "58 frequencies x 19 headings, ... converged"
};

// Fills db.rao for every frequency and heading. A frequency or heading that fails is recorded in
// the summary and its RAOs are NaN; the others are still computed.
RaoSweepSummary compute_raos(HydroDatabase& db, const MotionModel& model);

}  // namespace hydrobem::rao
