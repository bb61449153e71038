// A progress line for long runs: simulated time, %, steps/s, ETA.
#pragma once
#include <petscsys.h>

#include <chrono>

namespace hydrofrac {

class Progress {
 public:
  // interval_s: wall seconds between reports. On a terminal the line is redrawn in place.
  Progress(MPI_Comm comm, double time_end, double interval_s);
  void update(double sim_time, long step);
  void finish(double sim_time, long step);

 private:
  void print(double sim_time, long step, bool final_line);
  MPI_Comm comm_;
  double time_end_, interval_s_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_;
  bool printed_ = false;
};

double seconds_since(std::chrono::steady_clock::time_point start);

}  // namespace hydrofrac
