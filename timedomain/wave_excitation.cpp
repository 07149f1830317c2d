#include "timedomain/wave_excitation.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>

#include "core/dispersion.hpp"
#include "core/error.hpp"
#include "timedomain/table_interpolation.hpp"

namespace hydrobem::timedomain {
namespace {

constexpr double kHighFrequencyEnergy = 0.01;  // warn when this fraction of the record's variance lies above the table

}  // namespace

ExcitationTable::ExcitationTable(const rao::HydroDatabase& table, std::string source)
    : source_(std::move(source)), omega_(table.omega), heading_deg_(table.heading_deg), g_(table.g), depth_(table.depth) {
  if (table.excitation.size() != table.omega.size() || table.omega.empty() || table.heading_deg.empty())
    throw InputError(source_, 0, "excitation", "the table has no wave excitation X(w, beta) (WAMIT .3 file); waves cannot be applied");
  excitation_.reserve(table.excitation.size());
  excitation_ = table.excitation;
  modes_ = excitation_.front().rows();
  for (std::size_t h = 1; h < heading_deg_.size(); ++h)
    if (!(heading_deg_[h] > heading_deg_[h - 1]))
      throw InputError(source_, 0, "heading", "the table's headings must ascend");
}

Eigen::VectorXcd ExcitationTable::at(double omega, double heading_deg) const {
  if (omega > omega_.back()) return Eigen::VectorXcd::Zero(modes_);
  const GridBracket h = heading_bracket(heading_deg_, heading_deg, source_);
  const GridBracket f = frequency_bracket(omega_, omega);
  auto at_frequency = [&](std::size_t k) -> Eigen::VectorXcd {
    return (1.0 - h.weight) * excitation_[k].col(static_cast<Eigen::Index>(h.low)) +
           h.weight * excitation_[k].col(static_cast<Eigen::Index>(h.high));
  };
  return (1.0 - f.weight) * at_frequency(f.low) + f.weight * at_frequency(f.high);
}

ForceSeries components_excitation(const std::vector<WaveComponent>& components, const ExcitationTable& table,
                                  double step, Eigen::Index count, double ramp) {
  ForceSeries series;
  series.step = step;
  series.values = Eigen::MatrixXd::Zero(table.modes(), count);
  for (const auto& c : components) {
    // Re{a e^{i phi} X e^{i w t}}, e^{i w t} advanced by one rotation per sample.
    const Eigen::VectorXcd amplitude = c.amplitude * std::polar(1.0, c.phase) * table.at(c.omega, c.heading_deg);
    const std::complex<double> rotation = std::polar(1.0, c.omega * step);
    std::complex<double> phasor = 1.0;
    for (Eigen::Index k = 0; k < count; ++k, phasor *= rotation) series.values.col(k) += (amplitude * phasor).real();
  }
  if (ramp > 0.0)
    for (Eigen::Index k = 0; k < count; ++k) {
      const double t = static_cast<double>(k) * step;
      if (t < ramp) series.values.col(k) *= 0.5 * (1.0 - std::cos(std::numbers::pi * t / ramp));
    }
  return series;
}

Eigen::VectorXd components_elevation(const std::vector<WaveComponent>& components, double step, Eigen::Index count) {
  Eigen::VectorXd eta = Eigen::VectorXd::Zero(count);
  for (const auto& c : components)
    for (Eigen::Index k = 0; k < count; ++k) eta[k] += c.amplitude * std::cos(c.omega * static_cast<double>(k) * step + c.phase);
  return eta;
}

std::string to_string(SpectrumKind kind) { return kind == SpectrumKind::Jonswap ? "jonswap" : "pierson_moskowitz"; }

SpectrumKind spectrum_kind_from_string(const std::string& text) {
  if (text == "jonswap") return SpectrumKind::Jonswap;
  if (text == "pierson_moskowitz") return SpectrumKind::PiersonMoskowitz;
  throw InputError("", 0, "waves.spectrum", "'" + text + "' is not one of: jonswap, pierson_moskowitz");
}

void SpectrumOptions::validate() const {
  require_option(significant_height > 0.0, "waves.significant_height", significant_height, "must be > 0 m");
  require_option(peak_period > 0.0, "waves.peak_period", peak_period, "must be > 0 s");
  require_option(gamma >= 1.0 && gamma <= 10.0, "waves.gamma", gamma, "must lie in [1, 10]");
  require_option(omega_min >= 0.0, "waves.omega_min", omega_min, "must be >= 0 rad/s");
  require_option(omega_max == 0.0 || omega_max > omega_min, "waves.omega_max", omega_max, "must exceed omega_min");
  require_option(component_count >= 1, "waves.component_count", component_count, "must be >= 1");
}

double spectral_density(const SpectrumOptions& o, double omega) {
  if (omega <= 0.0) return 0.0;
  const double wp = 2.0 * std::numbers::pi / o.peak_period;
  const double ratio = wp / omega;
  // DNV-RP-C205 eq. 3.5.3: S_PM = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (w/wp)^-4).
  const double pm = 5.0 / 16.0 * o.significant_height * o.significant_height * std::pow(wp, 4) * std::pow(omega, -5) *
                    std::exp(-1.25 * std::pow(ratio, 4));
  if (o.kind == SpectrumKind::PiersonMoskowitz) return pm;
  // DNV-RP-C205 eqs. 3.5.5-3.5.6: S_J = (1 - 0.287 ln gamma) S_PM gamma^exp(-(w - wp)^2 / (2 sigma^2 wp^2)).
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double peak = std::exp(-0.5 * std::pow((omega - wp) / (sigma * wp), 2));
  return (1.0 - 0.287 * std::log(o.gamma)) * pm * std::pow(o.gamma, peak);
}

std::vector<WaveComponent> spectrum_components(const SpectrumOptions& o) {
  o.validate();
  const double wp = 2.0 * std::numbers::pi / o.peak_period;
  const double w0 = o.omega_min > 0.0 ? o.omega_min : 0.5 * wp;
  const double w1 = o.omega_max > 0.0 ? o.omega_max : 4.0 * wp;
  const double dw = (w1 - w0) / o.component_count;
  std::mt19937_64 random(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<WaveComponent> components;
  components.reserve(static_cast<std::size_t>(o.component_count));
  for (int k = 0; k < o.component_count; ++k) {
    const double w = w0 + (k + unit(random)) * dw;
    const double phase = 2.0 * std::numbers::pi * unit(random);
    components.push_back({std::sqrt(2.0 * spectral_density(o, w) * dw), w, o.heading_deg, phase});
  }
  return components;
}

ForceSeries record_excitation(const WaveRecord& record, const ExcitationTable& table, std::vector<std::string>& warnings) {
  const auto n = static_cast<Eigen::Index>(record.elevation.size());
  if (n < 2 || !(record.step > 0.0))
    throw InputError("", 0, "waves.record", "a wave record needs at least 2 samples and a step > 0 s");
  Eigen::Index padded = 1;
  while (padded < 2 * n) padded *= 2;
  const Eigen::Index bins = padded / 2 + 1;
  std::vector<double> signal(static_cast<std::size_t>(padded), 0.0);
  double mean = 0.0;
  if (record.remove_mean) {
    for (double e : record.elevation) mean += e;
    mean /= static_cast<double>(n);
  }
  for (Eigen::Index k = 0; k < n; ++k) signal[static_cast<std::size_t>(k)] = record.elevation[static_cast<std::size_t>(k)] - mean;

  using Spectrum = std::unique_ptr<fftw_complex[], decltype(&fftw_free)>;
  Spectrum spectrum(fftw_alloc_complex(static_cast<std::size_t>(bins)), &fftw_free);
  Spectrum product(fftw_alloc_complex(static_cast<std::size_t>(bins)), &fftw_free);
  std::vector<double> output(static_cast<std::size_t>(padded));
  const fftw_plan forward = fftw_plan_dft_r2c_1d(static_cast<int>(padded), signal.data(), spectrum.get(), FFTW_ESTIMATE);
  fftw_execute(forward);
  fftw_destroy_plan(forward);

  // Gauge-to-origin shift and the excitation per bin (Y_k is the coefficient of e^{+i w_k t}).
  const double beta = record.heading_deg * std::numbers::pi / 180.0;
  const double distance = record.gauge_x * std::cos(beta) + record.gauge_y * std::sin(beta);
  std::vector<Eigen::VectorXcd> transfer(static_cast<std::size_t>(bins), Eigen::VectorXcd::Zero(table.modes()));
  transfer[0] = table.at(0.0, record.heading_deg);
  double energy = 0.0, energy_above = 0.0;
  for (Eigen::Index k = 1; k < bins; ++k) {
    const double w = 2.0 * std::numbers::pi * static_cast<double>(k) / (static_cast<double>(padded) * record.step);
    const std::complex<double> y(spectrum[k][0], spectrum[k][1]);
    energy += std::norm(y);
    if (w > table.omega_max()) {
      energy_above += std::norm(y);
      continue;
    }
    const double wavenumber = core::wave_number(w, table.depth(), table.g());
    transfer[static_cast<std::size_t>(k)] = table.at(w, record.heading_deg) * std::polar(1.0, wavenumber * distance);
  }
  if (energy > 0.0 && energy_above > kHighFrequencyEnergy * energy) {
    std::ostringstream w;
    w << 100.0 * energy_above / energy << "% of the wave record's variance lies above the table's last frequency "
      << table.omega_max() << " rad/s, where the excitation is taken as zero";
    warnings.push_back(w.str());
  }

  ForceSeries series;
  series.step = record.step;
  series.values.resize(table.modes(), n);
  const fftw_plan inverse = fftw_plan_dft_c2r_1d(static_cast<int>(padded), product.get(), output.data(), FFTW_ESTIMATE);
  for (Eigen::Index mode = 0; mode < table.modes(); ++mode) {
    for (Eigen::Index k = 0; k < bins; ++k) {
      const std::complex<double> f = std::complex<double>(spectrum[k][0], spectrum[k][1]) * transfer[static_cast<std::size_t>(k)][mode];
      product[k][0] = f.real();
      product[k][1] = (k == bins - 1) ? 0.0 : f.imag();  // the Nyquist bin of a real signal is real
    }
    fftw_execute(inverse);  // c2r overwrites its input, which is rebuilt for every mode
    for (Eigen::Index k = 0; k < n; ++k) series.values(mode, k) = output[static_cast<std::size_t>(k)] / static_cast<double>(padded);
  }
  fftw_destroy_plan(inverse);
  return series;
}

}  // namespace hydrobem::timedomain
