#include "timedomain/cummins_stepper.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <lapacke.h>

#include <Eigen/Dense>

#include "core/error.hpp"
#include "timedomain/mode_names.hpp"

namespace hydrobem::timedomain {
namespace {

void require(bool ok, const std::string& field, double value, const std::string& rule) {
  require_option(ok, "simulation." + field, value, rule);
}

// The stepper's vectors: fixed-size for one body's six modes, dynamic for several bodies.
template <int N>
using Vector = Eigen::Matrix<double, N, 1>;
template <int N>
using Matrix = Eigen::Matrix<double, N, N>;

template <int N>
struct State {
  Vector<N> x, v;
  Eigen::VectorXd p, q;  // radiation states z = p + i q
};

// y + h d, written into `out` (no allocation after the first call).
template <int N>
void advance(const State<N>& y, double h, const State<N>& d, State<N>& out) {
  out.x = y.x + h * d.x;
  out.v = y.v + h * d.v;
  out.p = y.p + h * d.p;
  out.q = y.q + h * d.q;
}

// The radiation model laid out for the inner loop: real arrays, one state per direction u of a
// term's weights R = sum lambda u u^T (radiation_state_space.hpp), the terms one after the other.
// A state's input is u . xdot over its group's modes and its output lambda u Re(c z).
struct RadiationLayout {
  struct Term {
    Eigen::Index begin = 0;     // first state
    int size = 0;               // modes of its group
    int rank = 0;               // states
    double a = 0, b = 0;        // p = a + ib
    double c_re = 0, c_im = 0;  // c
    std::size_t modes = 0;       // first of size values in `modes`: the group's modes
    std::size_t directions = 0;  // first of size x rank values (column-major) in `directions`
    std::size_t strengths = 0;   // first of rank values in `strengths`
  };
  std::vector<Term> terms;
  std::vector<int> modes;
  std::vector<double> directions, strengths;
  Eigen::Index states = 0;

  explicit RadiationLayout(const RadiationStateSpace& model) {
    for (const RadiationTerm& t : model.terms) {
      const RadiationTerm::Factor f = t.factor();
      Term term;
      term.begin = states, term.size = static_cast<int>(t.modes.size()), term.rank = static_cast<int>(f.strengths.size());
      term.a = t.pole.real(), term.b = t.pole.imag(), term.c_re = t.gain.real(), term.c_im = t.gain.imag();
      term.modes = modes.size();
      modes.insert(modes.end(), t.modes.begin(), t.modes.end());
      term.directions = directions.size(), term.strengths = strengths.size();
      directions.insert(directions.end(), f.directions.data(), f.directions.data() + f.directions.size());
      strengths.insert(strengths.end(), f.strengths.data(), f.strengths.data() + f.strengths.size());
      states += term.rank;
      terms.push_back(term);
    }
  }
  double direction(const Term& t, int mode, int state) const { return directions[t.directions + static_cast<std::size_t>(mode + state * t.size)]; }
  double strength(const Term& t, int state) const { return strengths[t.strengths + static_cast<std::size_t>(state)]; }
  int mode(const Term& t, int a) const { return modes[t.modes + static_cast<std::size_t>(a)]; }
};

// The inverse of M + A_inf on the modes that move (several bodies: rows and columns of held modes
// are not in the system; header).
template <int N>
class Dynamics {
 public:
  Dynamics(const BodyModel& body, const SystemForces& external, const ForceSeries* excitation)
      : inverse_mass_((body.mass + body.added_mass_infinite).inverse()),
        restoring_(body.restoring),
        radiation_(body.radiation),
        external_(external),
        one_body_(external.bodies.empty() ? nullptr : &external.bodies.front().forces),
        excitation_(excitation) {
    if constexpr (N == Eigen::Dynamic) memory_.resize(body.modes()), force_.resize(body.modes());
  }

  // dz/dt = p z + u . xdot and mu += lambda u Re(c z), in real arithmetic, per state; `convolved`
  // (the direct convolution's force at this stage) is added to mu when given.
  void derivative(double t, const State<N>& y, State<N>& d, const Vector<N>* convolved = nullptr) const {
    // Locals for one body (registers: no aliasing with the state arrays), the work space for several.
    Vector<N> memory_local, force_local;
    Vector<N>& memory = N == Eigen::Dynamic ? memory_ : memory_local;
    if (convolved) memory = *convolved;
    else memory.setZero();
    const double *p = y.p.data(), *q = y.q.data();
    double *dp = d.p.data(), *dq = d.q.data();
    const int* modes = radiation_.modes.data();
    for (const auto& term : radiation_.terms) {
      const double* u = radiation_.directions.data() + term.directions;
      const double* lambda = radiation_.strengths.data() + term.strengths;
      const int* group = modes + term.modes;
      for (int c = 0; c < term.rank; ++c, u += term.size) {
        const Eigen::Index s = term.begin + c;
        double input = 0.0;
        for (int a = 0; a < term.size; ++a) input += u[a] * y.v[group[a]];
        const double out = lambda[c] * (term.c_re * p[s] - term.c_im * q[s]);
        dp[s] = term.a * p[s] - term.b * q[s] + input;
        dq[s] = term.b * p[s] + term.a * q[s];
        for (int a = 0; a < term.size; ++a) memory[group[a]] += u[a] * out;
      }
    }
    Vector<N>& force = N == Eigen::Dynamic ? force_ : force_local;
    if constexpr (N == 6) force = one_body_->evaluate(y.x, y.v, nullptr);  // SystemForces::is_one_body
    else external_.evaluate(y.x, y.v, force, nullptr);
    force.noalias() -= restoring_ * y.x;
    force -= memory;
    if (excitation_) excitation_->add_at(t, force);
    d.x = y.v;
    d.v.noalias() = inverse_mass_ * force;
  }

 private:
  Matrix<N> inverse_mass_;
  Matrix<N> restoring_;
  RadiationLayout radiation_;
  const SystemForces& external_;
  const ExternalForces* one_body_;
  const ForceSeries* excitation_;
  mutable Vector<N> memory_, force_;  // work space (no allocation per evaluation)
};

double rk4_amplification(std::complex<double> z) {
  return std::abs(1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0))));
}

// Largest s with |R(s lambda)| <= 1 on [0, s] (scan, then bisection on the first crossing).
double largest_stable_scale(std::complex<double> lambda) {
  constexpr int kScan = 400;
  constexpr double kReach = 3.5;  // RK4's region lies within |z| < 3
  const double top = kReach / std::abs(lambda);
  double low = 0.0;
  for (int k = 1; k <= kScan; ++k) {
    const double s = top * k / kScan;
    if (rk4_amplification(s * lambda) > 1.0 + 1e-12) {
      double high = s;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (low + high);
        (rk4_amplification(mid * lambda) > 1.0 + 1e-12 ? high : low) = mid;
      }
      return low;
    }
    low = s;
  }
  return top;
}

// Eigenvalues (and, when asked, right eigenvectors) of a real matrix: LAPACK's dgeev (Hessenberg
// reduction and multishift QR with aggressive early deflation): ~3x faster than Eigen's
// EigenSolver at the ~560 states of a 6-mode body with radiation memory
// (bench/timedomain_bench.cpp, BM_StabilityCheck).
Eigen::VectorXcd system_eigenvalues(Eigen::MatrixXd a, Eigen::MatrixXcd* vectors = nullptr) {
  const auto n = static_cast<lapack_int>(a.rows());
  std::vector<double> real(static_cast<std::size_t>(n)), imaginary(static_cast<std::size_t>(n));
  Eigen::MatrixXd right;
  if (vectors) right.resize(n, n);
  const lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', vectors ? 'V' : 'N', n, a.data(), n, real.data(), imaginary.data(),
                                        nullptr, 1, vectors ? right.data() : nullptr, vectors ? n : 1);
  if (info != 0) throw NumericalError("the eigenvalues of the linearised system did not converge (LAPACK dgeev info " +
                                      std::to_string(info) + ")");
  Eigen::VectorXcd lambda(n);
  for (lapack_int k = 0; k < n; ++k) lambda[k] = {real[static_cast<std::size_t>(k)], imaginary[static_cast<std::size_t>(k)]};
  if (vectors) {
    // dgeev stores a complex pair's vectors as v = right(:, k) +- i right(:, k + 1).
    vectors->resize(n, n);
    for (lapack_int k = 0; k < n; ++k) {
      if (imaginary[static_cast<std::size_t>(k)] == 0.0) {
        vectors->col(k) = right.col(k).cast<std::complex<double>>();
      } else {
        const Eigen::VectorXcd v = right.col(k).cast<std::complex<double>>() + std::complex<double>(0.0, 1.0) * right.col(k + 1);
        vectors->col(k) = v;
        vectors->col(k + 1) = v.conjugate();
        ++k;
      }
    }
  }
  return lambda;
}

// The linearised system d/dt (x, v, p, q) = S (x, v, p, q) at rest: rows 0 .. m-1 x, m .. 2m-1 v
// (m modes), then the real and imaginary parts of the radiation states in the stepper's order.
Eigen::MatrixXd linear_system(const BodyModel& body, const LinearisedForces& forces, bool with_radiation) {
  const Eigen::Index m = body.modes();
  const Eigen::MatrixXd inverse_mass = (body.mass + body.added_mass_infinite).inverse();
  const RadiationLayout layout(body.radiation);
  const Eigen::Index states = with_radiation ? layout.states : 0;
  const Eigen::Index n = 2 * m + 2 * states;
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(n, n);
  system.block(0, m, m, m).setIdentity();
  system.block(m, 0, m, m) = -inverse_mass * (body.restoring + forces.stiffness);
  system.block(m, m, m, m) = -inverse_mass * forces.damping;
  if (!with_radiation) return system;
  for (const auto& term : layout.terms)
    for (int c = 0; c < term.rank; ++c) {
      const Eigen::Index p = 2 * m + 2 * (term.begin + c), q = p + 1;  // z = p + i q
      system(p, p) = term.a, system(p, q) = -term.b, system(q, p) = term.b, system(q, q) = term.a;
      const double lambda = layout.strength(term, c);
      for (int i = 0; i < term.size; ++i) {
        const double u = layout.direction(term, i, c);
        const int mode = layout.mode(term, i);
        system(p, m + mode) = u;
        // mu += lambda u Re(c z) = lambda u (c_re p - c_im q), entering xddot through -(M + A_inf)^-1.
        system.block(m, p, m, 1) -= inverse_mass.col(mode) * (lambda * u * term.c_re);
        system.block(m, q, m, 1) += inverse_mass.col(mode) * (lambda * u * term.c_im);
      }
    }
  return system;
}

std::string complex_text(std::complex<double> z) {
  std::ostringstream text;
  text << z.real() << (z.imag() < 0 ? " - " : " + ") << std::abs(z.imag()) << "i";
  return text.str();
}

// Why the system may be unstable: the restoring, the damping, or the radiation model.
std::string likely_reason(const BodyModel& body, const LinearisedForces& forces, double threshold) {
  const Eigen::VectorXcd bare = system_eigenvalues(linear_system(body, forces, false));
  const bool bare_unstable = (bare.real().array() > threshold).any();
  std::ostringstream reason;
  if (bare_unstable) {
    const Eigen::MatrixXd stiffness = body.restoring + forces.stiffness;
    const Eigen::VectorXd c = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (stiffness + stiffness.transpose())).eigenvalues();
    const Eigen::VectorXd d = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (forces.damping + forces.damping.transpose())).eigenvalues();
    reason << "it is unstable without the radiation memory too: ";
    if (c.minCoeff() < 0.0)
      reason << "negative restoring (smallest eigenvalue of C + springs " << c.minCoeff()
             << "): a centre of gravity above the metacentre, a wrong restoring_vcg or a wrong .hst";
    else if (d.minCoeff() < 0.0)
      reason << "negative damping (smallest eigenvalue of the linear damping " << d.minCoeff() << ")";
    else
      reason << "the restoring matrix is not symmetric (C - C' does work): check the .hst and the centre of gravity";
  } else {
    reason << "the radiation model is not passive (B_fit(w) has a negative eigenvalue; the system without it is stable)";
  }
  return reason.str();
}

// The energy bound (header): M + A_inf symmetric positive definite, the stiffness (restoring,
// springs, mooring Jacobian) symmetric positive semi-definite, the symmetric part of the linear
// damping positive semi-definite, and every radiation state's strength > 0.
bool energy_bound_holds(const BodyModel& body, const LinearisedForces& forces) {
  constexpr double kSymmetry = 1e-12;  // |K - K'| against |K|, the round-off of a symmetric matrix
  const Eigen::MatrixXd inertia = body.mass + body.added_mass_infinite;
  const Eigen::MatrixXd stiffness = body.restoring + forces.stiffness;
  const auto symmetric = [](const Eigen::MatrixXd& a) { return (a - a.transpose()).cwiseAbs().maxCoeff() <= kSymmetry * a.cwiseAbs().maxCoeff(); };
  const auto smallest = [](const Eigen::MatrixXd& a) {
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (a + a.transpose()), Eigen::EigenvaluesOnly).eigenvalues()[0];
  };
  if (!symmetric(inertia) || !symmetric(stiffness) || !(smallest(inertia) > 0.0)) return false;
  // Semi-definite to round-off: a zero eigenvalue (a mode without restoring) computes as ~ -1e-16 |K|.
  if (smallest(stiffness) < -kSymmetry * stiffness.cwiseAbs().maxCoeff()) return false;
  if (smallest(forces.damping) < -kSymmetry * forces.damping.cwiseAbs().maxCoeff()) return false;
  const RadiationLayout layout(body.radiation);
  return std::all_of(layout.strengths.begin(), layout.strengths.end(), [](double lambda) { return lambda > 0.0; });
}

// The eigenvalues used where the energy bound holds: those of the body without radiation memory
// and the radiation states' own poles p, conj(p) (header: coupling moves them by ~ zeta B / (M + A)).
Eigen::VectorXcd separate_eigenvalues(const BodyModel& body, const LinearisedForces& forces) {
  const RadiationLayout layout(body.radiation);
  const Eigen::VectorXcd bare = system_eigenvalues(linear_system(body, forces, false));
  Eigen::VectorXcd all(bare.size() + 2 * static_cast<Eigen::Index>(layout.terms.size()));
  all.head(bare.size()) = bare;
  Eigen::Index k = bare.size();
  for (const auto& term : layout.terms) all[k++] = {term.a, term.b}, all[k++] = {term.a, -term.b};
  return all;
}

}  // namespace

std::string UnstableMode::describe() const {
  std::ostringstream text;
  text << "the linearised system is unstable at rest: eigenvalue " << complex_text(eigenvalue) << " 1/s grows by e every "
       << 1.0 / eigenvalue.real() << " s, in " << modes << "; likely reason: " << reason;
  return text.str();
}

std::string BodyModel::mode_name(Eigen::Index mode) const {
  return mode < static_cast<Eigen::Index>(mode_names.size()) ? mode_names[static_cast<std::size_t>(mode)]
                                                             : timedomain::mode_name(static_cast<int>(mode), static_cast<int>(modes()));
}

LinearisedForces linearise(const SystemForces& external, const Eigen::VectorXd& x, const Eigen::VectorXd& v) {
  const Eigen::Index n = external.modes;
  LinearisedForces forces{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
  Eigen::VectorXd plus(n), minus(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double hx = 1e-6 * std::max(1.0, std::abs(x[j]));
    const double hv = 1e-6 * std::max(1.0, std::abs(v[j]));
    Eigen::VectorXd xp = x, xm = x, vp = v, vm = v;
    xp[j] += hx, xm[j] -= hx, vp[j] += hv, vm[j] -= hv;
    external.evaluate(xp, v, plus, nullptr), external.evaluate(xm, v, minus, nullptr);
    forces.stiffness.col(j) = -(plus - minus) / (2.0 * hx);
    external.evaluate(x, vp, plus, nullptr), external.evaluate(x, vm, minus, nullptr);
    forces.damping.col(j) = -(plus - minus) / (2.0 * hv);
  }
  return forces;
}

LinearisedForces linearise(const ExternalForces& external, const Vector6d& x, const Vector6d& v) {
  return linearise(SystemForces::one_body(external), x, v);
}

double body_length(const BodyModel& body, double rho, double g) {
  double length = 0.0;
  for (Eigen::Index b = 0; b + 5 < body.modes(); b += 6) {
    const double heave = body.restoring(b + 2, b + 2);
    const double waterplane = heave > 0.0 ? std::sqrt(heave / (rho * g)) : 0.0;
    length = std::max({length, waterplane, std::cbrt(std::max(body.mass(b, b), 0.0) / rho)});
  }
  return length;
}

void StepperOptions::validate() const {
  require(duration > 0.0, "duration", duration, "must be > 0 s");
  require(time_step > 0.0 && time_step <= duration, "time_step", time_step, "must be > 0 s and <= the duration");
  require(output_every >= 1, "output_every", output_every, "must be >= 1");
  require(stability_margin >= 1.0, "stability_margin", stability_margin, "must be >= 1");
  require(accuracy_limit > 0.0, "accuracy_limit", accuracy_limit, "must be > 0");
  require(initial_position.allFinite() && initial_velocity.allFinite(), "initial_position", 0.0, "must be finite");
  require(max_translation >= 0.0, "max_translation", max_translation, "must be >= 0 m (0 = automatic)");
  require(max_rotation > 0.0, "max_rotation", max_rotation, "must be > 0 rad");
}

double linear_energy(const BodyModel& body, const SystemForces& external, const Eigen::VectorXd& x, const Eigen::VectorXd& v) {
  return 0.5 * v.dot((body.mass + body.added_mass_infinite) * v) + 0.5 * x.dot((body.restoring + external.linear_stiffness()) * x);
}

double linear_energy(const BodyModel& body, const ExternalForces& external, const Vector6d& x, const Vector6d& v) {
  return linear_energy(body, SystemForces::one_body(external), x, v);
}

StabilityCheck check_step(const BodyModel& body, const ExternalForces& external, const StepperOptions& options) {
  return check_step(body, SystemForces::one_body(external), options);
}

StabilityCheck check_step(const BodyModel& body, const SystemForces& external, const StepperOptions& options) {
  options.validate();
  const Eigen::Index m = body.modes();
  const auto require_size = [&](Eigen::Index size, const std::string& what) {
    if (size != m)
      throw InputError("", 0, "simulation." + what, "has " + std::to_string(size) + " entries; the bodies have " + std::to_string(m) + " modes");
  };
  require_size(options.initial_position.size(), "initial_position");
  require_size(options.initial_velocity.size(), "initial_velocity");
  HYDROBEM_VERIFY(external.modes == m && body.added_mass_infinite.rows() == m && body.restoring.rows() == m,
                  "a body model of " << m << " modes with forces on " << external.modes);
  const LinearisedForces forces = linearise(external, options.initial_position, options.initial_velocity);
  StabilityCheck check;
  check.energy_bound = !options.dense_stability_check && energy_bound_holds(body, forces);
  const Eigen::VectorXcd eigenvalues = check.energy_bound ? separate_eigenvalues(body, forces)
                                                          : system_eigenvalues(linear_system(body, forces, true));
  const Eigen::Index n = eigenvalues.size();
  check.largest_stable_step = std::numeric_limits<double>::infinity();
  // Growth over the run below kUnstableGrowth is no instability (round-off splits the double zero
  // eigenvalue of a mode without restoring by ~1e-8 1/s).
  const double threshold = kUnstableGrowth / options.duration;
  std::complex<double> limiting = 0.0, fastest_oscillation = 0.0;
  std::vector<Eigen::Index> unstable;
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::complex<double> lambda = eigenvalues[k];
    const double rate = std::abs(lambda);
    check.fastest_rate = std::max(check.fastest_rate, rate);
    if (rate == 0.0) continue;
    if (lambda.real() > std::max(threshold, 1e-9 * rate)) {
      if (lambda.imag() >= 0.0) unstable.push_back(k);  // one of a complex pair
      continue;
    }
    // A growth below the threshold (round-off about a zero eigenvalue) bounds no step: RK4 amplifies
    // any Re > 0 a little, by (1 + lambda dt) per step, as the exact solution does.
    if (lambda.real() > 0.0 && std::abs(lambda.imag()) <= 1e-9 * rate) continue;
    if (std::abs(lambda.imag()) > std::abs(fastest_oscillation.imag())) fastest_oscillation = lambda;
    const double step = largest_stable_scale(lambda * options.stability_margin);
    if (step < check.largest_stable_step) check.largest_stable_step = step, limiting = lambda;
  }
  if (!unstable.empty()) {
    Eigen::MatrixXcd vectors;
    const Eigen::VectorXcd values = system_eigenvalues(linear_system(body, forces, true), &vectors);
    const std::string reason = likely_reason(body, forces, threshold);
    // Rotations weighted by the body's radius of gyration, so that they compare with translations.
    const Eigen::MatrixXd& mass = body.mass;
    const auto gyration = [&](Eigen::Index b) {
      return mass(b, b) > 0.0 ? std::sqrt(std::max((mass(b + 3, b + 3) + mass(b + 4, b + 4) + mass(b + 5, b + 5)) / (3.0 * mass(b, b)), 0.0)) : 1.0;
    };
    for (Eigen::Index k : unstable) {
      // The same eigenvalue in the second decomposition (the order may differ).
      Eigen::Index best = 0;
      for (Eigen::Index e = 1; e < n; ++e)
        if (std::abs(values[e] - eigenvalues[k]) < std::abs(values[best] - eigenvalues[k])) best = e;
      UnstableMode mode;
      mode.eigenvalue = eigenvalues[k];
      mode.participation.resize(m);
      for (Eigen::Index i = 0; i < m; ++i) mode.participation[i] = std::abs(vectors(i, best)) * (i % 6 >= 3 ? gyration(i - i % 6) : 1.0);
      mode.participation /= std::max(mode.participation.sum(), std::numeric_limits<double>::min());
      std::ostringstream modes;
      for (Eigen::Index i = 0; i < m; ++i)
        if (mode.participation[i] >= 0.05) modes << (modes.tellp() > 0 ? ", " : "") << body.mode_name(i) << ' ' << std::llround(100.0 * mode.participation[i]) << " %";
      mode.modes = modes.str();
      mode.reason = reason;
      check.unstable.push_back(mode);
    }
  }
  if (options.time_step > check.largest_stable_step) {
    std::ostringstream m;
    m << "value " << options.time_step << " s is too large for the RK4 integrator: the linearised system has the eigenvalue "
      << complex_text(limiting) << " 1/s (|lambda| = " << std::abs(limiting) << "), stable (with margin " << options.stability_margin
      << ") only for time_step <= " << check.largest_stable_step << " s";
    throw InputError("", 0, "simulation.time_step", m.str());
  }
  if (std::abs(fastest_oscillation) * options.time_step > options.accuracy_limit) {
    std::ostringstream w;
    w << "time_step " << options.time_step << " s resolves the fastest oscillation (" << std::abs(fastest_oscillation.imag())
      << " rad/s) with only " << 2.0 * std::numbers::pi / (std::abs(fastest_oscillation.imag()) * options.time_step)
      << " steps per period; accuracy suffers above |lambda| dt = " << options.accuracy_limit;
    check.warnings.push_back(w.str());
  }
  return check;
}

namespace {

// The RK4 loop of simulate() for N modes (6: one body's, fixed-size; Eigen::Dynamic: several).
template <int N>
void integrate(const BodyModel& body, const SystemForces& external, const ForceSeries* excitation, const StepperOptions& options,
               double translation_limit, SimulationResult& result) {
  const auto steps = static_cast<std::size_t>(std::llround(options.duration / options.time_step));
  const double dt = options.time_step;
  const Eigen::Index modes = body.modes();
  const Dynamics<N> dynamics(body, external, excitation);
  std::optional<ConvolutionMemory> convolution;
  if (!body.convolution.empty()) convolution.emplace(body.convolution);
  Vector<N> convolved = Vector<N>::Zero(modes);
  const auto memory_force = [&](int half_steps, const State<N>& stage) -> const Vector<N>* {
    if (!convolution) return nullptr;
    convolution->force(half_steps, stage.v, convolved);
    return &convolved;
  };
  const auto terms = static_cast<Eigen::Index>(body.radiation.size());
  State<N> y, k1, k2, k3, k4, stage;
  y.x = options.initial_position;
  y.v = options.initial_velocity;
  y.p = y.q = Eigen::VectorXd::Zero(terms);
  for (State<N>* s : {&k1, &k2, &k3, &k4, &stage}) s->x.resize(modes), s->v.resize(modes), s->p.resize(terms), s->q.resize(terms);

  result.channel_names = external.channel_names();
  const std::size_t samples = steps / static_cast<std::size_t>(options.output_every) + 1;
  result.time.reserve(samples), result.position.reserve(samples), result.velocity.reserve(samples);
  result.channels.resize(static_cast<Eigen::Index>(samples), static_cast<Eigen::Index>(external.channel_count()));
  std::vector<double> channel_values(external.channel_count());
  Eigen::VectorXd force(modes);
  auto record = [&](double t) {
    if constexpr (N == 6) external.bodies.front().forces.evaluate(y.x, y.v, channel_values.data());  // SystemForces::is_one_body
    else external.evaluate(y.x, y.v, force, channel_values.data());
    const auto row = static_cast<Eigen::Index>(result.time.size());
    for (std::size_t c = 0; c < channel_values.size(); ++c) result.channels(row, static_cast<Eigen::Index>(c)) = channel_values[c];
    result.time.push_back(t);
    result.position.emplace_back(y.x);
    result.velocity.emplace_back(y.v);
  };
  record(0.0);
  for (std::size_t step = 1; step <= steps; ++step) {
    const double t = static_cast<double>(step - 1) * dt;
    // Classical RK4 (Kutta 1901); the direct convolution's sums are formed once per step.
    if (convolution) convolution->begin_step(y.v);
    dynamics.derivative(t, y, k1, memory_force(0, y));
    advance(y, 0.5 * dt, k1, stage);
    dynamics.derivative(t + 0.5 * dt, stage, k2, memory_force(1, stage));
    advance(y, 0.5 * dt, k2, stage);
    dynamics.derivative(t + 0.5 * dt, stage, k3, memory_force(1, stage));
    advance(y, dt, k3, stage);
    dynamics.derivative(t + dt, stage, k4, memory_force(2, stage));
    y.x += dt / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
    y.v += dt / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
    y.p += dt / 6.0 * (k1.p + 2.0 * k2.p + 2.0 * k3.p + k4.p);
    y.q += dt / 6.0 * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
    if (!y.x.allFinite() || !y.v.allFinite()) {
      std::ostringstream m;
      m << "the motion became non-finite at t = " << static_cast<double>(step) * dt
        << " s (a nonlinear force stiffened beyond the step's stability; reduce simulation.time_step)";
      throw NumericalError(m.str());
    }
    for (Eigen::Index i = 0; i < modes; ++i) {
      const bool translation = i % 6 < 3;
      if (std::abs(y.x[i]) > (translation ? translation_limit : options.max_rotation)) {
        std::ostringstream m;
        m << body.mode_name(i) << " reached " << y.x[i] << (translation ? " m" : " rad") << " at t = "
          << static_cast<double>(step) * dt << " s, beyond any physical size (limit "
          << (translation ? translation_limit : options.max_rotation) << (translation ? " m" : " rad")
          << ", simulation.max_translation / max_rotation): the result is refused";
        throw NumericalError(m.str());
      }
    }
    if (step % static_cast<std::size_t>(options.output_every) == 0) record(static_cast<double>(step) * dt);
  }
  result.steps = steps;
  result.channels.conservativeResize(static_cast<Eigen::Index>(result.time.size()), result.channels.cols());
}

}  // namespace

SimulationResult simulate(const BodyModel& body, const ExternalForces& external, const ForceSeries* excitation,
                          const StepperOptions& options, double length) {
  return simulate(body, SystemForces::one_body(external), excitation, options, length);
}

SimulationResult simulate(const BodyModel& body, const SystemForces& external, const ForceSeries* excitation,
                          const StepperOptions& options, double length) {
  external.validate();
  SimulationResult result;
  result.stability = check_step(body, external, options);
  result.warnings = result.stability.warnings;
  if (!result.stability.unstable.empty() && !options.allow_unstable) {
    std::string message;
    for (const UnstableMode& mode : result.stability.unstable) message += (message.empty() ? "" : "; and ") + mode.describe();
    throw NumericalError(message + ". Nothing was integrated; set simulation.allow_unstable = true to run anyway");
  }
  for (const UnstableMode& mode : result.stability.unstable)
    result.warnings.push_back(mode.describe() + " (simulation.allow_unstable = true: integrated anyway)");
  const double translation_limit =
      options.max_translation > 0.0 ? options.max_translation : (length > 0.0 ? kTranslationLimitLengths * length : std::numeric_limits<double>::infinity());
  const auto steps = static_cast<std::size_t>(std::llround(options.duration / options.time_step));
  const double dt = options.time_step;
  const double end = static_cast<double>(steps) * dt;
  if (excitation && (excitation->start > 1e-9 * dt || excitation->end() < end - 1e-9 * dt)) {
    std::ostringstream m;
    m << "the excitation covers " << excitation->start << ".." << excitation->end() << " s but the simulation runs over 0.." << end << " s";
    throw InputError("", 0, "waves", m.str());
  }
  if (excitation && excitation->values.rows() != body.modes())
    throw InputError("", 0, "waves", "the excitation has " + std::to_string(excitation->values.rows()) + " modes; the bodies have " +
                                         std::to_string(body.modes()));
  if (!body.convolution.empty()) {
    HYDROBEM_VERIFY(body.radiation.empty(), "a body with both a state-space radiation model and a direct convolution");
    if (std::abs(body.convolution.time_step - dt) > 1e-12 * dt) {
      std::ostringstream m;
      m << "value " << dt << " s: the radiation convolution was built for time_step " << body.convolution.time_step << " s";
      throw InputError("", 0, "simulation.time_step", m.str());
    }
    if (body.convolution.passivity_margin < -kConvolutionPassivityTolerance) {
      std::ostringstream w;
      w << "the direct convolution's B(w) is not positive semi-definite everywhere (smallest eigenvalue of the scaled B_conv "
        << body.convolution.passivity_margin << " between the first table frequency and pi / dt): it can feed energy into the body there";
      result.warnings.push_back(w.str());
    }
  }
  if (external.is_one_body()) integrate<6>(body, external, excitation, options, translation_limit, result);
  else integrate<Eigen::Dynamic>(body, external, excitation, options, translation_limit, result);
  return result;
}

}  // namespace hydrobem::timedomain
