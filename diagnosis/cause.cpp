#include "diagnosis/cause.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace hydrobem::diagnosis {
namespace {

struct CauseEntry {
  Cause cause;
  const char* name;
  std::vector<CauseParameter> parameters;
};

const std::vector<CauseEntry>& entries() {
  static const std::vector<CauseEntry> table = {
      {Cause::None, "none", {}},
      {Cause::ViscousRollDamping, "viscous_roll_damping",
       {{"b44_linear", "N m s/rad", 0.0}, {"b44_quadratic", "N m s^2/rad^2", 0.0}}},
      {Cause::ViscousPitchDamping, "viscous_pitch_damping",
       {{"b55_linear", "N m s/rad", 0.0}, {"b55_quadratic", "N m s^2/rad^2", 0.0}}},
      {Cause::HeadingOffset, "heading_offset", {{"heading_offset_deg", "deg", 0.0}}},
      {Cause::FrequencyDependentHeading, "frequency_dependent_heading", {{"speed_m_s", "m/s", 0.0}}},
      {Cause::PassingShipSuction, "passing_ship_suction", {{"suction_gain", "-", 0.0}}},
      {Cause::GaugeTimeOffset, "gauge_time_offset", {{"time_offset_s", "s", 0.0}}},
      {Cause::InertiaError, "inertia_error", {{"roll_inertia_factor", "-", 1.0}, {"pitch_inertia_factor", "-", 1.0}}},
      {Cause::GmError, "gm_error", {{"gm_change_m", "m", 0.0}}},
      {Cause::HorizontalRestoring, "horizontal_restoring",
       {{"c11_n_per_m", "N/m", 0.0}, {"c22_n_per_m", "N/m", 0.0}, {"c66_n_m_per_rad", "N m/rad", 0.0}}},
      {Cause::SensorMisalignment, "sensor_misalignment",
       {{"misalignment_deg", "deg", 0.0},
        {"roll_from_pitch", "-", 0.0},
        {"pitch_from_roll", "-", 0.0},
        {"surge_from_sway", "-", 0.0},
        {"sway_from_surge", "-", 0.0}}},
      {Cause::WaveGaugeGain, "wave_gauge_gain", {{"gauge_gain", "-", 1.0}}},
  };
  return table;
}

const CauseEntry& entry(Cause cause) {
  for (const CauseEntry& e : entries())
    if (e.cause == cause) return e;
  HYDROBEM_VERIFY(false, "unknown cause " << static_cast<int>(cause));
}

}  // namespace

std::string to_string(Cause cause) { return entry(cause).name; }

Cause cause_from_string(const std::string& text) {
  std::string known;
  for (const CauseEntry& e : entries()) {
    if (text == e.name) return e.cause;
    known += (known.empty() ? "" : ", ") + std::string(e.name);
  }
  throw InputError("", 0, "cause", "'" + text + "' is not one of: " + known);
}

const std::vector<Cause>& all_causes() {
  static const std::vector<Cause> causes = [] {
    std::vector<Cause> list;
    for (const CauseEntry& e : entries())
      if (e.cause != Cause::None) list.push_back(e.cause);
    return list;
  }();
  return causes;
}

const std::vector<CauseParameter>& cause_parameters(Cause cause) { return entry(cause).parameters; }

const Effect* find_effect(const std::vector<Effect>& effects, Cause cause) {
  for (const Effect& e : effects)
    if (e.cause == cause) return &e;
  return nullptr;
}

double effect_parameter(const std::vector<Effect>& effects, Cause cause, const std::string& name) {
  const Effect* e = find_effect(effects, cause);
  return e ? e->parameter(name) : Effect{cause, {}}.parameter(name);
}

double Effect::parameter(const std::string& name) const {
  for (const CauseParameter& p : cause_parameters(cause)) {
    if (p.name != name) continue;
    const auto found = parameters.find(name);
    return found == parameters.end() ? p.neutral : found->second;
  }
  throw InputError("", 0, to_string(cause) + "." + name, "not a parameter of this cause");
}

Eigen::VectorXd Effect::values() const {
  const std::vector<CauseParameter>& list = cause_parameters(cause);
  Eigen::VectorXd v(static_cast<Eigen::Index>(list.size()));
  for (std::size_t i = 0; i < list.size(); ++i) v[static_cast<Eigen::Index>(i)] = parameter(list[i].name);
  return v;
}

Effect Effect::from_values(Cause cause, const Eigen::VectorXd& values) {
  const std::vector<CauseParameter>& list = cause_parameters(cause);
  HYDROBEM_VERIFY(values.size() == static_cast<Eigen::Index>(list.size()),
                  to_string(cause) << " has " << list.size() << " parameters, " << values.size() << " values given");
  Effect effect{cause, {}};
  for (std::size_t i = 0; i < list.size(); ++i) effect.parameters[list[i].name] = values[static_cast<Eigen::Index>(i)];
  return effect;
}

void Effect::validate() const {
  const std::string prefix = to_string(cause) + ".";
  for (const auto& [name, value] : parameters) {
    bool known = false;
    for (const CauseParameter& p : cause_parameters(cause)) known = known || p.name == name;
    if (!known) throw InputError("", 0, prefix + name, "not a parameter of this cause");
    require_option(std::isfinite(value), prefix + name, value, "must be finite");
  }
  switch (cause) {
    case Cause::ViscousRollDamping:
    case Cause::ViscousPitchDamping:
    case Cause::HorizontalRestoring:
      for (const CauseParameter& p : cause_parameters(cause))
        require_option(parameter(p.name) >= 0.0, prefix + p.name, parameter(p.name), "must be >= 0");
      break;
    case Cause::PassingShipSuction:
      require_option(parameter("suction_gain") >= 0.0, prefix + "suction_gain", parameter("suction_gain"), "must be >= 0");
      break;
    case Cause::InertiaError:
    case Cause::WaveGaugeGain:
      for (const CauseParameter& p : cause_parameters(cause))
        require_option(parameter(p.name) > 0.0, prefix + p.name, parameter(p.name), "must be > 0");
      break;
    case Cause::FrequencyDependentHeading:
      require_option(parameter("speed_m_s") > 0.0, prefix + "speed_m_s", parameter("speed_m_s"), "must be > 0");
      break;
    default:
      break;
  }
}

ShipModel apply_to_model(const ShipModel& ship, const std::vector<Effect>& effects) {
  ShipModel out = ship;
  for (const Effect& e : effects) {
    switch (e.cause) {
      case Cause::ViscousRollDamping:
        out.damping.linear[3] += e.parameter("b44_linear");
        out.damping.quadratic[3] += e.parameter("b44_quadratic");
        break;
      case Cause::ViscousPitchDamping:
        out.damping.linear[4] += e.parameter("b55_linear");
        out.damping.quadratic[4] += e.parameter("b55_quadratic");
        break;
      case Cause::InertiaError:
        // I_g = m k^2 about the COG: a factor f on I_g is sqrt(f) on the radius.
        out.mass.gyration_radii[0] *= std::sqrt(e.parameter("roll_inertia_factor"));
        out.mass.gyration_radii[1] *= std::sqrt(e.parameter("pitch_inertia_factor"));
        break;
      case Cause::GmError: {
        // C44 = m g GM_T, C55 = m g GM_L (WAMIT manual v7.4, eq. 3.2, gravity's and buoyancy's
        // shares together): a VCG error changes both metacentric heights by the same amount.
        const double change = out.mass.mass * out.hydrodynamics->table.g * e.parameter("gm_change_m");
        out.springs(3, 3) += change;
        out.springs(4, 4) += change;
        break;
      }
      case Cause::HorizontalRestoring:
        out.springs(0, 0) += e.parameter("c11_n_per_m");
        out.springs(1, 1) += e.parameter("c22_n_per_m");
        out.springs(5, 5) += e.parameter("c66_n_m_per_rad");
        break;
      default:
        break;
    }
  }
  return out;
}

void apply_to_sensors(Eigen::MatrixXd& motions, const std::vector<Effect>& effects) {
  HYDROBEM_VERIFY(motions.cols() == 6, "motions need 6 columns, have " << motions.cols());
  for (const Effect& e : effects) {
    if (e.cause != Cause::SensorMisalignment) continue;
    const double a = e.parameter("misalignment_deg") * std::numbers::pi / 180.0;
    const double c = std::cos(a), s = std::sin(a);
    // Per pair (p, q): the sensor's axes turned by a about z, so a vector (u, v) of the ship's axes
    // reads (c u + s v, -s u + c v) in the sensor's; then each channel also reads the stated
    // fraction of the other (non-orthogonal axes): p_m = p_r + f_pq q_r, q_m = q_r + f_qp p_r.
    struct Pair {
      int p, q;
      const char *p_from_q, *q_from_p;
    };
    for (const Pair pair : {Pair{0, 1, "surge_from_sway", "sway_from_surge"}, Pair{3, 4, "roll_from_pitch", "pitch_from_roll"}}) {
      const Eigen::VectorXd u = motions.col(pair.p), v = motions.col(pair.q);
      const Eigen::VectorXd ur = c * u + s * v, vr = -s * u + c * v;
      motions.col(pair.p) = ur + e.parameter(pair.p_from_q) * vr;
      motions.col(pair.q) = vr + e.parameter(pair.q_from_p) * ur;
    }
  }
}

}  // namespace hydrobem::diagnosis
