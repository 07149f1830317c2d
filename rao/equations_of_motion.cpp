#include "rao/equations_of_motion.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <sstream>

#include <Eigen/LU>

#include "core/error.hpp"

namespace hydrobem::rao {
namespace {

std::string number(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

void check_matrix(const Eigen::MatrixXd& m, int modes, const char* field) {
  if (m.size() == 0) return;
  if (m.rows() != modes || m.cols() != modes) {
    throw InputError("", 0, field,
                     "is " + std::to_string(m.rows()) + "x" + std::to_string(m.cols()) +
                         ", expected " + std::to_string(modes) + "x" + std::to_string(modes));
  }
  if (!m.allFinite()) throw InputError("", 0, field, "holds a value that is not finite");
}

void check_required_matrix(const Eigen::MatrixXd& m, int modes, const char* field) {
  if (m.size() == 0) throw InputError("", 0, field, "is empty");
  check_matrix(m, modes, field);
}

// Lorentz's equivalent linear damping (Journee & Massie 2001, sec. 6.3.2):
// B_eq = 8/(3 pi) omega a |xi| Bq, for amplitudes |xi| per unit wave amplitude.
Eigen::VectorXd equivalent_damping(const Eigen::VectorXd& bq, double omega, double a,
                                   const Eigen::VectorXd& amplitude) {
  return (8.0 / (3.0 * std::numbers::pi)) * omega * a * bq.cwiseProduct(amplitude);
}

}  // namespace

void LinearisationOptions::validate() const {
  if (max_iterations < 1) {
    throw InputError("", 0, "max_iterations", "must be >= 1, got " + std::to_string(max_iterations));
  }
  if (!(tolerance > 0.0 && std::isfinite(tolerance))) {
    throw InputError("", 0, "tolerance", "must be finite and > 0, got " + number(tolerance));
  }
  if (!(relaxation > 0.0 && relaxation <= 1.0)) {
    throw InputError("", 0, "relaxation", "must be in (0, 1], got " + number(relaxation));
  }
}

void MotionModel::validate(int modes) const {
  check_matrix(mass, modes, "mass");
  check_matrix(external_damping, modes, "external_damping");
  check_matrix(external_stiffness, modes, "external_stiffness");
  if (quadratic_damping.size() != 0) {
    if (quadratic_damping.size() != modes) {
      throw InputError("", 0, "quadratic_damping",
                       "has " + std::to_string(quadratic_damping.size()) + " values, expected " +
                           std::to_string(modes) + " (one per mode)");
    }
    if (!quadratic_damping.allFinite() || quadratic_damping.minCoeff() < 0.0) {
      throw InputError("", 0, "quadratic_damping", "values must be finite and >= 0");
    }
  }
  if (!fixed_modes.empty()) {
    if (fixed_modes.size() != static_cast<std::size_t>(modes)) {
      throw InputError("", 0, "fixed_modes",
                       "has " + std::to_string(fixed_modes.size()) + " values, expected " +
                           std::to_string(modes) + " (one per mode)");
    }
    if (std::find(fixed_modes.begin(), fixed_modes.end(), false) == fixed_modes.end()) {
      throw InputError("", 0, "fixed_modes", "every mode is fixed: there is no motion to solve");
    }
  }
  if (!(wave_amplitude > 0.0 && std::isfinite(wave_amplitude))) {
    throw InputError("", 0, "wave_amplitude", "must be finite and > 0, got " + number(wave_amplitude));
  }
  linearisation.validate();
}

RaoAtFrequency solve_rao_with_report(const HydroDatabase& db, std::size_t frequency_index,
                                     const MotionModel& model) {
  const int n = db.modes;
  model.validate(n);
  HYDROBEM_VERIFY(frequency_index < db.omega.size(),
                  "frequency index " << frequency_index << " of " << db.omega.size());
  if (db.excitation.size() != db.omega.size()) {
    throw InputError("", 0, "excitation", "the database has no excitation for every frequency");
  }
  const Eigen::MatrixXcd& excitation = db.excitation[frequency_index];
  if (excitation.rows() != n || excitation.cols() != static_cast<Eigen::Index>(db.heading_deg.size())) {
    throw InputError("", 0, "excitation",
                     "is " + std::to_string(excitation.rows()) + "x" + std::to_string(excitation.cols()) +
                         ", expected modes x headings = " + std::to_string(n) + "x" +
                         std::to_string(db.heading_deg.size()));
  }
  check_required_matrix(db.added_mass.at(frequency_index), n, "added_mass");
  check_required_matrix(db.damping.at(frequency_index), n, "damping");
  if (db.restoring) check_required_matrix(*db.restoring, n, "restoring");
  const Eigen::MatrixXd* mass = model.mass.size() ? &model.mass : (db.mass ? &*db.mass : nullptr);
  if (!mass) throw InputError("", 0, "mass", "neither the model nor the database gives a mass matrix");
  check_required_matrix(*mass, n, "mass");
  if (model.use_database_restoring && !db.restoring) {
    throw InputError("", 0, "restoring",
                     "use_database_restoring is set but the database has no restoring matrix");
  }

  const double w = db.omega[frequency_index];
  Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(n, n);
  if (model.use_database_restoring) stiffness += *db.restoring;
  if (model.external_stiffness.size()) stiffness += model.external_stiffness;
  Eigen::MatrixXd linear_damping = db.damping[frequency_index];
  if (model.external_damping.size()) linear_damping += model.external_damping;
  // WAMIT manual eq. 3.15: Z = -w^2 (M + A) + i w (B + B_ext) + C + C_ext.
  Eigen::MatrixXcd base =
      (-w * w * (*mass + db.added_mass[frequency_index]) + stiffness).cast<std::complex<double>>() +
      std::complex<double>(0.0, w) * linear_damping.cast<std::complex<double>>();
  Eigen::MatrixXcd x = excitation;
  // A fixed mode: the identity's row and column and no force, so xi_j = 0 (header).
  for (std::size_t j = 0; j < model.fixed_modes.size(); ++j) {
    if (!model.fixed_modes[j]) continue;
    const auto i = static_cast<Eigen::Index>(j);
    base.row(i).setZero();
    base.col(i).setZero();
    base(i, i) = 1.0;
    x.row(i).setZero();
  }

  auto solve = [&](const Eigen::MatrixXcd& z, const Eigen::MatrixXcd& rhs) -> Eigen::MatrixXcd {
    Eigen::FullPivLU<Eigen::MatrixXcd> lu(z);
    if (!lu.isInvertible()) {
      throw NumericalError("equations of motion: singular impedance matrix at omega = " +
                           number(w) + " rad/s (a mode with no mass, stiffness or damping?)");
    }
    return lu.solve(rhs);
  };

  const auto nh = static_cast<std::size_t>(x.cols());
  RaoAtFrequency out;
  out.headings.resize(nh);
  const bool quadratic = model.quadratic_damping.size() != 0 && model.quadratic_damping.maxCoeff() > 0.0;
  if (!quadratic) {
    out.rao = solve(base, x);
    for (auto& report : out.headings) report.equivalent_damping = Eigen::VectorXd::Zero(n);
    return out;
  }

  out.rao.resize(n, x.cols());
  const auto& opt = model.linearisation;
  const std::complex<double> iw(0.0, w);
  for (std::size_t h = 0; h < nh; ++h) {
    const auto col = static_cast<Eigen::Index>(h);
    LinearisationReport& report = out.headings[h];
    // Start from the response without quadratic damping; where that system is singular
    // (undamped resonance), from a response equal to the wave amplitude (1 m/m, 1 rad/m).
    Eigen::VectorXd amplitude = Eigen::VectorXd::Ones(n);
    if (Eigen::FullPivLU<Eigen::MatrixXcd> lu(base); lu.isInvertible()) {
      amplitude = lu.solve(x.col(col)).cwiseAbs();
    }
    Eigen::VectorXcd xi;
    report.converged = false;
    for (report.iterations = 1; report.iterations <= opt.max_iterations; ++report.iterations) {
      report.equivalent_damping =
          equivalent_damping(model.quadratic_damping, w, model.wave_amplitude, amplitude);
      Eigen::MatrixXcd z = base;
      z.diagonal() += iw * report.equivalent_damping.cast<std::complex<double>>();
      xi = solve(z, x.col(col));
      const Eigen::VectorXd computed = xi.cwiseAbs();
      const double scale = std::max(computed.maxCoeff(), std::numeric_limits<double>::min());
      report.relative_change = (computed - amplitude).cwiseAbs().maxCoeff() / scale;
      if (report.relative_change <= opt.tolerance) {
        report.converged = true;
        break;
      }
      amplitude += opt.relaxation * (computed - amplitude);
    }
    report.iterations = std::min(report.iterations, opt.max_iterations);
    out.rao.col(col) = xi;
  }
  return out;
}

Eigen::MatrixXcd solve_rao(const HydroDatabase& db, std::size_t frequency_index,
                           const MotionModel& model) {
  RaoAtFrequency result = solve_rao_with_report(db, frequency_index, model);
  for (std::size_t h = 0; h < result.headings.size(); ++h) {
    const auto& r = result.headings[h];
    if (!r.converged) {
      throw NumericalError("equivalent linearisation did not converge at omega = " +
                           number(db.omega[frequency_index]) + " rad/s, heading " +
                           number(db.heading_deg.at(h)) + " deg: relative change " +
                           number(r.relative_change) + " after " + std::to_string(r.iterations) +
                           " iterations");
    }
  }
  return std::move(result.rao);
}

std::string RaoFailure::describe() const {
  std::ostringstream s;
  s << "omega = " << omega << " rad/s, ";
  if (heading_deg) {
    s << "heading " << *heading_deg << " deg";
  } else {
    s << "every heading";
  }
  s << ": " << reason;
  return s.str();
}

std::string RaoSweepSummary::brief_report() const {
  std::ostringstream s;
  const std::size_t nh = frequencies.empty() ? 0 : frequencies.front().headings.size();
  s << frequencies.size() << " frequencies x " << nh << " headings, at most " << max_iterations
    << " linearisation iterations, ";
  if (failures.empty()) {
    s << "all converged";
  } else {
    s << failures.size() << " failed (first: omega = " << failures.front().omega
      << " rad/s: " << failures.front().reason << ")";
  }
  return s.str();
}

RaoSweepSummary compute_raos(HydroDatabase& db, const MotionModel& model) {
  model.validate(db.modes);
  RaoSweepSummary summary;
  const auto n = static_cast<Eigen::Index>(db.modes);
  const auto nh = static_cast<Eigen::Index>(db.heading_deg.size());
  db.rao.assign(db.omega.size(),
                Eigen::MatrixXcd::Constant(n, nh, std::numeric_limits<double>::quiet_NaN()));
  for (std::size_t k = 0; k < db.omega.size(); ++k) {
    try {
      RaoAtFrequency result = solve_rao_with_report(db, k, model);
      for (std::size_t h = 0; h < result.headings.size(); ++h) {
        const auto& r = result.headings[h];
        summary.max_iterations = std::max(summary.max_iterations, r.iterations);
        if (r.converged) {
          db.rao[k].col(static_cast<Eigen::Index>(h)) = result.rao.col(static_cast<Eigen::Index>(h));
        } else {
          summary.failures.push_back({db.omega[k], db.heading_deg[h],
                                      "linearisation not converged after " +
                                          std::to_string(r.iterations) + " iterations"});
        }
      }
      summary.frequencies.push_back(std::move(result));
    } catch (const NumericalError& e) {
      summary.failures.push_back({db.omega[k], std::nullopt, e.what()});
      summary.frequencies.push_back({});
    }
  }
  return summary;
}

}  // namespace hydrobem::rao
