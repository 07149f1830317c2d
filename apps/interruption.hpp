#pragma once
// SIGINT and SIGTERM during a long command: while an Interruption lives, the first of them
// requests its Cancellation (core/cancellation.hpp) instead of killing the program, so the
// libraries stop between steps and nothing half-done is written; a second signal of the same
// kind kills at once (the handler is reset by the first), which leaves the earlier files intact
// too, every file being written atomically. The exit status of an interrupted command is
// 128 + the signal number, as shells report a program the signal killed: 130 for SIGINT,
// 143 for SIGTERM.
#include "core/cancellation.hpp"

namespace hydrobem::app {

class Interruption {
 public:
  Interruption();   // installs the handlers (one Interruption at a time)
  ~Interruption();  // restores the previous ones
  Interruption(const Interruption&) = delete;
  Interruption& operator=(const Interruption&) = delete;

  const Cancellation& cancellation() const;
  int signal() const;  // the signal received, 0 if none
  const char* signal_name() const;  // "SIGINT", "SIGTERM" or ""
  int exit_code() const { return 128 + signal(); }
};

}  // namespace hydrobem::app
