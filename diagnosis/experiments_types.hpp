#pragma once
// The measured-data layer the diagnosis builds on (experiments/: the experiment folder, its
// records, the ship model, replay, misfit, spectra, least squares), named in hydrobem::diagnosis.
// The diagnosis uses experiments/; nothing in experiments/ uses the diagnosis.
#include "experiments/experiment_folder.hpp"
#include "experiments/least_squares.hpp"
#include "experiments/misfit.hpp"
#include "experiments/replay.hpp"
#include "experiments/ship_model.hpp"
#include "experiments/spectral.hpp"

namespace hydrobem::diagnosis {

using experiments::ComplexVector;
using experiments::Experiment;
using experiments::FrequencyBand;
using experiments::FrequencyDomainReplayOptions;
using experiments::Gauge;
using experiments::GaugeRecord;
using experiments::HydrodynamicModel;
using experiments::HydrodynamicOptions;
using experiments::LeastSquaresFit;
using experiments::MassProperties;
using experiments::Matrix6cd;
using experiments::Matrix6d;
using experiments::Misfit;
using experiments::MisfitOptions;
using experiments::Mode;
using experiments::NonlinearFitOptions;
using experiments::PassingShip;
using experiments::RadiationModel;
using experiments::Record;
using experiments::ReplayResult;
using experiments::ResidualFunction;
using experiments::Run;
using experiments::ShipDescription;
using experiments::ShipModel;
using experiments::Vector6cd;
using experiments::Vector6d;

using experiments::amplitude_spectrum;
using experiments::bin_frequency;
using experiments::compare_motion;
using experiments::elevation_at_origin;
using experiments::fit_nonlinear_least_squares;
using experiments::index;
using experiments::inverse_real_fft;
using experiments::load_experiment;
using experiments::mode_at;
using experiments::padded_length;
using experiments::prepare_hydrodynamics;
using experiments::real_fft;
using experiments::remove_linear_trend;
using experiments::replay_frequency_domain;
using experiments::rigid_body_mass;
using experiments::ship_model_from_experiment;
using experiments::to_string;

}  // namespace hydrobem::diagnosis
