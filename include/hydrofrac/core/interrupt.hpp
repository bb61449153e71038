// SIGINT / SIGTERM during a run: the first one is noted and the time loop stops at the end of its
// step (writing a checkpoint and valid output); a second one ends the process at once. The C signal
// API offers no context pointer, so the flag is the one piece of process-wide state (interrupt.cpp).
#pragma once
#include <signal.h>

namespace hydrofrac {

class StopSignals {
 public:
  StopSignals();   // installs the handlers
  ~StopSignals();  // restores the ones before
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  int received() const;  // the signal number, or 0

 private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

}  // namespace hydrofrac
