#include "experiments/ship_model.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "core/error.hpp"
#include "experiments/experiment_folder.hpp"
#include "rao/wamit_reader.hpp"
#include "timedomain/simulation_file.hpp"

namespace hydrobem::experiments {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d s;
  s << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return s;
}

// Linear interpolation of a per-frequency table, held outside its range.
Matrix6d interpolate(const std::vector<double>& omega, const std::vector<Eigen::MatrixXd>& values, double w) {
  if (w <= omega.front()) return values.front().topLeftCorner(6, 6);
  if (w >= omega.back()) return values.back().topLeftCorner(6, 6);
  const auto upper = static_cast<std::size_t>(std::upper_bound(omega.begin(), omega.end(), w) - omega.begin());
  const double t = (w - omega[upper - 1]) / (omega[upper] - omega[upper - 1]);
  return ((1.0 - t) * values[upper - 1] + t * values[upper]).topLeftCorner(6, 6);
}

}  // namespace

void MassProperties::validate() const {
  if (!(mass > 0.0) || !std::isfinite(mass)) throw InputError("", 0, "mass", "must be > 0 kg, is " + std::to_string(mass));
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(center_of_gravity[i])) throw InputError("", 0, "center_of_gravity", "must be finite");
    if (!(gyration_radii[i] > 0.0) || !std::isfinite(gyration_radii[i]))
      throw InputError("", 0, "gyration_radii", "each radius must be > 0 m, radius " + std::to_string(i + 1) + " is " +
                                                    std::to_string(gyration_radii[i]));
  }
}

Matrix6d rigid_body_mass(const MassProperties& p) {
  p.validate();
  const Eigen::Vector3d& g = p.center_of_gravity;
  const Eigen::Matrix3d inertia_cog = (p.mass * p.gyration_radii.array().square()).matrix().asDiagonal();
  const Eigen::Matrix3d inertia_origin = inertia_cog + p.mass * (g.squaredNorm() * Eigen::Matrix3d::Identity() - g * g.transpose());
  Matrix6d m = Matrix6d::Zero();
  m.topLeftCorner<3, 3>() = p.mass * Eigen::Matrix3d::Identity();
  m.topRightCorner<3, 3>() = -p.mass * skew(g);
  m.bottomLeftCorner<3, 3>() = p.mass * skew(g);
  m.bottomRightCorner<3, 3>() = inertia_origin;
  return m;
}

double gyration_radius_from_origin_inertia(const MassProperties& p, int axis, double inertia_about_origin) {
  HYDROBEM_VERIFY(axis >= 0 && axis < 3, "axis " << axis);
  const Eigen::Vector3d& g = p.center_of_gravity;
  const double offset = g.squaredNorm() - g[axis] * g[axis];  // squared distance of the COG from the axis
  const double r2 = inertia_about_origin / p.mass - offset;
  if (!(r2 > 0.0))
    throw NumericalError("the inertia " + std::to_string(inertia_about_origin) + " kg m^2 about the origin is below the COG offset's m d^2 = " +
                         std::to_string(p.mass * offset) + " kg m^2: no positive radius of gyration reproduces it");
  return std::sqrt(r2);
}

MassProperties mass_properties_from_matrix(const Matrix6d& m) {
  MassProperties p;
  p.mass = m(0, 0);
  if (!(p.mass > 0.0)) throw InputError("", 0, "mass_matrix", "M11 (the mass) must be > 0 kg");
  // M(1,5) = m z_g, M(1,6) = -m y_g, M(2,6) = m x_g (rigid_body_mass above).
  p.center_of_gravity = Eigen::Vector3d(m(1, 5), -m(0, 5), m(0, 4)) / p.mass;
  const Eigen::Vector3d& g = p.center_of_gravity;
  const Eigen::Matrix3d inertia_cog =
      m.bottomRightCorner<3, 3>() - p.mass * (g.squaredNorm() * Eigen::Matrix3d::Identity() - g * g.transpose());
  for (int i = 0; i < 3; ++i) {
    if (!(inertia_cog(i, i) > 0.0))
      throw InputError("", 0, "mass_matrix", "the inertia about the COG, axis " + std::to_string(i + 1) + ", is not > 0");
    p.gyration_radii[i] = std::sqrt(inertia_cog(i, i) / p.mass);
  }
  return p;
}

std::string to_string(RadiationModel model) { return model == RadiationModel::StateSpace ? "state_space" : "table"; }

RadiationModel radiation_model_from_string(const std::string& text) {
  if (text == "state_space") return RadiationModel::StateSpace;
  if (text == "table") return RadiationModel::Table;
  throw InputError("", 0, "radiation", "'" + text + "' is not one of: state_space, table");
}

Matrix6d HydrodynamicModel::added_mass(double omega) const { return interpolate(table.omega, table.added_mass, omega); }
Matrix6d HydrodynamicModel::damping(double omega) const { return interpolate(table.omega, table.damping, omega); }

std::shared_ptr<const HydrodynamicModel> prepare_hydrodynamics(rao::HydroDatabase table, std::string source,
                                                               const HydrodynamicOptions& options) {
  auto model = std::make_shared<HydrodynamicModel>();
  if (!table.restoring) throw InputError(source, 0, "restoring", "the tables have no restoring matrix (WAMIT .hst file)");
  if (table.modes < 6) throw InputError(source, 0, "modes", "the tables need the 6 rigid-body modes");
  model->restoring = table.restoring->topLeftCorner(6, 6);
  model->memory = timedomain::compute_retardation(table, options.memory, source);
  model->radiation = timedomain::fit_radiation_state_space(model->memory, options.fit);
  model->excitation.emplace(table, source);
  model->warnings = model->memory.warnings;
  model->warnings.insert(model->warnings.end(), model->radiation.warnings.begin(), model->radiation.warnings.end());
  model->table = std::move(table);
  model->source = std::move(source);
  return model;
}

Matrix6d ShipModel::restoring() const {
  Matrix6d c = hydrodynamics->restoring;
  if (restoring_vcg) {
    const double correction = -mass.mass * hydrodynamics->table.g * (mass.center_of_gravity.z() - *restoring_vcg);
    c(3, 3) += correction;
    c(4, 4) += correction;
  }
  return c;
}

timedomain::BodyModel ShipModel::body() const {
  timedomain::BodyModel body;
  body.mass = mass_matrix();
  body.added_mass_infinite = hydrodynamics->radiation.added_mass_infinite;
  body.restoring = restoring();
  body.radiation = hydrodynamics->radiation;
  return body;
}

timedomain::ExternalForces ShipModel::external() const {
  timedomain::ExternalForces external;
  external.damping = damping;
  external.springs = springs;
  return external;
}

Matrix6cd ShipModel::impedance(double omega, RadiationModel radiation) const {
  const std::complex<double> i(0.0, 1.0);
  const Matrix6d m = mass_matrix();
  const Matrix6d stiffness = restoring() + springs;
  const Matrix6d viscous = damping.linear.asDiagonal();
  if (radiation == RadiationModel::Table) {
    const HydrodynamicModel& h = *hydrodynamics;
    return (-omega * omega * (m + h.added_mass(omega))).cast<std::complex<double>>() +
           i * omega * (h.damping(omega) + viscous).cast<std::complex<double>>() + stiffness.cast<std::complex<double>>();
  }
  const Matrix6d a_inf = hydrodynamics->radiation.added_mass_infinite;
  const Matrix6cd kernel = hydrodynamics->radiation.transfer(omega).topLeftCorner(6, 6);
  return (-omega * omega * (m + a_inf) + stiffness).cast<std::complex<double>>() + i * omega * (kernel + viscous.cast<std::complex<double>>());
}

Vector6cd ShipModel::rao(double omega, double heading_deg, RadiationModel radiation) const {
  return impedance(omega, radiation).partialPivLu().solve(hydrodynamics->excitation->at(omega, heading_deg));
}

ShipModel ship_model_from_simulation_file(const std::filesystem::path& file, const HydrodynamicOptions& options) {
  const timedomain::SimulationFile sim = timedomain::read_simulation_file(file);
  rao::HydroDatabase table = rao::read_wamit_tables(sim.tables_prefix, sim.scaling);
  table.depth = sim.depth;
  ShipModel ship;
  ship.hydrodynamics = prepare_hydrodynamics(std::move(table), sim.tables_prefix.string(), options);
  try {
    ship.mass = mass_properties_from_matrix(sim.mass);
  } catch (const InputError& error) {
    throw InputError(file.string(), 0, "body." + error.field(), error.message());
  }
  ship.restoring_vcg = sim.restoring_vcg;
  ship.damping = sim.external.damping;
  ship.springs = sim.external.springs;
  return ship;
}

ShipModel ship_model_from_experiment(const Experiment& e, const std::optional<std::filesystem::path>& tables_prefix,
                                     double length_scale, const HydrodynamicOptions& options) {
  const std::optional<std::filesystem::path> prefix = tables_prefix ? tables_prefix : e.ship.tables_prefix;
  if (!prefix)
    throw InputError((e.folder / "experiment.toml").string(), 0, "ship.tables",
                     "no tables to read: give ship.tables (a WAMIT-format prefix, e.g. the output of `hydrobem solve` on ship.run)");
  rao::WamitScaling scaling{e.rho, e.g, length_scale};
  rao::HydroDatabase table = rao::read_wamit_tables(*prefix, scaling);
  table.depth = e.depth;
  ShipModel ship;
  ship.hydrodynamics = prepare_hydrodynamics(std::move(table), prefix->string(), options);
  ship.mass = {e.ship.mass, e.ship.center_of_gravity, e.ship.gyration_radii};
  return ship;
}

}  // namespace hydrobem::experiments
