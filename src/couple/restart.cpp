// Checkpoints of a run, restarts from them, and the stop a signal asks for.
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/couple/simulation.hpp"
#include "hydrofrac/io/checkpoint.hpp"

namespace hydrofrac {

namespace {
// Stores `value`, or loads the stored one and refuses a checkpoint whose value differs.
template <class T>
void same_as_stored(StateArchive& a, const std::string& name, const T& value, const std::string& file,
                    const std::string& what) {
  T stored = value;
  a.item(name, stored);
  if (a.loading() && !(stored == value))
    throw InputError("option -restart = " + file + ": the checkpoint is from another " + what);
}
}  // namespace

void Simulation::archive_identity(StateArchive& a) {
  int ranks = 1;
  MPI_Comm_size(comm_, &ranks);
  std::string effects, shown;
  for (const auto& [effect, option] : effects_.listing()) effects += effect + "\n", shown += (shown.empty() ? "" : ", ") + effect;
  const std::string& file = run_.restart;
  same_as_stored(a, "identity.scene", std::filesystem::path(scene_).filename().string(), file,
                 "scene (this run: " + (scene_.empty() ? std::string("options only") : scene_) + ")");
  same_as_stored(a, "identity.effects", effects, file, "set of effects (this run: " + shown + ")");
  same_as_stored(a, "identity.ranks", static_cast<long>(ranks), file,
                 "number of MPI ranks: restart with the ranks it was written with");
  const std::string mesh = "mesh (this run: " + mesh_.source + ", " + std::to_string(mesh_.vertex_count()) + " vertices)";
  same_as_stored(a, "identity.vertex_x", mesh_.vertex_x, file, mesh);
  same_as_stored(a, "identity.vertex_y", mesh_.vertex_y, file, mesh);
  same_as_stored(a, "identity.triangles", mesh_.triangle_vertices, file, mesh);
}

void Simulation::archive_state(StateArchive& a) {
  double marks[5] = {next_frame_, next_row_, next_checkpoint_, peak_pressure_, peak_time_};
  a.item("run.marks", marks, 5);
  next_frame_ = marks[0], next_row_ = marks[1], next_checkpoint_ = marks[2];
  peak_pressure_ = marks[3], peak_time_ = marks[4];
  a.item("run.has_peak", has_peak_);
  double time = coupling_ ? coupling_->time() : solver_ ? solver_->time() : flow_->time();
  a.item("run.time", time);
  restart_time_ = time;
  a.item("run.series", restart_series_);
  if (solver_) solver_->archive(a);
  if (flow_) flow_->archive(a);
  if (coupling_) coupling_->archive(a);
  if (cavity_) cavity_->archive(a);
}

void Simulation::write_checkpoint() {
  const auto start = std::chrono::steady_clock::now();
  LogStageScope stage(log_stages().output);
  LogEventScope scope(log_events().io_checkpoint);
  if (rank_ == 0) {
    std::ifstream in(run_.output_dir + "/series.csv");  // flushed row by row
    std::ostringstream text;
    text << in.rdbuf();
    restart_series_ = text.str();
    CheckpointWriter writer(run_.checkpoint_file);
    archive_identity(writer);
    archive_state(writer);
    fields_->archive(writer);
    writer.commit();
  } else {
    DiscardArchive discard;
    archive_state(discard);
  }
  restart_series_.clear();
  wall_output_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void Simulation::after_step(double time, const StopSignals& signals) {
  if (run_.checkpoint_interval > 0 && time >= next_checkpoint_ * (1 - 1e-12)) {
    // The next mark first: the checkpoint carries it to the restarted run.
    next_checkpoint_ += run_.checkpoint_interval * std::floor((time - next_checkpoint_) / run_.checkpoint_interval + 1);
    write_checkpoint();
  }
  int signal = signals.received(), ranks = 1;
  MPI_Comm_size(comm_, &ranks);
  if (ranks > 1) MPI_Allreduce(MPI_IN_PLACE, &signal, 1, MPI_INT, MPI_MAX, comm_);  // every rank stops at once
  if (signal == 0) return;
  write_checkpoint();
  write_last_frame();
  const std::string message = std::string("stopped by ") + (signal == SIGINT ? "SIGINT" : "SIGTERM") + " at t = " +
                              format_number(time) + " s; checkpoint written to " + run_.checkpoint_file +
                              "; continue with -restart " + run_.checkpoint_file;
  write_summary("interrupted", message);
  throw Interrupted(message, signal);
}

void Simulation::finish_checkpoint(bool stopped_early) {
  if (stopped_early || run_.checkpoint_interval > 0) write_checkpoint();
}

void Simulation::write_last_frame() {
  if (solver_) write_frame();
  else write_flow_frame();
}

}  // namespace hydrofrac
