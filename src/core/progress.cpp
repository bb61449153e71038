#include "hydrofrac/core/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace hydrofrac {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Progress::Progress(MPI_Comm comm, double time_end, double interval_s)
    : comm_(comm), time_end_(time_end), interval_s_(interval_s), terminal_(isatty(STDOUT_FILENO)) {
  start_ = last_ = std::chrono::steady_clock::now();
}

void Progress::update(double sim_time, long step) {
  if (interval_s_ <= 0.0 || seconds_since(last_) < interval_s_) return;
  last_ = std::chrono::steady_clock::now();
  print(sim_time, step, false);
}

void Progress::finish(double sim_time, long step) {
  if (printed_) print(sim_time, step, true);
}

void Progress::print(double sim_time, long step, bool final_line) {
  double wall = seconds_since(start_);
  double fraction = time_end_ > 0 ? sim_time / time_end_ : 0.0;
  double rate = wall > 0 ? step / wall : 0.0;
  double eta = fraction > 0 ? wall * (1.0 - fraction) / fraction : 0.0;
  char line[200];
  std::snprintf(line, sizeof line, "t = %.4e s  %5.1f %%  step %ld  %.0f steps/s  ETA %.0f s", sim_time,
                100.0 * fraction, step, rate, eta);
  if (terminal_)
    PetscPrintf(comm_, "\r%s   %s", line, final_line ? "\n" : "");
  else
    PetscPrintf(comm_, "progress: %s\n", line);
  printed_ = true;
}

}  // namespace hydrofrac
