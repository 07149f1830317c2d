#pragma once
// `hydrobem rao-from-records EXPERIMENT/`: per measured mode, the seed's 10-peak RAOs of every run
// and the cross-spectral H1 pooled over all runs (experiments/records_rao.hpp), set beside the
// model's computed RAOs over a heading range (the seed's Figures 12-13).
//
// Outputs (atomically, into one folder), rotations in deg/m:
//   rao_peaks_<mode>.csv   run, omega, f, wave amplitude, |RAO|, phase, Re, Im
//   rao_h1_<mode>.csv      omega, |H1|, phase, coherence, CI of |H1|, phase error, then the
//                          computed |RAO| at each heading of the range
//   rao_<mode>.svg         |RAO| against omega: H1 with its interval, the peaks, the computed lines
//   spectrum_<channel>.csv run, f, amplitude: the amplitude spectra of the gauge and of each mode
//   spectrum_<channel>.svg one panel per frequency band, one curve per run (the seed's Figures 9-11)
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment_folder.hpp"
#include "experiments/records_rao.hpp"

namespace hydrobem::experiments {

struct RecordsRaoWorkflowOptions {
  std::optional<std::string> gauge;      // default: each run's first gauge with a position
  std::optional<double> heading_deg;     // default: each run's heading_deg
  std::vector<Mode> modes;               // default: every rotational mode the runs measured, then heave
  PeakRaoOptions peaks;
  WelchOptions welch;
  double heading_range_deg = 10.0;       // computed RAOs at heading -range .. +range
  double heading_step_deg = 5.0;
  RadiationModel radiation = RadiationModel::Table;  // for the computed RAOs
  void validate() const;
};

struct ModeRaoEstimate {
  Mode mode = Mode::Roll;
  std::vector<std::pair<std::string, std::vector<PeakRao>>> peaks;  // per run (file stem)
  CrossSpectralRao h1;
  std::vector<double> headings_deg;                // of the computed RAOs
  std::vector<std::vector<std::complex<double>>> computed;  // per heading, at h1.omega
};

struct RecordsRaoOutcome {
  std::vector<ModeRaoEstimate> modes;
  double nominal_heading_deg = 0.0;
};

// Throws InputError when there are no runs, a run lacks a gauge, heading or the mode.
RecordsRaoOutcome estimate_raos_from_records(const ShipModel& ship, const Experiment& experiment,
                                             const RecordsRaoWorkflowOptions& options = {});

std::vector<std::filesystem::path> write_records_raos(const RecordsRaoOutcome& outcome, const std::filesystem::path& folder);

// The seed's Figures 9-11: the amplitude spectrum of every run's gauge record and motions, from
// the DFT of the whole record with its mean removed and no window (the seed's estimator, (a) of
// experiments/records_rao.hpp): the amplitude of the harmonic on bin k, a_k = 2 |Y_k| / N
// (amplitude_spectrum of experiments/spectral.hpp; |Y_k| / N at Nyquist), at f_k = k / (N dt)
// (Hz), k >= 1, for the bins inside the bands [f_min, f_max]. In memory SI (m, rad); the files
// write rotations in deg.
struct SpectrumBand {
  double f_min_hz = 0.0;
  double f_max_hz = 0.0;
};
// The seed's figures: 0-1.5 Hz (the tanker's roll and pitch resonances near 0.75 Hz) and
// 1.5-5 Hz (the wake's transverse waves from g / (2 pi U) = 1.95 Hz and its divergent waves).
inline const std::vector<SpectrumBand> kSeedSpectrumBands{{0.0, 1.5}, {1.5, 5.0}};

// The bands between consecutive edges (Hz) of a user's list: 0, 1.5, 5 -> [0, 1.5], [1.5, 5].
// Throws InputError naming `field` (e.g. a command's "--band-edges") and the offending value
// unless there are at least two edges, each finite and >= 0, strictly ascending.
std::vector<SpectrumBand> bands_from_edges(const std::vector<double>& edges_hz, const std::string& field);

struct AmplitudeSpectraOptions {
  std::optional<std::string> gauge;   // default: each run's first gauge with a position
  std::vector<Mode> modes;            // default: as RecordsRaoWorkflowOptions::modes
  std::vector<SpectrumBand> bands = kSeedSpectrumBands;
  void validate() const;              // InputError naming the field, its value and the rule
};

struct RunSpectrum {
  std::string run;                    // file stem (T01 ...)
  std::vector<double> frequency_hz;   // the bins inside any band, ascending
  std::vector<double> amplitude;      // m or rad
};

struct ChannelSpectra {
  std::string channel;                // the gauge's name, or the mode's ("roll")
  std::optional<Mode> mode;           // absent for the gauge
  std::vector<RunSpectrum> runs;
};

// The gauge first, then the modes. Throws InputError when there are no runs or a run lacks the
// gauge or a mode.
std::vector<ChannelSpectra> amplitude_spectra(const Experiment& experiment, const AmplitudeSpectraOptions& options = {});

// spectrum_<channel>.csv and .svg per channel; returns the files written.
std::vector<std::filesystem::path> write_amplitude_spectra(const std::vector<ChannelSpectra>& spectra,
                                                           const std::vector<SpectrumBand>& bands,
                                                           const std::filesystem::path& folder);

}  // namespace hydrobem::experiments
