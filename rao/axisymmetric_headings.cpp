#include "rao/axisymmetric_headings.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <sstream>
#include <tuple>
#include <type_traits>
#include <utility>

#include "core/error.hpp"

namespace hydrobem::rao {
namespace {

constexpr int kModes = 6;
constexpr double kRotationFloor = 1e-3;
using Pair = std::pair<int, int>;
// Entries equal in an axisymmetric matrix (sign: +1 equal, -1 opposite), and entries that vanish
// (header), as 0-based (row, column); each also transposed.
constexpr std::array<std::tuple<Pair, Pair, double>, 3> kEqual{{{{0, 0}, {1, 1}, 1.0}, {{3, 3}, {4, 4}, 1.0}, {{0, 4}, {1, 3}, -1.0}}};
constexpr std::array<Pair, 13> kZero{{{0, 1}, {0, 2}, {0, 3}, {0, 5}, {1, 2}, {1, 4}, {1, 5}, {2, 3}, {2, 4}, {2, 5}, {3, 4}, {3, 5}, {4, 5}}};
constexpr std::array<std::tuple<Pair, Pair, double>, 1> kRestoringEqual{{{{3, 3}, {4, 4}, 1.0}}};
constexpr std::array<Pair, 3> kRestoringZero{{{2, 3}, {2, 4}, {3, 4}}};

std::string entry(const char* name, Pair p) {
  std::ostringstream text;
  text << name << "_" << p.first + 1 << p.second + 1;
  return text.str();
}

// Throws unless the matrices are axisymmetric to `tolerance` (header).
template <class Equal, class Zero>
void check(const std::vector<std::pair<double, const Eigen::MatrixXd*>>& matrices, const char* name, const Equal& equal,
           const Zero& zero, double tolerance, double area, const std::string& source) {
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(kModes);
  for (const auto& [w, m] : matrices) scale = scale.cwiseMax(m->diagonal().head(kModes).cwiseAbs());
  // A rotation that the body hardly resists (yaw; the hemisphere's roll and pitch about its
  // centre, A_44 ~ 1e-5 A_11 m^2) is numerical noise of the table: its scale is at least
  // kRotationFloor of the largest rotation's and of the translations' times the waterplane area.
  const double floor = kRotationFloor * std::max(area * scale.head(3).maxCoeff(), scale.tail(3).maxCoeff());
  for (int i = 3; i < kModes; ++i) scale[i] = std::max(scale[i], floor);
  const auto fail = [&](double w, const std::string& what, double value, double limit) {
    std::ostringstream m;
    m << "the body is not axisymmetric about its origin: " << what << " = " << value << " at "
      << (std::isinf(w) ? std::string("w = inf") : (w == 0.0 ? std::string("w = 0") : "w = " + std::to_string(w) + " rad/s"))
      << " (tolerance " << limit << "); headings cannot be made by turning the first one";
    throw InputError(source, 0, name, m.str());
  };
  for (const auto& [w, m] : matrices) {
    const auto& a = *m;
    for (const auto& [p, q, sign] : equal)
      for (bool transposed : {false, true}) {
        const Pair u = transposed ? Pair{p.second, p.first} : p, v = transposed ? Pair{q.second, q.first} : q;
        const double limit = tolerance * std::sqrt(scale[u.first] * scale[u.second]);
        const double difference = a(u.first, u.second) - sign * a(v.first, v.second);
        if (std::abs(difference) > limit)
          fail(w, entry(name, u) + (sign > 0 ? " - " : " + ") + entry(name, v), difference, limit);
      }
    for (const Pair& p : zero)
      for (const Pair& u : {p, Pair{p.second, p.first}}) {
        const double limit = tolerance * std::sqrt(scale[u.first] * scale[u.second]);
        if (std::abs(a(u.first, u.second)) > limit) fail(w, entry(name, u), a(u.first, u.second), limit);
      }
  }
}

// Each column of x (a vector of modes at heading beta_0) turned by d about z (header).
Eigen::VectorXcd turned(const Eigen::VectorXcd& x, double d) {
  Eigen::VectorXcd y = x;
  const double c = std::cos(d), s = std::sin(d);
  for (int first : {0, 3}) {
    y[first] = c * x[first] - s * x[first + 1];
    y[first + 1] = s * x[first] + c * x[first + 1];
  }
  return y;
}

template <class Matrix>
std::vector<Matrix> rotate(const std::vector<Matrix>& values, const std::vector<double>& d) {
  std::vector<Matrix> out;
  for (const Matrix& x : values) {
    Matrix y(x.rows(), static_cast<Eigen::Index>(d.size()));
    for (std::size_t h = 0; h < d.size(); ++h) {
      const Eigen::VectorXcd column = turned(x.col(0).template cast<std::complex<double>>(), d[h]);
      if constexpr (std::is_same_v<typename Matrix::Scalar, double>) y.col(static_cast<Eigen::Index>(h)) = column.real();
      else y.col(static_cast<Eigen::Index>(h)) = column;
    }
    out.push_back(std::move(y));
  }
  return out;
}

}  // namespace

HydroDatabase with_axisymmetric_headings(const HydroDatabase& table, const std::vector<double>& headings_deg,
                                         const std::string& source, double tolerance) {
  if (table.body_count() != 1 || table.modes != kModes)
    throw InputError(source, 0, "modes", "turning headings needs one rigid body of 6 modes; the table has " +
                                             std::to_string(table.modes) + " modes of " + std::to_string(table.body_count()) + " bodies");
  if (table.heading_deg.empty()) throw InputError(source, 0, "headings", "the table has no wave heading to turn");
  for (double beta : headings_deg)
    if (!std::isfinite(beta)) throw InputError(source, 0, "headings", "a heading to turn to is not finite");
  std::vector<std::pair<double, const Eigen::MatrixXd*>> added, damped;
  for (std::size_t k = 0; k < table.omega.size(); ++k) {
    if (k < table.added_mass.size()) added.emplace_back(table.omega[k], &table.added_mass[k]);
    if (k < table.damping.size()) damped.emplace_back(table.omega[k], &table.damping[k]);
  }
  if (table.added_mass_zero) added.emplace_back(0.0, &*table.added_mass_zero);
  if (table.added_mass_infinite) added.emplace_back(std::numeric_limits<double>::infinity(), &*table.added_mass_infinite);
  // The waterplane area C_33 / (rho g), m^2 (0 without a restoring matrix).
  const double area = table.restoring ? std::abs((*table.restoring)(2, 2)) / (table.rho * table.g) : 0.0;
  check(added, "A", kEqual, kZero, tolerance, area, source);
  check(damped, "B", kEqual, kZero, tolerance, area, source);
  if (table.restoring) check({{0.0, &*table.restoring}}, "C", kRestoringEqual, kRestoringZero, tolerance, area, source);

  std::vector<double> turn;  // d = beta - beta_0, rad
  for (double beta : headings_deg) turn.push_back((beta - table.heading_deg.front()) * std::numbers::pi / 180.0);
  HydroDatabase out = table;
  out.heading_deg = headings_deg;
  out.excitation = rotate(table.excitation, turn);
  out.froude_krylov = rotate(table.froude_krylov, turn);
  out.scattering = rotate(table.scattering, turn);
  out.haskind = rotate(table.haskind, turn);
  out.mean_drift_far_field = rotate(table.mean_drift_far_field, turn);
  out.mean_drift_near_field = rotate(table.mean_drift_near_field, turn);
  out.rao.clear();
  return out;
}

}  // namespace hydrobem::rao
