#include "rao/wamit_text.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.hpp"

namespace hydrobem::rao::wamit_text {
namespace {

void check(bool condition, const std::string& field, const std::string& message) {
  if (!condition) throw InputError("", 0, field, message);
}

std::string shape(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + "x" + std::to_string(cols);
}

void check_square(const Eigen::MatrixXd& m, Eigen::Index n, const std::string& field) {
  check(m.rows() == n && m.cols() == n, field,
        "is " + shape(m.rows(), m.cols()) + ", expected " + shape(n, n));
}

// Per-frequency tables of modes x headings: empty, or one matrix of that shape per frequency.
template <class Matrix>
void check_heading_tables(const std::vector<Matrix>& table, const HydroDatabase& db,
                          const std::string& field) {
  if (table.empty()) return;
  const Eigen::Index n = db.modes;
  const auto nh = static_cast<Eigen::Index>(db.heading_deg.size());
  check(table.size() == db.omega.size(), field, "needs one matrix per frequency");
  for (const auto& x : table) {
    check(x.rows() == n && x.cols() == nh, field,
          "is " + shape(x.rows(), x.cols()) + ", expected modes x headings = " + shape(n, nh));
  }
}

}  // namespace

void require_consistent(const HydroDatabase& db) {
  const Eigen::Index n = db.modes;
  check(n > 0, "modes", "must be > 0");
  const std::size_t nf = db.omega.size();
  for (double w : db.omega) check(std::isfinite(w) && w > 0.0, "omega", "must be finite and > 0");
  check(db.added_mass.size() == nf && db.damping.size() == nf, "added_mass/damping",
        "need one matrix per frequency");
  for (std::size_t k = 0; k < nf; ++k) {
    check_square(db.added_mass[k], n, "added_mass");
    check_square(db.damping[k], n, "damping");
  }
  if (db.added_mass_zero) check_square(*db.added_mass_zero, n, "added_mass_zero");
  if (db.added_mass_infinite) check_square(*db.added_mass_infinite, n, "added_mass_infinite");
  if (db.restoring) check_square(*db.restoring, n, "restoring");
  if (db.mass) check_square(*db.mass, n, "mass");
  check_heading_tables(db.excitation, db, "excitation");
  check_heading_tables(db.haskind, db, "haskind");
  check_heading_tables(db.froude_krylov, db, "froude_krylov");
  check_heading_tables(db.scattering, db, "scattering");
  check_heading_tables(db.rao, db, "rao");
  check_heading_tables(db.mean_drift_far_field, db, "mean_drift_far_field");
  check_heading_tables(db.mean_drift_near_field, db, "mean_drift_near_field");
}

PairMask radiation_pairs(const HydroDatabase& db, bool all_pairs) {
  PairMask keep = PairMask::Constant(db.modes, db.modes, all_pairs);
  const auto mark = [&](const Eigen::MatrixXd& m) { keep = keep.array() || (m.array() != 0.0); };
  for (const auto& a : db.added_mass) mark(a);
  for (const auto& b : db.damping) mark(b);
  if (db.added_mass_zero) mark(*db.added_mass_zero);
  if (db.added_mass_infinite) mark(*db.added_mass_infinite);
  return keep;
}

double wave_period(double omega) { return 2.0 * std::numbers::pi / omega; }

std::string e_format(double value, int width, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%*.*E", width, digits - 1, value);
  return buffer;
}

std::string i_format(long long value, int width) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%*lld", width, value);
  return buffer;
}

}  // namespace hydrobem::rao::wamit_text
