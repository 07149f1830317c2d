#pragma once
// The time-domain equation of motion of one rigid body, or of several coupled through the water
// (Cummins 1962, "The impulse response function and ship motions", Schiffstechnik 9, 101-109):
//
//   (M + A_inf) xddot + int_0^t K(t - tau) xdot(tau) dtau + C x = F_exc(t) + F_ext(x, xdot)
//
// A_inf sits in the mass matrix; the convolution is the fitted state-space model
// (timedomain/radiation_state_space.hpp), whose states are integrated together with x and xdot,
// or the direct convolution sum of the table's K(t) (timedomain/radiation_convolution.hpp) over
// the past velocities. The stability check below covers the state-space model; with the direct
// convolution it covers the body without radiation memory (the kernel's passivity is reported).
// Units SI; x = (surge, sway, heave in m; roll, pitch, yaw in rad) of the body origin.
//
// Several bodies (6 x NBODY modes, WAMIT's numbering: body b's modes 6b .. 6b + 5, each about its
// own origin in its own axes; timedomain/mode_names.hpp): the same equation with M block-diagonal
// (the bodies' own), A_inf, C and K(t) the table's full 6N x 6N (the memory couples every mode of
// every body: a body's motion radiates waves that the others feel), the external forces of each
// body on its own six modes and the linear connections between bodies (system_forces.hpp). The
// modes of bodies held still are left out of the system (their velocity is zero, so their rows
// and columns of A_inf and K do no work), as rao/equations_of_motion.hpp leaves them out.
// The single body is compiled with fixed-size 6-vectors, the coupled system with dynamic ones
// (bench/timedomain_bench.cpp: the single body's speed is that of the 6-mode stepper it was).
//
// Integrator: classical fixed-step Runge-Kutta of order 4 on the whole state (x, xdot, z). Before
// any step the system linearised at the initial state (hydrostatics, springs, the mooring and
// damping Jacobians, and the radiation states) is checked: an eigenvalue that grows over the run
// stops it (StepperOptions::allow_unstable), and every other eigenvalue lambda must satisfy
// |R(margin lambda dt)| <= 1 with RK4's stability polynomial R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24.
// Fenders that are open at the start and quadratic damping at rest do not enter that check.
//
// Energy bound: where M + A_inf is symmetric positive definite, the stiffness at rest (restoring,
// springs, mooring Jacobian) symmetric positive semi-definite, the linear damping's symmetric part
// positive semi-definite and the radiation model passive in its realisation (every state's
// strength > 0: each term a positive-real band-pass of minimal realisation, which has a positive
// storage function by the Kalman-Yakubovich-Popov lemma; Anderson & Vongpanitlerd 1973, ch. 5),
// the energy 1/2 v'(M + A_inf)v + 1/2 x'Kx + the radiation storage never grows, so no eigenvalue
// has Re(lambda) > 0 (an eigenvector of zero energy is static, lambda = 0). The dense eigenvalue
// problem (2 x states + 2 x modes unknowns) is then not needed for stability; the step is checked on the
// eigenvalues of the body without radiation memory and on the radiation poles themselves, which
// the coupling moves by about zeta B / (M + A_inf) (below 1 % of |p| for ship tables, inside the
// stability margin). Otherwise (a non-symmetric restoring, a mooring displaced from rest, ...) the
// whole linearised system is solved.
//
// Cost per step: four evaluations of the right-hand side. The radiation states are kept as real
// arrays, term after term (radiation_state_space.hpp: one state per band-pass term and mode of
// its group, the group's weights R applied to the term's outputs), a block-diagonal state
// matrix used as such, never as a dense one, so an evaluation is O(states x group size).
// bench/timedomain_bench.cpp measures it (bench/RESULTS.md, "stepper: passive radiation model").
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "timedomain/external_forces.hpp"
#include "timedomain/force_series.hpp"
#include "timedomain/radiation_convolution.hpp"
#include "timedomain/radiation_state_space.hpp"
#include "timedomain/system_forces.hpp"

namespace hydrobem::timedomain {

// One body's six modes, or the modes of several bodies (header); every matrix modes x modes.
struct BodyModel {
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(6, 6);                 // M: rigid-body mass about the origin(s)
  Eigen::MatrixXd added_mass_infinite = Eigen::MatrixXd::Zero(6, 6);  // A_inf
  Eigen::MatrixXd restoring = Eigen::MatrixXd::Zero(6, 6);            // C: hydrostatic (+ gravitational) restoring
  RadiationStateSpace radiation;                    // empty = no radiation memory
  // The direct convolution of the table's K(t) (radiation_convolution.hpp), used instead of
  // `radiation` when not empty (then `radiation` must be empty); built for the run's time step.
  RadiationConvolution convolution;
  // Each mode's name in messages ("mode 9 (body 2 heave)"); empty: mode_names.hpp's for modes().
  std::vector<std::string> mode_names;
  Eigen::Index modes() const { return mass.rows(); }  // 6 per body that moves
  std::string mode_name(Eigen::Index mode) const;
};

struct StepperOptions {
  double duration = 100.0;     // s
  double time_step = 0.05;     // s
  int output_every = 1;        // keep every n-th step in the result
  Eigen::VectorXd initial_position = Eigen::VectorXd::Zero(6);  // m, rad; one entry per mode of the body model
  Eigen::VectorXd initial_velocity = Eigen::VectorXd::Zero(6);  // m/s, rad/s
  double stability_margin = 1.25;  // the step must be stable for eigenvalues this much larger
  double accuracy_limit = 0.5;     // warn when |lambda| dt of an oscillatory mode exceeds this
  // An eigenvalue of the linearised system with Re(lambda) duration > kUnstableGrowth (it grows by
  // more than 1 % over the run) stops simulate() with a NumericalError naming it, its modes and a
  // likely reason, unless allow_unstable (then it is a warning).
  bool allow_unstable = false;
  // Solve the whole linearised system even where the energy bound holds (header).
  bool dense_stability_check = false;
  // Motions beyond any physical size stop the run (NumericalError at the first step past them):
  // |x_1..3| > max_translation (m; 0 = kTranslationLimitLengths body lengths, the length being
  // sqrt(C_33 / (rho g)) or (M_11 / rho)^(1/3), the larger) and |x_4..6| > max_rotation (rad).
  double max_translation = 0.0;
  double max_rotation = 3.141592653589793;
  void validate() const;           // throws InputError naming the field, its value and the rule
};

inline constexpr double kUnstableGrowth = 0.01;
inline constexpr double kTranslationLimitLengths = 100.0;
// The direct convolution is reported as not passive below this (smallest eigenvalue of its scaled
// B_conv(w); the discrete transform of a semi-definite B is semi-definite only to the trapezoid's
// and the truncation's error).
inline constexpr double kConvolutionPassivityTolerance = 0.02;

// The external forces linearised at a state (central differences): F ~ F0 - K dx - D dv.
struct LinearisedForces {
  Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(6, 6);  // modes x modes
  Eigen::MatrixXd damping = Eigen::MatrixXd::Zero(6, 6);
};
LinearisedForces linearise(const SystemForces& external, const Eigen::VectorXd& x, const Eigen::VectorXd& v);
LinearisedForces linearise(const ExternalForces& external, const Vector6d& x, const Vector6d& v);  // one body

// An eigenvalue of the linearised system that grows over the run.
struct UnstableMode {
  std::complex<double> eigenvalue;  // 1/s
  Eigen::VectorXd participation;  // share of each mode in its eigenvector (sum 1; rotations x radius of gyration)
  std::string modes;   // "surge 80 %, pitch 20 %"
  std::string reason;  // the likely cause
  std::string describe() const;  // one sentence with all of the above
};

struct StabilityCheck {
  bool energy_bound = false;       // the energy bound held (header): no dense eigenvalue problem
  double fastest_rate = 0.0;       // 1/s: largest |lambda| of the linearised system
  double largest_stable_step = 0.0;  // s: with the margin applied
  std::vector<UnstableMode> unstable;
  std::vector<std::string> warnings;
};

// The check described above; throws InputError("simulation.time_step", ...) when the step is
// unstable, naming the eigenvalue and the largest stable step. Unstable modes are data here.
StabilityCheck check_step(const BodyModel& body, const SystemForces& external, const StepperOptions& options);
StabilityCheck check_step(const BodyModel& body, const ExternalForces& external, const StepperOptions& options);

// The characteristic length of the body (m) used by max_translation = 0 (above), the largest of
// the bodies' with several; rho in kg/m^3.
double body_length(const BodyModel& body, double rho, double g);

struct SimulationResult {
  std::vector<double> time;            // s
  std::vector<Eigen::VectorXd> position;  // m, rad; one entry per mode of the body model
  std::vector<Eigen::VectorXd> velocity;  // m/s, rad/s
  std::vector<std::string> channel_names;  // line tensions, fender forces (N), connection powers (W)
  Eigen::MatrixXd channels;            // samples x channels
  std::size_t steps = 0;
  StabilityCheck stability;
  std::vector<std::string> warnings;
};

// Integrates from t = 0 to options.duration. `excitation` may be null (free motion); when given
// it must cover [0, duration] (InputError otherwise, before any step). Throws NumericalError
// before any step when the linearised system is unstable (unless options.allow_unstable), and at
// the first step whose motion exceeds the physical limits; `length` (m) is the body length those
// limits use when max_translation = 0 (0: no translation limit).
// The excitation has one row per mode of `body`; so have the initial state and `external`
// (InputError otherwise).
SimulationResult simulate(const BodyModel& body, const SystemForces& external, const ForceSeries* excitation,
                          const StepperOptions& options, double length = 0.0);
SimulationResult simulate(const BodyModel& body, const ExternalForces& external, const ForceSeries* excitation,
                          const StepperOptions& options, double length = 0.0);

// Total mechanical energy of the linear part: 1/2 v'(M + A_inf)v + 1/2 x'(C + springs + connections)x (J).
double linear_energy(const BodyModel& body, const SystemForces& external, const Eigen::VectorXd& x, const Eigen::VectorXd& v);
double linear_energy(const BodyModel& body, const ExternalForces& external, const Vector6d& x, const Vector6d& v);

}  // namespace hydrobem::timedomain
