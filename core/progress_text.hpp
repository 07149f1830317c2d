#pragma once
// The one-line progress report of a long computation, as every front end shows it (apps/output.hpp
// on a terminal, python/'s solve): "frequency 3 of 12, elapsed 4.2 s, remaining 12.6 s". Only
// the text: showing it is the front end's business (libraries never print).
#include <cstddef>
#include <string>

namespace hydrobem {

// `done` of `total` steps after `elapsed_s` seconds; the remaining time is extrapolated from the
// mean time per step so far (0 before the first step is done). `resumed` of the `done` steps were
// not solved now but taken from an interrupted run's checkpoint (run/sweep_checkpoint.hpp): they
// are named, "frequency 14 of 35 (10 resumed)", and the mean is of the others.
std::string progress_text(const std::string& label, std::size_t done, std::size_t total,
                          double elapsed_s, std::size_t resumed = 0);

}  // namespace hydrobem
