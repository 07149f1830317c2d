#include "rao/plausibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/error.hpp"

namespace hydrobem::rao {
namespace {

const char* const kModeNames[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// The scales of plausibility.hpp: V_ref (m^3) and the mode's length L_j (1 or R).
struct Scales {
  double reference_volume = 0.0;
  double radius = 0.0;
  double length_squared(Eigen::Index mode) const { return mode % 6 < 3 ? 1.0 : radius * radius; }
  double length(Eigen::Index mode) const { return mode % 6 < 3 ? 1.0 : radius; }
};

Scales scales_of(const HydroDatabase& db, const BodyScale& body) {
  // Several bodies: the largest body's volume and waterplane (a bound for each body's modes).
  double volume = 0.0;
  if (db.bodies.empty() && db.displaced_volumes) volume = std::abs(db.displaced_volumes->z());
  bool volumes = db.bodies.empty() ? db.displaced_volumes.has_value() : true;
  for (const HydroDatabase::Body& b : db.bodies) {
    volumes = volumes && b.displaced_volumes.has_value();
    if (b.displaced_volumes) volume = std::max(volume, std::abs(b.displaced_volumes->z()));
  }
  if (!volumes || !db.restoring || db.restoring->rows() < 3) {
    throw InputError(db.name, 0, "database",
                     "the plausibility guards need the displaced volume and the restoring matrix");
  }
  double c33 = 0.0;
  for (Eigen::Index heave = 2; heave < db.restoring->rows(); heave += 6) {
    c33 = std::max(c33, (*db.restoring)(heave, heave));
  }
  const double waterplane = std::max(0.0, c33 / (db.rho * db.g));
  double reference = std::max(volume, std::pow(waterplane, 1.5));
  if (std::isfinite(db.depth)) {  // squeeze flow under a flat bottom (plausibility.hpp)
    const double clearance = db.depth - body.draft;
    if (clearance > 0.0) reference *= std::max(1.0, std::sqrt(waterplane) / clearance);
  }
  if (!(reference > 0.0) || !(body.radius > 0.0)) {
    throw InputError(db.name, 0, "database",
                     "the plausibility guards need a body with a volume and a size");
  }
  return {reference, body.radius};
}

std::string mode_text(Eigen::Index mode) {
  std::string text = "mode " + std::to_string(mode + 1);
  return text + " (" + kModeNames[mode % 6] + ")";
}

std::string number(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value;
  return out.str();
}

// Throws when a diagonal added mass of `a` lies outside the bounds; `where` names the frequency.
void check_added_mass(const Eigen::MatrixXd& a, const Scales& s, double rho,
                      const std::string& where) {
  for (Eigen::Index j = 0; j < a.rows(); ++j) {
    const double scale = rho * s.reference_volume * s.length_squared(j);
    const double value = a(j, j);
    const bool too_large = value > kAddedMassFactor * scale;
    const bool too_negative = value < -kNegativeAddedMassFactor * scale;
    if (!too_large && !too_negative && std::isfinite(value)) continue;
    std::ostringstream reason;
    reason.precision(4);
    reason << "the added mass A" << j + 1 << j + 1 << " = " << value << " at " << where << " is "
           << value / scale << " times rho V_ref L^2 = " << scale << " (V_ref = "
           << s.reference_volume << " m^3, L = " << s.length(j) << " m), outside ["
           << -kNegativeAddedMassFactor << ", " << kAddedMassFactor
           << "]: no body moves that much fluid, so the solve is wrong (the body's placement, "
              "scale or normals), and no file was written";
    throw NumericalError(reason.str());
  }
}

// Keeps, per mode, the count of frequencies that fired and the worst one.
struct Tally {
  PlausibilityWarning worst;
  double excess = 0.0;  // value beyond the limit, relative to the limit
};

void record(std::vector<Tally>& tallies, Eigen::Index mode, double excess,
            const PlausibilityWarning& w) {
  Tally& t = tallies[static_cast<std::size_t>(mode)];
  const std::size_t count = t.worst.frequencies + 1;
  if (count == 1 || excess > t.excess) {
    t.worst = w;
    t.excess = excess;
  }
  t.worst.frequencies = count;
}

void collect(const std::vector<Tally>& tallies, std::size_t checked,
             std::vector<PlausibilityWarning>& out) {
  for (const Tally& t : tallies) {
    if (t.worst.frequencies == 0) continue;
    PlausibilityWarning w = t.worst;
    std::ostringstream m;
    m << "implausible " << (w.check == "haskind" ? "excitation" : "damping") << ", "
      << mode_text(w.mode - 1) << ", at " << w.frequencies << " of the " << checked
      << " frequencies checked (resolved, below any irregular frequency); worst at omega = "
      << number(w.omega) << " rad/s";
    if (w.check == "haskind") {
      m << ", heading " << number(*w.heading_deg) << " deg: the direct and Haskind excitations "
        << "differ by " << number(w.value) << ", more than the limit " << number(w.limit)
        << " (" << 100.0 * kHaskindTolerance << "% of the mode's scale)";
    } else {
      m << ": B" << w.mode << w.mode << " = " << number(w.value) << ", below -"
        << number(w.limit) << " (" << 100.0 * kNegativeDampingTolerance
        << "% of omega rho V_ref L^2); a body cannot absorb energy from its own waves";
    }
    if (2 * w.frequencies > checked) {  // not one frequency: the mesh or the body is at fault
      m << "; at most of the frequencies checked, so the solve as a whole is wrong (a broken or "
           "inside-out mesh), and no file was written";
      throw NumericalError(m.str());
    }
    m << "; an irregular frequency (no lid) or a broken mesh is the usual cause";
    w.message = m.str();
    out.push_back(std::move(w));
  }
}

}  // namespace

double irregular_frequency_bound(double waterplane_area, double g) {
  constexpr double kBesselJ0FirstZero = 2.404825557695773;
  if (!(waterplane_area > 0.0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(g * kBesselJ0FirstZero * std::sqrt(std::numbers::pi / waterplane_area));
}

std::vector<PlausibilityWarning> check_plausibility(const HydroDatabase& db,
                                                    const BodyScale& body) {
  const Scales s = scales_of(db, body);
  if (db.added_mass_zero) check_added_mass(*db.added_mass_zero, s, db.rho, "omega = 0");
  if (db.added_mass_infinite) check_added_mass(*db.added_mass_infinite, s, db.rho, "omega = inf");
  for (std::size_t k = 0; k < db.added_mass.size(); ++k) {
    check_added_mass(db.added_mass[k], s, db.rho, "omega = " + number(db.omega[k]) + " rad/s");
  }

  const auto modes = static_cast<std::size_t>(db.modes);
  std::vector<Tally> damping(modes), haskind(modes);
  const double waterplane = std::max(0.0, (*db.restoring)(2, 2) / (db.rho * db.g));
  const double highest = std::min(
      body.resolved_omega, body.lid ? std::numeric_limits<double>::infinity()
                                    : irregular_frequency_bound(waterplane, db.g));
  std::size_t checked = 0;
  for (std::size_t k = 0; k < db.omega.size(); ++k) {
    const double omega = db.omega[k];
    if (omega > highest) continue;
    ++checked;
    if (k < db.damping.size()) {
      const Eigen::MatrixXd& b = db.damping[k];
      for (Eigen::Index j = 0; j < b.rows(); ++j) {
        const double limit =
            kNegativeDampingTolerance * omega * db.rho * s.reference_volume * s.length_squared(j);
        if (!(b(j, j) < -limit)) continue;
        PlausibilityWarning w{"negative_damping", static_cast<int>(j + 1), 0, omega,
                              std::nullopt, b(j, j), limit, ""};
        record(damping, j, -b(j, j) / limit, w);
      }
    }
    if (k < db.haskind.size() && k < db.excitation.size() && db.excitation[k].cols() > 0) {
      const Eigen::MatrixXcd& x = db.excitation[k];
      const Eigen::MatrixXcd& h = db.haskind[k];
      // The largest force over the translations of every body, for the floor.
      double force = 0.0;
      for (Eigen::Index j = 0; j < x.rows(); ++j) {
        if (j % 6 < 3) force = std::max(force, x.row(j).cwiseAbs().maxCoeff());
      }
      for (Eigen::Index i = 0; i < x.rows(); ++i) {
        const double floor =
            std::max(kHaskindFloor * force,
                     1e-3 * db.rho * db.g * std::pow(s.reference_volume, 2.0 / 3.0)) *
            s.length(i);
        const double scale = std::max({x.row(i).cwiseAbs().maxCoeff(),
                                       h.row(i).cwiseAbs().maxCoeff(), floor});
        const double limit = kHaskindTolerance * scale;
        Eigen::Index worst = 0;
        const double difference = (x.row(i) - h.row(i)).cwiseAbs().maxCoeff(&worst);
        if (!(difference > limit)) continue;
        PlausibilityWarning w{"haskind", static_cast<int>(i + 1), 0, omega,
                              db.heading_deg[static_cast<std::size_t>(worst)], difference, limit,
                              ""};
        record(haskind, i, difference / limit, w);
      }
    }
  }
  std::vector<PlausibilityWarning> warnings;
  collect(damping, checked, warnings);
  collect(haskind, checked, warnings);
  return warnings;
}

}  // namespace hydrobem::rao
