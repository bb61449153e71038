#include "hydrofrac/core/interrupt.hpp"

#include <csignal>

namespace hydrofrac {

namespace {
volatile std::sig_atomic_t stop_signal = 0;  // the only process-wide state: see interrupt.hpp

void note_signal(int signal) {
  if (stop_signal != 0) {  // the second one: stop now
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  stop_signal = signal;
}
}  // namespace

StopSignals::StopSignals() {
  stop_signal = 0;
  struct sigaction action {};
  action.sa_handler = note_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

int StopSignals::received() const { return stop_signal; }

}  // namespace hydrofrac
