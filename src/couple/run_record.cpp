// What a run leaves behind besides its frames and rows: checkpoints (and restarts from them), the
// stop a signal asks for, summary.json and the plots.
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/couple/driver.hpp"
#include "hydrofrac/io/checkpoint.hpp"
#include "hydrofrac/io/scripts.hpp"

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

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

void Driver::archive_identity(StateArchive& a) {
  int ranks = 1;
  MPI_Comm_size(comm_, &ranks);
  std::string effects, shown;
  for (const EffectLine& effect : effects_.listing())
    effects += effect.text() + "\n", shown += (shown.empty() ? "" : ", ") + effect.text();
  const std::string& file = run_.restart;
  same_as_stored(a, "identity.scene", std::filesystem::path(scene_).filename().string(), file,
                 "scene (this run: " + (scene_.empty() ? std::string("options only") : scene_) + ")");
  same_as_stored(a, "identity.effects", effects, file, "set of effects (this run: " + shown + ")");
  // Stored for the record: every physics' checkpoint is in a layout of its own that no split of the ranks
  // changes (the FDEM's the whole mesh's, the flow's per unknown by vertex), so it restarts on any ranks.
  long stored_ranks = ranks;
  a.item("identity.ranks", stored_ranks);
  const std::string mesh = "mesh (this run: " + mesh_.source + ", " + std::to_string(mesh_.vertex_count()) + " vertices)";
  same_as_stored(a, "identity.vertex_x", mesh_.vertex_x, file, mesh);
  same_as_stored(a, "identity.vertex_y", mesh_.vertex_y, file, mesh);
  same_as_stored(a, "identity.triangles", mesh_.triangle_vertices, file, mesh);
}

void Driver::archive_state(StateArchive& a) {
  double marks[5] = {next_frame_, next_row_, next_checkpoint_, peak_.pressure, peak_.time};
  a.item("run.marks", marks, 5);
  next_frame_ = marks[0], next_row_ = marks[1], next_checkpoint_ = marks[2];
  peak_.pressure = marks[3], peak_.time = marks[4];
  a.item("run.has_peak", peak_.seen);
  double time = clock_->time();
  a.item("run.time", time);
  restart_time_ = time;
  a.item("run.series", restart_series_);
  for (auto& physics : physics_) physics->archive(a);
}

void Driver::write_checkpoint() {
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
  wall_.output += seconds_since(start);
}

void Driver::after_step(double time, const StopSignals& signals) {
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
  write_frame();
  const std::string message = std::string("stopped by ") + (signal == SIGINT ? "SIGINT" : "SIGTERM") + " at t = " +
                              format_number(time) + " s; checkpoint written to " + run_.checkpoint_file +
                              "; continue with -restart " + run_.checkpoint_file;
  write_summary("interrupted", message);
  throw Interrupted(message, signal);
}

void Driver::finish_checkpoint(bool stopped_early) {
  if (stopped_early || run_.checkpoint_interval > 0) write_checkpoint();
}

void Driver::write_summary(const std::string& status, const std::string& message) {
  if (rank_ != 0) return;
  LogStageScope stage(log_stages().output);
  LogEventScope scope(log_events().io_summary);
  char* all = nullptr;
  PetscOptionsGetAll(nullptr, &all);
  std::string options = all ? all : "";
  PetscFree(all);
  JsonObject summary, mesh, effects, physics, wall;
  mesh.add("source", mesh_.source).add("vertices", static_cast<long>(mesh_.vertex_count()))
      .add("triangles", static_cast<long>(mesh_.triangle_count()))
      .add("min_edge_length_m", mesh_.min_edge_length()).add("mean_edge_length_m", mesh_.mean_edge_length());
  for (const auto& p : physics_) p->summary(physics, mesh);
  for (const EffectLine& effect : effects_.listing()) effects.add(effect.name, effect.value.empty() ? "on" : effect.value);
  std::string split;
  wall.add("mesh_s", wall_.mesh).add("setup_s", wall_.setup);
  if (clock_) clock_->wall_split(wall_.steps, wall, split);
  wall.add("output_s", wall_.output).add("steps_s", wall_.steps)
      .add("total_s", wall_.mesh + wall_.setup + wall_.steps + wall_.output);
  summary.add("status", status);
  if (!message.empty()) summary.add("message", message);
  summary.add("hydrofrac_version", std::string(HYDROFRAC_VERSION)).add("scene", scene_).add("options", options)
      .add_raw("effects", effects.str(2)).add_raw("mesh", mesh.str(2)).append(physics);
  if (peak_.seen) summary.add("peak_pressure_Pa", peak_.pressure).add("peak_pressure_time_s", peak_.time);
  if (restarted_) summary.add("restarted_from", run_.restart).add("restart_time_s", restart_time_);
  summary.add_raw("wall_time", wall.str(2));
  write_file_atomically(run_.output_dir + "/summary.json", summary.str() + "\n");
}

// Drawn by matplotlib (Debian's python3) from the files the run wrote; a missing plotter is a warning.
void Driver::write_plots() {
  if (!run_.plots || rank_ != 0) return;
  fields_.reset();  // closes fields.h5, which HDF5 locks while it is open
  const std::string script = script_path("plot_run.py");
  if (script.empty()) {
    HF_PETSC(PetscPrintf(comm_, "warning: the plots were not drawn (plot_run.py not found in %s); the results are "
                         "complete\n", script_dirs_text().c_str()));
    return;
  }
  const std::string command = std::string(HYDROFRAC_PYTHON) + " '" + script + "' '" + run_.output_dir + "'";
  std::fflush(stdout);
  if (std::system(command.c_str()) != 0)
    PetscPrintf(comm_, "warning: the plots were not drawn (%s failed); the results are complete\n", command.c_str());
}

}  // namespace hydrofrac
