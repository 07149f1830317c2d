#pragma once
// Names of the stepper's modes in messages and outputs. One body's six are surge, sway, heave,
// roll, pitch, yaw; with several bodies mode 6 (b - 1) + j is body b's mode j, WAMIT's numbering
// (WAMIT manual v7.4, sec. 8.1: NBODY > 1), "mode 9 (body 2 heave)".
#include <string>

namespace hydrobem::timedomain {

// One body's mode j = 0..5: "surge" .. "yaw".
const char* rigid_mode_name(int j);

// Mode `mode` (0-based) of a table of `modes` modes: rigid_mode_name for one body (modes = 6),
// "mode 9 (body 2 heave)" for several.
std::string mode_name(int mode, int modes);

}  // namespace hydrobem::timedomain
