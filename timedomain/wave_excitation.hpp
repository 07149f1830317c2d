#pragma once
// First-order wave excitation in the time domain from the table's X(w, beta) (N/m, N m/m per
// unit wave amplitude, e^{iwt} convention, phase relative to the incident elevation at the body
// origin; rao/hydro_database.hpp). Every mode of the table: with several bodies, each body's
// X is already phased to the global origin (WAMIT's convention), so one wave drives them all.
//
// Incident wave of one component (DESIGN.md): eta(x, y, t) = Re{a e^{i phi} e^{i(wt - k(x cos beta
// + y sin beta))}}, so its elevation at the origin is a cos(wt + phi) and its force is
// Re{a e^{i phi} X(w, beta) e^{iwt}}.
//
// X between table frequencies and headings is linear in (Re, Im). Below the first frequency X is
// held at its first value; above the last it is zero (reported when the wave has energy there).
// Headings outside the table's range are an error (no symmetry is assumed).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rao/hydro_database.hpp"
#include "timedomain/force_series.hpp"

namespace hydrobem::timedomain {

using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;

class ExcitationTable {
 public:
  // Throws InputError naming `source` when the table has no excitation.
  ExcitationTable(const rao::HydroDatabase& table, std::string source);
  Eigen::VectorXcd at(double omega, double heading_deg) const;  // one entry per mode of the table
  Eigen::Index modes() const { return modes_; }
  double omega_max() const { return omega_.back(); }
  double omega_min() const { return omega_.front(); }
  double g() const { return g_; }
  double depth() const { return depth_; }

 private:
  std::string source_;
  std::vector<double> omega_;
  std::vector<double> heading_deg_;
  std::vector<Eigen::MatrixXcd> excitation_;  // modes x headings per frequency
  Eigen::Index modes_ = 0;
  double g_ = 9.80665;
  double depth_ = 0.0;
};

struct WaveComponent {
  double amplitude = 0.0;    // m
  double omega = 0.0;        // rad/s
  double heading_deg = 0.0;  // direction of propagation, CCW from +x
  double phase = 0.0;        // rad: elevation at the origin a cos(wt + phase)
};

// Force on the grid start + k step, k = 0..count-1, summed over components. A cosine ramp
// 0.5 (1 - cos(pi t / ramp)) over the first `ramp` seconds starts the wave smoothly (0 = none).
ForceSeries components_excitation(const std::vector<WaveComponent>& components, const ExcitationTable& table,
                                  double step, Eigen::Index count, double ramp);

// Wave elevation at the origin of the same components (m), same grid.
Eigen::VectorXd components_elevation(const std::vector<WaveComponent>& components, double step, Eigen::Index count);

enum class SpectrumKind { Jonswap, PiersonMoskowitz };
std::string to_string(SpectrumKind kind);
SpectrumKind spectrum_kind_from_string(const std::string& text);  // throws InputError

struct SpectrumOptions {
  SpectrumKind kind = SpectrumKind::Jonswap;
  double significant_height = 1.0;  // Hs (m)
  double peak_period = 10.0;        // Tp (s)
  double gamma = 3.3;               // JONSWAP peak enhancement (1 = Pierson-Moskowitz)
  double heading_deg = 0.0;
  double omega_min = 0.0;           // rad/s; 0 = 0.5 wp
  double omega_max = 0.0;           // rad/s; 0 = 4 wp
  int component_count = 200;
  std::uint64_t seed = 1;           // random phases (std::mt19937_64) and frequency jitter
  void validate() const;
};

// One-sided spectral density S(w) (m^2 s/rad). Pierson-Moskowitz in Hs, Tp form and JONSWAP with
// the normalising factor 1 - 0.287 ln(gamma) (DNV-RP-C205 (2010) eqs. 3.5.1-3.5.5; sigma = 0.07
// for w <= wp, 0.09 above).
double spectral_density(const SpectrumOptions& options, double omega);

// Components a_k = sqrt(2 S(w_k) dw) at w_k in equal bins between omega_min and omega_max, each
// w_k jittered uniformly inside its bin and given a uniform random phase (so the record does
// not repeat with period 2 pi / dw).
std::vector<WaveComponent> spectrum_components(const SpectrumOptions& options);

// A long-crested wave measured at a gauge (x, y) (m), travelling at heading beta.
struct WaveRecord {
  double step = 0.0;                // s
  std::vector<double> elevation;    // m, at t = k * step
  double gauge_x = 0.0, gauge_y = 0.0;
  double heading_deg = 0.0;
  bool remove_mean = true;          // a gauge's offset is not a wave: subtract the record's mean
};

// Force on the body from a record at a gauge. Each frequency of the record's discrete Fourier
// transform is moved from the gauge to the origin by e^{+i k(w) (x_g cos beta + y_g sin beta)},
// with k from the dispersion relation of the table's depth, and multiplied by X(w, beta) (the
// mean, when kept, by X at the first frequency). The record is zero-padded to at least twice its length (FFTW), so the
// non-causal kernel (the response can lead the gauge) does not wrap around. Warnings (energy
// above the table's last frequency) are appended to `warnings`.
ForceSeries record_excitation(const WaveRecord& record, const ExcitationTable& table,
                              std::vector<std::string>& warnings);

}  // namespace hydrobem::timedomain
