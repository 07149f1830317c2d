#pragma once
// One simulation from a parsed simulation file, of one body or of several ([[bodies]]: the
// tables' 6 x NBODY modes, the memory coupled over all of them, held bodies left out of the
// system; cummins_stepper.hpp): read the tables, build the radiation memory and
// its state-space model, choose between it and the direct convolution of K(t)
// (radiation_model_choice.hpp), assemble the body (M, A_inf, C), build the excitation (first order,
// plus the second-order drift on the same grid when [drift] is given, plus the [external_force]
// series), step, and keep every warning (as data, in the order they arose) for the caller to show.
#include <filesystem>
#include <string>
#include <vector>

#include "timedomain/cummins_stepper.hpp"
#include "timedomain/radiation_model_choice.hpp"
#include "timedomain/radiation_state_space.hpp"
#include "timedomain/retardation.hpp"
#include "timedomain/simulation_file.hpp"

namespace hydrobem::timedomain {

struct SimulationRun {
  BodyModel body;
  RetardationFunctions memory;
  RadiationStateSpace fit;  // the passive state-space fit (empty when radiation.model = "convolution")
  RadiationChoice radiation;  // which model the body uses (body.radiation or body.convolution) and why
  SimulationResult result;  // on every mode of the tables (6 x NBODY; a held body's 0)
  SystemForces forces;      // the bodies' external forces and connections on the modes that move
  ForceSeries drift;  // the second-order drift force applied (N; N m), empty without [drift]
  std::vector<std::string> warnings;
};

// Everything before the first step (tables, memory, fit, excitation, stability check) is
// validated first; errors name the file and the key. Throws InputError or NumericalError.
SimulationRun run_simulation(const SimulationFile& simulation);

// CSV: t, x1..xn (m, rad), v1..vn (m/s, rad/s), n = 6 x NBODY in WAMIT's numbering, then the line
// and fender forces (N) and the connections' absorbed powers (W).
// Written atomically (core/atomic_file.hpp).
void write_time_series_csv(const std::filesystem::path& path, const SimulationResult& result);

}  // namespace hydrobem::timedomain
