#include "diagnosis/exact_response.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include <Eigen/LU>

#include "core/error.hpp"

namespace hydrobem::diagnosis {
namespace {

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.8g", value);
  return buffer;
}

// The bracket [i, i + 1] of `x` in the ascending `grid` and the weight of i + 1.
std::pair<std::size_t, double> bracket(const std::vector<double>& grid, double x) {
  const auto upper = std::upper_bound(grid.begin(), grid.end(), x);
  std::size_t i = upper == grid.begin() ? 0 : static_cast<std::size_t>(upper - grid.begin()) - 1;
  i = std::min(i, grid.size() - 2);
  return {i, (x - grid[i]) / (grid[i + 1] - grid[i])};
}

// A linear from (0, zero_value) to (w_1, first) for 0 <= w < w_1.
Matrix6d towards_zero(const Matrix6d& zero_value, const Matrix6d& first, double omega, double first_omega) {
  const double f = std::max(omega, 0.0) / first_omega;
  return (1.0 - f) * zero_value + f * first;
}

}  // namespace

TableInterpolation::TableInterpolation(rao::HydroDatabase table, std::string source) : table_(std::move(table)), source_(std::move(source)) {
  const auto refuse = [&](const std::string& field, const std::string& why) { throw InputError(source_, 0, field, why); };
  if (table_.modes < 6) refuse("modes", "the tables need the 6 rigid-body modes");
  if (table_.omega.size() < 2) refuse("omega", "the tables need at least two frequencies to interpolate");
  if (!std::is_sorted(table_.omega.begin(), table_.omega.end()) ||
      std::adjacent_find(table_.omega.begin(), table_.omega.end()) != table_.omega.end())
    refuse("omega", "the table's frequencies must be strictly ascending");
  if (table_.damping.size() != table_.omega.size() || table_.added_mass.size() != table_.omega.size())
    refuse("damping", "the tables have no added mass and damping at every frequency (WAMIT .1)");
  if (table_.excitation.size() != table_.omega.size() || table_.heading_deg.empty())
    refuse("excitation", "the tables have no excitation (WAMIT .3)");
  if (!table_.restoring) refuse("restoring", "the tables have no restoring matrix (WAMIT .hst)");
  heading_order_.resize(table_.heading_deg.size());
  std::iota(heading_order_.begin(), heading_order_.end(), Eigen::Index{0});
  std::sort(heading_order_.begin(), heading_order_.end(),
            [&](Eigen::Index a, Eigen::Index b) { return table_.heading_deg[static_cast<std::size_t>(a)] < table_.heading_deg[static_cast<std::size_t>(b)]; });
  for (Eigen::Index column : heading_order_) sorted_headings_.push_back(table_.heading_deg[static_cast<std::size_t>(column)]);
}

Matrix6d TableInterpolation::added_mass(double omega) const {
  const Matrix6d first = table_.added_mass.front().topLeftCorner(6, 6);
  if (omega < omega_min()) {
    if (!table_.added_mass_zero) return first;
    return towards_zero(table_.added_mass_zero->topLeftCorner(6, 6), first, omega, omega_min());
  }
  if (omega > omega_max()) throw InputError(source_, 0, "omega", number(omega) + " rad/s lies above the table's last frequency " + number(omega_max()));
  const auto [i, f] = bracket(table_.omega, omega);
  return (1.0 - f) * table_.added_mass[i].topLeftCorner(6, 6) + f * table_.added_mass[i + 1].topLeftCorner(6, 6);
}

Matrix6d TableInterpolation::damping(double omega) const {
  if (omega < omega_min()) return towards_zero(Matrix6d::Zero(), table_.damping.front().topLeftCorner(6, 6), omega, omega_min());
  if (omega > omega_max()) throw InputError(source_, 0, "omega", number(omega) + " rad/s lies above the table's last frequency " + number(omega_max()));
  const auto [i, f] = bracket(table_.omega, omega);
  return (1.0 - f) * table_.damping[i].topLeftCorner(6, 6) + f * table_.damping[i + 1].topLeftCorner(6, 6);
}

double TableInterpolation::heading_in_range(double heading_deg, const std::string& field) const {
  const double low = sorted_headings_.front(), high = sorted_headings_.back();
  constexpr double kSlack = 1e-9;
  for (double turn : {0.0, 360.0, -360.0, 720.0, -720.0}) {
    const double h = heading_deg + turn;
    if (h >= low - kSlack && h <= high + kSlack) return std::clamp(h, low, high);
  }
  throw InputError(source_, 0, field,
                   "a wave heading of " + number(heading_deg) + " deg lies outside the table's headings [" + number(low) + ", " + number(high) +
                       "] deg (interpolated, never extrapolated)");
}

Vector6cd TableInterpolation::excitation(double omega, double heading_deg, const std::string& field) const {
  constexpr double kSlack = 1e-9;
  if (omega < omega_min() * (1.0 - kSlack) || omega > omega_max() * (1.0 + kSlack))
    throw InputError(source_, 0, field,
                     "a wave component at " + number(omega) + " rad/s lies outside the table's frequencies [" + number(omega_min()) + ", " +
                         number(omega_max()) + "] rad/s");
  const auto [i, f] = bracket(table_.omega, std::clamp(omega, omega_min(), omega_max()));
  const double h = heading_in_range(heading_deg, field);
  std::size_t j = 0;
  double g = 0.0;
  if (sorted_headings_.size() > 1) std::tie(j, g) = bracket(sorted_headings_, h);
  const auto column = [&](std::size_t frequency, std::size_t n) -> Vector6cd {
    return table_.excitation[frequency].col(heading_order_[std::min(n, heading_order_.size() - 1)]).head(6);
  };
  const Vector6cd low = (1.0 - g) * column(i, j) + g * column(i, j + 1);
  const Vector6cd high = (1.0 - g) * column(i + 1, j) + g * column(i + 1, j + 1);
  return (1.0 - f) * low + f * high;
}

Matrix6d mass_matrix(const experiments::MassProperties& mass) {
  const double m = mass.mass;
  const Eigen::Vector3d& c = mass.center_of_gravity;
  Eigen::Matrix3d skew;
  skew << 0.0, -c.z(), c.y(), c.z(), 0.0, -c.x(), -c.y(), c.x(), 0.0;
  const Eigen::Matrix3d inertia_cog = m * mass.gyration_radii.cwiseAbs2().asDiagonal().toDenseMatrix();
  Matrix6d out;
  out.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  out.topRightCorner<3, 3>() = -m * skew;
  out.bottomLeftCorner<3, 3>() = m * skew;
  out.bottomRightCorner<3, 3>() = inertia_cog + m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  return out;
}

Vector6cd response(const TableInterpolation& table, const RigidBody& body, double omega, const Vector6cd& force, const Vector6d& equivalent) {
  const std::complex<double> iw(0.0, omega);
  const Matrix6cd z = (-omega * omega * (body.mass + table.added_mass(omega)) + body.restoring).cast<std::complex<double>>() +
                      iw * Matrix6cd((table.damping(omega) + Matrix6d((body.linear_damping + equivalent).asDiagonal())).cast<std::complex<double>>());
  const Eigen::FullPivLU<Matrix6cd> lu(z);
  if (!lu.isInvertible()) throw NumericalError("the equation of motion is singular at " + number(omega) + " rad/s");
  return lu.solve(force);
}

Vector6cd exact_rao(const TableInterpolation& table, const RigidBody& body, double omega, double heading_deg, const Vector6d& equivalent) {
  return response(table, body, omega, table.excitation(omega, heading_deg), equivalent);
}

}  // namespace hydrobem::diagnosis
