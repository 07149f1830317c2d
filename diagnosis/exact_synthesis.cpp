// The exact synthesizer of diagnosis/exact_synthesis.hpp: the sea, the true ship and its hidden
// effects, the suction's response, the sensors and the folder.
#include "diagnosis/exact_synthesis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>

#include <fftw3.h>

#include "core/atomic_file.hpp"
#include "core/text_format.hpp"
#include "core/dispersion.hpp"
#include "core/error.hpp"
#include "diagnosis/slender_suction.hpp"
#include "rao/wamit_writer.hpp"

namespace hydrobem::diagnosis {
namespace {




constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;
constexpr int kSuctionPadding = 8;              // the suction's FFT grid, in record lengths
constexpr int kMaxLinearisationIterations = 500;
constexpr double kLinearisationTolerance = 1e-10;
constexpr std::uint64_t kPhaseStream = 1, kFrequencyStream = 2, kNoiseStream = 3;

void require(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw InputError("", 0, field, message);
}

std::mt19937_64 generator(const ExactSynthesisSpec& spec, int repeat, std::uint64_t stream) {
  std::seed_seq sequence{static_cast<std::uint32_t>(spec.seed), static_cast<std::uint32_t>(spec.seed >> 32), static_cast<std::uint32_t>(repeat),
                         static_cast<std::uint32_t>(stream), 0x5eedu};
  return std::mt19937_64(sequence);
}

Eigen::Index sample_count(const ExactSynthesisSpec& spec) { return static_cast<Eigen::Index>(std::llround(spec.duration * spec.sample_rate)); }

// ---- The sea ---------------------------------------------------------------------------------

// JONSWAP (DNV-RP-C205 (2010) eqs. 3.5.5-3.5.6): S(w) = A_g S_PM(w) gamma^exp(-(w - wp)^2 /
// (2 sigma^2 wp^2)), S_PM = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (w / wp)^-4), A_g = 1 - 0.287 ln gamma,
// sigma = 0.07 for w <= wp, 0.09 above (m^2 s/rad).
double jonswap(double omega, const ExactSea& sea) {
  const double wp = 2.0 * kPi / sea.peak_period;
  const double pm = 5.0 / 16.0 * sea.significant_height * sea.significant_height * std::pow(wp, 4) * std::pow(omega, -5) *
                    std::exp(-1.25 * std::pow(omega / wp, -4));
  const double sigma = omega <= wp ? 0.07 : 0.09;
  return (1.0 - 0.287 * std::log(sea.gamma)) * pm * std::pow(sea.gamma, std::exp(-std::pow(omega - wp, 2) / (2.0 * sigma * sigma * wp * wp)));
}

// The sea's frequency range: the given one, or 0.5 wp .. 4 wp, clipped to the table's.
std::pair<double, double> sea_band(const ExactSynthesisSpec& spec) {
  const double wp = 2.0 * kPi / spec.sea.peak_period;
  const double table_low = spec.ship.table.omega.front(), table_high = spec.ship.table.omega.back();
  const double low = spec.sea.omega_min > 0.0 ? spec.sea.omega_min : std::max(0.5 * wp, table_low);
  const double high = spec.sea.omega_max > 0.0 ? spec.sea.omega_max : std::min(4.0 * wp, table_high);
  return {low, high};
}

// The side of the passing ship's track the origin lies on: +1 port, -1 starboard. The track is
// the line y = track_y travelled toward direction gamma; its port normal is (-sin g, cos g).
int side_of_track(const experiments::PassingShip& ship) {
  return -ship.track_y * std::cos(ship.direction_deg * kDegree) > 0.0 ? 1 : -1;
}

std::vector<ExactComponent> sea_components(const ExactSynthesisSpec& spec, const TableInterpolation& table, int repeat) {
  const auto [low, high] = sea_band(spec);
  std::mt19937_64 phases = generator(spec, repeat, kPhaseStream), jitter = generator(spec, repeat, kFrequencyStream);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> omegas;
  double width = 0.0;
  if (spec.sea.periodic) {
    width = 2.0 * kPi / (static_cast<double>(sample_count(spec)) / spec.sample_rate);
    for (long n = static_cast<long>(std::ceil(low / width)); n * width <= high; ++n) omegas.push_back(n * width);
  } else {
    width = (high - low) / spec.sea.components;
    for (int n = 0; n < spec.sea.components; ++n) omegas.push_back(low + width * (n + uniform(jitter)));
  }
  require(!omegas.empty(), "sea", "no wave component lies in [" + number_text(low) + ", " + number_text(high) + "] rad/s");
  const double offset = effect_parameter(spec.hidden, Cause::HeadingOffset, "heading_offset_deg");
  const Effect* kelvin = find_effect(spec.hidden, Cause::FrequencyDependentHeading);
  const double g = spec.ship.table.g, depth = spec.ship.table.depth;
  std::vector<ExactComponent> components;
  for (double omega : omegas) {
    ExactComponent c;
    c.omega = omega;
    c.amplitude = std::sqrt(2.0 * jonswap(omega, spec.sea) * width);
    c.phase = 2.0 * kPi * uniform(phases);
    c.heading_deg = spec.sea.heading_deg + offset;
    if (kelvin) {
      // cause.hpp frequency_dependent_heading: cos theta = c(w) / U, beta = gamma + s theta.
      const double speed = kelvin->parameter("speed_m_s");
      const double celerity = omega / core::wave_number(omega, depth, g);
      const double theta = celerity < speed ? std::acos(celerity / speed) : 0.0;
      c.heading_deg = spec.passing_ship->direction_deg + side_of_track(*spec.passing_ship) * theta / kDegree + offset;
    }
    c.heading_deg = table.heading_in_range(c.heading_deg, kelvin ? "frequency_dependent_heading.speed_m_s" : "sea.heading_deg");
    components.push_back(c);
  }
  return components;
}

// ---- The true ship ---------------------------------------------------------------------------

// B_eq = sqrt(8/pi) sigma_v B_2 per mode, sigma_v^2 = sum_k |w_k a_k xi_k|^2 / 2 (the header's
// stochastic linearisation), iterated with under-relaxation 1/2 to a fixed point.
Vector6d equivalent_damping(const TableInterpolation& table, const RigidBody& body, const std::vector<ExactComponent>& components) {
  Vector6d equivalent = Vector6d::Zero();
  if (body.quadratic_damping.isZero(0.0)) return equivalent;
  for (int iteration = 0; iteration < kMaxLinearisationIterations; ++iteration) {
    Vector6d variance = Vector6d::Zero();
    for (const ExactComponent& c : components)
      variance += 0.5 * (c.omega * c.amplitude * exact_rao(table, body, c.omega, c.heading_deg, equivalent).cwiseAbs()).cwiseAbs2();
    const Vector6d target = std::sqrt(8.0 / kPi) * variance.cwiseSqrt().cwiseProduct(body.quadratic_damping);
    const Vector6d next = equivalent + 0.5 * (target - equivalent);
    const double change = (next - equivalent).cwiseAbs().maxCoeff();
    equivalent = next;
    if (change <= kLinearisationTolerance * std::max(equivalent.cwiseAbs().maxCoeff(), 1e-300)) return equivalent;
  }
  throw NumericalError("the stochastic linearisation of the quadratic damping did not converge in " + std::to_string(kMaxLinearisationIterations) +
                       " iterations");
}

// ---- The suction -----------------------------------------------------------------------------

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};

// The suction force's spectrum on the padded grid t_m = (m - first) dt, m = 0 .. P - 1, the record
// at m = first .. first + N - 1 (surge, sway, yaw rows; FFTW's r2c, unnormalised).
struct SuctionSpectrum {
  Eigen::Index length = 0, first = 0;
  double step = 0.0;
  std::vector<std::array<std::complex<double>, 3>> bins;  // 0 .. P/2
};

// (FFTW's planner is not thread-safe: the plans here are made by the calling thread, one
// synthesis at a time.)
SuctionSpectrum suction_spectrum(const ExactSynthesisSpec& spec, double gain) {
  const experiments::PassingShip& p = *spec.passing_ship;
  const rao::HydroDatabase& table = spec.ship.table;
  const SlenderSuction model({p.length, spec.passing_block_coefficient * p.length * p.beam * p.draft}, {*spec.ship.length, spec.ship.mass.mass / table.rho},
                             table.rho, table.depth);
  const double velocity = p.speed * std::cos(p.direction_deg * kDegree);
  SuctionSpectrum out;
  const Eigen::Index n = sample_count(spec);
  out.length = kSuctionPadding * n;
  out.first = (out.length - n) / 2;
  out.step = 1.0 / spec.sample_rate;
  out.bins.assign(static_cast<std::size_t>(out.length / 2 + 1), {});
  std::unique_ptr<double, FftwFree> real(static_cast<double*>(fftw_malloc(sizeof(double) * static_cast<std::size_t>(out.length))));
  std::unique_ptr<fftw_complex, FftwFree> complex(static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * out.bins.size())));
  const fftw_plan plan = fftw_plan_dft_r2c_1d(static_cast<int>(out.length), real.get(), complex.get(), FFTW_ESTIMATE);
  std::vector<SuctionLoad> loads(static_cast<std::size_t>(out.length));
  for (Eigen::Index m = 0; m < out.length; ++m) {
    const double t = out.step * static_cast<double>(m - out.first);
    loads[static_cast<std::size_t>(m)] = model.at(velocity * (t - *p.abeam_time), p.track_y, velocity);
  }
  for (int row = 0; row < 3; ++row) {
    for (Eigen::Index m = 0; m < out.length; ++m) {
      const SuctionLoad& l = loads[static_cast<std::size_t>(m)];
      real.get()[m] = gain * (row == 0 ? l.surge : row == 1 ? l.sway : l.yaw);
    }
    fftw_execute(plan);
    for (std::size_t k = 0; k < out.bins.size(); ++k) out.bins[k][static_cast<std::size_t>(row)] = {complex.get()[k][0], complex.get()[k][1]};
  }
  fftw_destroy_plan(plan);
  return out;
}

// The response to the suction on the record grid (N x 6): xi(w_k) = Z^{-1} F(w_k) per bin up to
// the table's last frequency (the pulse holds nothing above it), the zero-frequency bin 0.
Eigen::MatrixXd suction_motions(const SuctionSpectrum& force, const TableInterpolation& table, const RigidBody& body, const Vector6d& equivalent,
                                Eigen::Index samples) {
  const std::size_t bins = force.bins.size();
  std::unique_ptr<double, FftwFree> real(static_cast<double*>(fftw_malloc(sizeof(double) * static_cast<std::size_t>(force.length))));
  std::unique_ptr<fftw_complex, FftwFree> complex(static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * bins)));
  const fftw_plan plan = fftw_plan_dft_c2r_1d(static_cast<int>(force.length), complex.get(), real.get(), FFTW_ESTIMATE);
  std::vector<Vector6cd> motion(bins, Vector6cd::Zero());
  for (std::size_t k = 1; k < bins; ++k) {
    const double omega = 2.0 * kPi * static_cast<double>(k) / (static_cast<double>(force.length) * force.step);
    if (omega > table.omega_max()) break;
    Vector6cd f = Vector6cd::Zero();
    f[0] = force.bins[k][0], f[1] = force.bins[k][1], f[5] = force.bins[k][2];
    motion[k] = response(table, body, omega, f, equivalent);
  }
  Eigen::MatrixXd out(samples, 6);
  for (int mode = 0; mode < 6; ++mode) {
    for (std::size_t k = 0; k < bins; ++k) complex.get()[k][0] = motion[k][mode].real(), complex.get()[k][1] = motion[k][mode].imag();
    fftw_execute(plan);
    for (Eigen::Index n = 0; n < samples; ++n) out(n, mode) = real.get()[force.first + n] / static_cast<double>(force.length);
  }
  fftw_destroy_plan(plan);
  return out;
}

// ---- Sensors ---------------------------------------------------------------------------------

const char* kChannels[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// measured = (I + F) R(a) true per triad (the header).
void misalign(const ExactSynthesisSpec& spec, Eigen::MatrixXd& motions) {
  const double a = effect_parameter(spec.hidden, Cause::SensorMisalignment, "misalignment_deg") * kDegree;
  Matrix6d sensor = Matrix6d::Identity();
  for (int first : {0, 3}) {  // (surge, sway) and (roll, pitch), cause.hpp
    sensor(first, first) = std::cos(a), sensor(first, first + 1) = std::sin(a);
    sensor(first + 1, first) = -std::sin(a), sensor(first + 1, first + 1) = std::cos(a);
  }
  Matrix6d mixing = Matrix6d::Identity();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (i != j && i / 3 == j / 3) {
        const auto it = spec.mixing.find(std::string(kChannels[i]) + "_from_" + kChannels[j]);
        if (it != spec.mixing.end()) mixing(i, j) = it->second;
      }
  motions = motions * (mixing * sensor).transpose();
}

void add_noise(Eigen::VectorXd& channel, double fraction, std::mt19937_64& random) {
  if (fraction <= 0.0) return;
  const double rms = std::sqrt(channel.squaredNorm() / static_cast<double>(channel.size()));
  std::normal_distribution<double> normal(0.0, fraction * rms);
  for (Eigen::Index k = 0; k < channel.size(); ++k) channel[k] += normal(random);
}

// ---- Files -----------------------------------------------------------------------------------

std::string run_name(int repeat) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "T%02d", repeat + 1);
  return buffer;
}

void write_experiment_toml(const ExactSynthesisSpec& spec, const std::filesystem::path& folder) {
  const rao::HydroDatabase& table = spec.ship.table;
  write_file_atomically(folder / "experiment.toml", [&](std::ostream& out) {
    out << "# A synthetic experiment written by the exact frequency-domain synthesizer (diagnosis/exact_synthesis.hpp):\n"
           "# the NOMINAL model is stated here; hidden effects, if any, act only on the records.\n";
    out << "name = " << toml_string(spec.name) << '\n';
    out << "water_depth_m = " << (std::isinf(table.depth) ? std::string("\"infinite\"") : toml_number(table.depth)) << '\n';
    out << "density_kg_m3 = " << toml_number(table.rho) << '\n';
    out << "gravity_m_s2 = " << toml_number(table.g) << "\n\n";
    out << "[ship]\ntables = " << toml_string("tables/" + spec.name) << '\n';
    out << "mass_kg = " << toml_number(spec.ship.mass.mass) << '\n';
    out << "cog_m = " << toml_vector(spec.ship.mass.center_of_gravity) << '\n';
    out << "gyration_radii_m = " << toml_vector(spec.ship.mass.gyration_radii) << '\n';
    for (const auto& [key, value] : {std::pair{"length_m", spec.ship.length}, std::pair{"beam_m", spec.ship.beam}, std::pair{"draft_m", spec.ship.draft}})
      if (value) out << key << " = " << toml_number(*value) << '\n';
    for (const experiments::Gauge& g : spec.gauges)
      out << "\n[[gauges]]\nname = " << toml_string(g.name) << "\nx_m = " << toml_number(g.x) << "\ny_m = " << toml_number(g.y) << '\n';
    if (spec.passing_ship) {
      const experiments::PassingShip& p = *spec.passing_ship;
      out << "\n[passing_ship]\nlength_m = " << toml_number(p.length) << "\nbeam_m = " << toml_number(p.beam) << "\ndraft_m = " << toml_number(p.draft)
          << "\nspeed_m_s = " << toml_number(p.speed) << "\ntrack_y_m = " << toml_number(p.track_y) << "\ndirection_deg = " << toml_number(p.direction_deg)
          << '\n';
      if (p.abeam_time) out << "abeam_time_s = " << toml_number(*p.abeam_time) << '\n';
    }
    for (int r = 0; r < spec.repeats; ++r)
      out << "\n[[runs]]\nfile = " << toml_string("runs/" + run_name(r) + ".csv") << "\nheading_deg = " << toml_number(spec.sea.heading_deg) << '\n';
  });
}

void write_run(const ExactSynthesisSpec& spec, const ExactRepeat& r, int repeat, const std::filesystem::path& path) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "# " << spec.name << ", repeat " << repeat + 1 << " (synthetic, exact frequency-domain synthesis)\nt_s";
    for (const experiments::Gauge& g : spec.gauges) out << ',' << g.name << "_m";
    for (int mode = 0; mode < 6; ++mode) out << ',' << experiments::column_name(experiments::mode_at(mode));
    out << '\n';
    for (Eigen::Index n = 0; n < r.motions.rows(); ++n) {
      out << number_text(r.step * static_cast<double>(n));
      for (const Eigen::VectorXd& eta : r.gauges) out << ',' << number_text(eta[n]);
      for (int mode = 0; mode < 6; ++mode) out << ',' << number_text(mode >= 3 ? r.motions(n, mode) / kDegree : r.motions(n, mode));
      out << '\n';
    }
  });
}

}  // namespace

const std::vector<std::string>& sensor_mixing_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        if (i != j && i / 3 == j / 3) out.push_back(std::string(kChannels[i]) + "_from_" + kChannels[j]);
    return out;
  }();
  return names;
}

void ExactSynthesisSpec::validate() const {
  require(!name.empty() && name.find_first_of("/\\\"") == std::string::npos, "name", "'" + name + "' must be a non-empty file name (no '/', '\\' or '\"')");
  const TableInterpolation table(ship.table, "ship.table");  // its own checks
  ship.mass.validate();
  require(!gauges.empty(), "gauges", "at least one gauge is needed");
  for (std::size_t i = 0; i < gauges.size(); ++i) {
    require(!gauges[i].name.empty() && gauges[i].name.find_first_of(",\"\n #") == std::string::npos, "gauges.name",
            "'" + gauges[i].name + "' must be a non-empty column name (no ',', '\"', '#' or blanks)");
    require(std::isfinite(gauges[i].x) && std::isfinite(gauges[i].y), "gauges." + gauges[i].name, "its position must be finite");
    for (std::size_t j = 0; j < i; ++j) require(gauges[j].name != gauges[i].name, "gauges.name", "'" + gauges[i].name + "' is given twice");
  }
  require(sea.significant_height > 0.0 && std::isfinite(sea.significant_height), "sea.significant_height", "must be > 0 m");
  require(sea.peak_period > 0.0 && std::isfinite(sea.peak_period), "sea.peak_period", "must be > 0 s");
  require(sea.gamma >= 1.0 && sea.gamma <= 20.0, "sea.gamma", "must lie in [1, 20]");
  require(std::isfinite(sea.heading_deg), "sea.heading_deg", "must be finite");
  require(sea.components >= 1, "sea.components", "must be >= 1");
  const auto [low, high] = sea_band(*this);
  require(low > 0.0 && high > low, "sea.omega_min", "the sea's range [" + number_text(low) + ", " + number_text(high) + "] rad/s is empty");
  require(low >= table.omega_min() * (1.0 - 1e-9) && high <= table.omega_max() * (1.0 + 1e-9), "sea.omega_max",
          "the sea's range [" + number_text(low) + ", " + number_text(high) + "] rad/s must lie inside the table's [" + number_text(table.omega_min()) + ", " +
              number_text(table.omega_max()) + "] rad/s");
  for (const auto& [field, f] : {std::pair{"noise.gauge_fraction", noise.gauge_fraction}, std::pair{"noise.motion_fraction", noise.motion_fraction}})
    require(f >= 0.0 && f < 10.0, field, "must lie in [0, 10)");
  require(repeats >= 1, "output.repeats", "must be >= 1");
  require(duration > 0.0 && std::isfinite(duration), "output.duration", "must be > 0 s");
  require(sample_rate > 0.0 && std::isfinite(sample_rate), "output.sample_rate", "must be > 0 Hz");
  require(sample_count(*this) >= 16, "output.duration", "must hold at least 16 samples at the sample rate");
  require(high < kPi * sample_rate, "output.sample_rate",
          "is " + number_text(sample_rate) + " Hz: its Nyquist frequency " + number_text(kPi * sample_rate) + " rad/s lies below the sea's " + number_text(high) + " rad/s");
  for (std::size_t i = 0; i < hidden.size(); ++i) {
    hidden[i].validate();
    require(hidden[i].cause != Cause::None, "effects.cause", "'none' is not an effect to hide");
    for (std::size_t j = 0; j < i; ++j) require(hidden[j].cause != hidden[i].cause, "effects.cause", to_string(hidden[i].cause) + " is given twice");
  }
  for (const auto& [key, value] : mixing) {
    const auto& names = sensor_mixing_names();
    require(std::find(names.begin(), names.end(), key) != names.end(), "effects.sensor_misalignment." + key,
            "is not a misalignment fraction (<channel>_from_<channel> within one triad, e.g. roll_from_pitch)");
    require(std::isfinite(value) && std::abs(value) < 1.0, "effects.sensor_misalignment." + key, "must lie in (-1, 1)");
  }
  require(passing_block_coefficient > 0.0 && passing_block_coefficient <= 1.0, "passing_ship.block_coefficient", "must lie in (0, 1]");
  const bool kelvin = find_effect(hidden, Cause::FrequencyDependentHeading) != nullptr;
  const bool suction = find_effect(hidden, Cause::PassingShipSuction) != nullptr;
  if (kelvin || suction) {
    require(passing_ship.has_value(), "passing_ship", "the hidden wake effects need the passing ship");
    require(std::abs(std::sin(passing_ship->direction_deg * kDegree)) < 1e-9, "passing_ship.direction_deg",
            "the track y = track_y_m runs along x: the direction must be 0 or 180 deg");
    require(passing_ship->track_y != 0.0, "passing_ship.track_y_m", "the track must not pass through the ship");
  }
  if (suction) {
    require(passing_ship->abeam_time.has_value(), "passing_ship.abeam_time_s", "the suction needs the time the ship passes abeam");
    require(ship.length.has_value() && *ship.length > 0.0, "ship.length_m", "the suction needs the ship's length");
    require(passing_ship->length > 0.0 && passing_ship->beam > 0.0 && passing_ship->draft > 0.0, "passing_ship.length_m",
            "the suction needs the passing ship's length, beam and draft");
  }
}

RigidBody true_body(const ExactSynthesisSpec& spec) {
  const std::vector<Effect>& h = spec.hidden;
  experiments::MassProperties mass = spec.ship.mass;
  // cause.hpp inertia_error: I_true = factor I_stated about the COG (radius times sqrt(factor)).
  mass.gyration_radii[0] *= std::sqrt(effect_parameter(h, Cause::InertiaError, "roll_inertia_factor"));
  mass.gyration_radii[1] *= std::sqrt(effect_parameter(h, Cause::InertiaError, "pitch_inertia_factor"));
  RigidBody body;
  body.mass = mass_matrix(mass);
  body.restoring = spec.ship.table.restoring->topLeftCorner(6, 6) + spec.ship.springs;
  const double gm = effect_parameter(h, Cause::GmError, "gm_change_m") * mass.mass * spec.ship.table.g;  // C44, C55 + m g dGM
  body.restoring(3, 3) += gm;
  body.restoring(4, 4) += gm;
  body.restoring(0, 0) += effect_parameter(h, Cause::HorizontalRestoring, "c11_n_per_m");
  body.restoring(1, 1) += effect_parameter(h, Cause::HorizontalRestoring, "c22_n_per_m");
  body.restoring(5, 5) += effect_parameter(h, Cause::HorizontalRestoring, "c66_n_m_per_rad");
  body.linear_damping = spec.ship.linear_damping;
  body.quadratic_damping = spec.ship.quadratic_damping;
  body.linear_damping[3] += effect_parameter(h, Cause::ViscousRollDamping, "b44_linear");
  body.quadratic_damping[3] += effect_parameter(h, Cause::ViscousRollDamping, "b44_quadratic");
  body.linear_damping[4] += effect_parameter(h, Cause::ViscousPitchDamping, "b55_linear");
  body.quadratic_damping[4] += effect_parameter(h, Cause::ViscousPitchDamping, "b55_quadratic");
  return body;
}

namespace {

ExactRepeat synthesize(const ExactSynthesisSpec& spec, const TableInterpolation& table, const RigidBody& body, const SuctionSpectrum* suction,
                       int repeat) {
  ExactRepeat out;
  out.step = 1.0 / spec.sample_rate;
  const Eigen::Index samples = sample_count(spec);
  out.components = sea_components(spec, table, repeat);
  out.equivalent_damping = equivalent_damping(table, body, out.components);
  const double tau = effect_parameter(spec.hidden, Cause::GaugeTimeOffset, "time_offset_s");
  const double gain = effect_parameter(spec.hidden, Cause::WaveGaugeGain, "gauge_gain");
  const double g = spec.ship.table.g, depth = spec.ship.table.depth;

  out.true_motions = Eigen::MatrixXd::Zero(samples, 6);
  out.gauges.assign(spec.gauges.size(), Eigen::VectorXd::Zero(samples));
  for (const ExactComponent& c : out.components) {
    const Vector6cd motion = c.amplitude * exact_rao(table, body, c.omega, c.heading_deg, out.equivalent_damping);
    const double k = core::wave_number(c.omega, depth, g), b = c.heading_deg * kDegree;
    // eta_g = a e^{-i k (x cos b + y sin b)} per gauge; the record at t reads eta(t + tau) x gain.
    std::vector<std::complex<double>> gauge(spec.gauges.size());
    for (std::size_t i = 0; i < gauge.size(); ++i)
      gauge[i] = gain * c.amplitude * std::polar(1.0, c.omega * tau - k * (spec.gauges[i].x * std::cos(b) + spec.gauges[i].y * std::sin(b)));
    for (Eigen::Index n = 0; n < samples; ++n) {
      const std::complex<double> z = std::polar(1.0, c.omega * out.step * static_cast<double>(n) + c.phase);
      for (int mode = 0; mode < 6; ++mode) out.true_motions(n, mode) += (motion[mode] * z).real();
      for (std::size_t i = 0; i < gauge.size(); ++i) out.gauges[i][n] += (gauge[i] * z).real();
    }
  }
  if (suction) out.true_motions += suction_motions(*suction, table, body, out.equivalent_damping, samples);

  out.motions = out.true_motions;
  misalign(spec, out.motions);
  std::mt19937_64 random = generator(spec, repeat, kNoiseStream);
  for (Eigen::VectorXd& eta : out.gauges) add_noise(eta, spec.noise.gauge_fraction, random);
  for (int mode = 0; mode < 6; ++mode) {
    Eigen::VectorXd channel = out.motions.col(mode);
    add_noise(channel, spec.noise.motion_fraction, random);
    out.motions.col(mode) = channel;
  }
  return out;
}

std::optional<SuctionSpectrum> suction_of(const ExactSynthesisSpec& spec) {
  const double gain = effect_parameter(spec.hidden, Cause::PassingShipSuction, "suction_gain");
  if (!find_effect(spec.hidden, Cause::PassingShipSuction) || gain == 0.0) return std::nullopt;
  return suction_spectrum(spec, gain);
}

}  // namespace

ExactRepeat synthesize_exact_repeat(const ExactSynthesisSpec& spec, int repeat) {
  spec.validate();
  require(repeat >= 0 && repeat < spec.repeats, "repeat", "must lie in [0, repeats)");
  const TableInterpolation table(spec.ship.table, "ship.table");
  const std::optional<SuctionSpectrum> suction = suction_of(spec);
  return synthesize(spec, table, true_body(spec), suction ? &*suction : nullptr, repeat);
}

void write_exact_experiment(const ExactSynthesisSpec& spec, const std::filesystem::path& folder) {
  spec.validate();
  const TableInterpolation table(spec.ship.table, "ship.table");
  const RigidBody body = true_body(spec);
  const std::optional<SuctionSpectrum> suction = suction_of(spec);
  std::filesystem::create_directories(folder / "runs");
  std::filesystem::create_directories(folder / "tables");
  rao::HydroDatabase stated = spec.ship.table;
  stated.name = spec.name;
  stated.length_scale = 1.0;  // the folder is read with ULEN = 1
  stated.rao.clear();
  stated.mass.reset();
  rao::WamitWriteOptions options;
  options.significant_digits = 12;
  rao::write_wamit_tables(stated, folder / "tables" / spec.name, options);
  for (int r = 0; r < spec.repeats; ++r)
    write_run(spec, synthesize(spec, table, body, suction ? &*suction : nullptr, r), r, folder / "runs" / (run_name(r) + ".csv"));
  write_experiment_toml(spec, folder);
}

ExactSynthesisSpec exact_spec_from(const SynthesisSpec& spec) {
  const auto refuse = [](const std::string& field, const std::string& what) {
    throw InputError("", 0, field, what + ": the exact frequency-domain synthesizer does not make it (output.method = \"time_domain\" does)");
  };
  if (spec.waves.kind != SyntheticWaveKind::Spectrum) refuse("waves.kind", "'" + to_string(spec.waves.kind) + "' waves");
  if (spec.decay_tests) refuse("output.decay_tests", "decay tests");
  if (spec.time_step > 0.0) refuse("output.time_step", "a stepper's time step");
  if (spec.warm_up) refuse("output.warm_up", "a warm-up (its records are a steady state)");
  if (spec.speed_spread > 0.0 || spec.track_spread > 0.0) refuse("passing_ship.speed_spread", "the passing ship's per-repeat jitter");
  require(spec.ship.hydrodynamics != nullptr, "model", "the ship has no tables");
  ExactSynthesisSpec out;
  out.name = spec.name;
  out.ship.table = spec.ship.hydrodynamics->table;
  out.ship.table.depth = spec.depth;
  if (spec.ship.restoring_vcg && out.ship.table.restoring) {
    // Gravity's share of C44 and C55 moved from the tables' VCG to the stated COG (WAMIT v7.4 eq. 3.2).
    const double correction = -spec.ship.mass.mass * out.ship.table.g * (spec.ship.mass.center_of_gravity.z() - *spec.ship.restoring_vcg);
    (*out.ship.table.restoring)(3, 3) += correction;
    (*out.ship.table.restoring)(4, 4) += correction;
  }
  out.ship.mass = spec.ship.mass;
  out.ship.linear_damping = spec.ship.damping.linear;
  out.ship.quadratic_damping = spec.ship.damping.quadratic;
  out.ship.springs = spec.ship.springs;
  out.ship.length = spec.ship_length, out.ship.beam = spec.ship_beam, out.ship.draft = spec.ship_draft;
  out.gauges = spec.gauges;
  out.passing_ship = spec.passing_ship;
  out.passing_block_coefficient = spec.passing_block_coefficient;
  const timedomain::SpectrumOptions& w = spec.waves.spectrum;
  out.sea.significant_height = w.significant_height;
  out.sea.peak_period = w.peak_period;
  out.sea.gamma = w.kind == timedomain::SpectrumKind::Jonswap ? w.gamma : 1.0;
  out.sea.heading_deg = w.heading_deg;
  out.sea.omega_min = w.omega_min;
  out.sea.omega_max = w.omega_max;
  out.sea.components = w.component_count;
  out.hidden = spec.hidden;
  out.noise = {spec.noise.gauge_fraction, spec.noise.motion_fraction};
  out.repeats = spec.repeats;
  out.duration = spec.duration;
  out.sample_rate = spec.sample_rate;
  out.seed = spec.seed;
  return out;
}

}  // namespace hydrobem::diagnosis
