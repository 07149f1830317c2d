#include "apps/interruption.hpp"

#include <signal.h>

#include <csignal>

namespace hydrobem::app {
namespace {

Cancellation g_cancellation;
volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_previous_int, g_previous_term;

// Only async-signal-safe work: two lock-free stores.
void on_signal(int number) {
  g_signal = number;
  g_cancellation.request();
}

}  // namespace

Interruption::Interruption() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // a second signal takes the default action: it kills
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

Interruption::~Interruption() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

const Cancellation& Interruption::cancellation() const { return g_cancellation; }

int Interruption::signal() const { return g_signal; }

const char* Interruption::signal_name() const {
  switch (g_signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "";
  }
}

}  // namespace hydrobem::app
