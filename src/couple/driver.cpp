#include "hydrofrac/couple/driver.hpp"

#include <chrono>
#include <cmath>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/core/progress.hpp"
#include "hydrofrac/couple/registry.hpp"
#include "hydrofrac/io/checkpoint.hpp"

namespace hydrofrac {

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
}  // namespace

Driver::Driver(MPI_Comm comm, const std::string& scene) : comm_(comm), scene_(scene) {}
Driver::~Driver() = default;

void Driver::setup() {
  MPI_Comm_rank(comm_, &rank_);
  auto start = Clock::now();
  {
    LogStageScope stage(log_stages().mesh);
    effects_ = read_effects(comm_);
    run_ = read_run_options(comm_, scene_);
  }
  build_physics();
  start = Clock::now();
  std::unique_ptr<CheckpointReader> restart;
  {
    LogStageScope stage(log_stages().setup);
    if (!run_.restart.empty()) {
      restart = std::make_unique<CheckpointReader>(run_.restart, "restart");
      archive_identity(*restart);
      archive_state(*restart);
      restarted_ = true;
    }
  }
  wall_.setup += seconds(start);
  start = Clock::now();
  {
    LogStageScope stage(log_stages().output);
    SeriesRow columns;  // the names of a row, made as a row is: on every rank (a physics may reduce for it)
    columns.add("time", 0.0), columns.add("step", 0.0);
    for (const auto& physics : physics_) physics->series(*clock_, columns);
    if (rank_ == 0) {
      setup_output(restart.get(), columns.columns());
      if (restart && !fields_->resumed())
        PetscPrintf(comm_, "note: %s/fields.h5 is not the one the checkpoint's run wrote; its frames start at the "
                    "restart (t = %.6g s)\n", run_.output_dir.c_str(), restart_time_);
    }
    output_ready_ = true;
    write_summary("running", "");
  }
  wall_.output += seconds(start);
  print_start();
  if (restarted_) PetscPrintf(comm_, "restart: from %s at t = %.6g s\n", run_.restart.c_str(), restart_time_);
}

// Every registered physics the effects ask for, through the same phases: options, mesh, resolve, build.
void Driver::build_physics() {
  auto start = Clock::now();
  std::vector<std::unique_ptr<PhysicsBuilder>> builders;
  SceneSetup scene{comm_, effects_, run_.time_end, physics_};
  bool topology = false;
  {
    LogStageScope stage(log_stages().mesh);
    const MeshOptions mesh_options = read_mesh_options(comm_);
    for (auto& builder : physics_builders())
      if (builder->wanted(effects_)) builders.push_back(std::move(builder));
    for (auto& builder : builders) builder->read_options(scene), topology = topology || builder->needs_topology();
    if (rank_ == 0) prepare_output_dir(run_.output_dir, "output_dir");
    mesh_ = load_mesh(mesh_options);
    if (topology) topology_ = build_fdem_topology(mesh_);
    scene.mesh = &mesh_, scene.topology = topology ? &topology_ : nullptr;
  }
  wall_.mesh = seconds(start);
  start = Clock::now();
  LogStageScope stage(log_stages().setup);
  for (auto& builder : builders) builder->resolve(scene);
  std::vector<std::string> unused = report_unused_options(comm_);
  if (run_.error_on_unused && !unused.empty())
    throw InputError("option -" + unused.front() + " was given but no module uses it (-error_on_unused_options)");
  for (auto& builder : builders)
    if (std::unique_ptr<Physics> physics = builder->build(scene)) physics_.push_back(std::move(physics));
  for (auto& physics : physics_) physics->ready();
  for (auto& physics : physics_)  // the last one with a clock drives: it joins those built before it
    if (Stepper* stepper = physics->stepper()) clock_ = stepper;
  wall_.setup = seconds(start);
}

void Driver::setup_output(StateArchive* restart, const std::vector<std::string>& columns) {
  OutputMesh out;
  for (const auto& physics : physics_)
    if (physics->output_mesh(out, layout_)) break;
  fields_ = std::make_unique<FieldWriter>(run_.output_dir, out, restart);
  series_ = std::make_unique<SeriesWriter>(run_.output_dir + "/series.csv", columns,
                                           restart ? &restart_series_ : nullptr);
}

bool Driver::finished() const {
  return clock_->reached_end() || (run_.max_steps > 0 && clock_->step_count() >= run_.max_steps);
}

void Driver::run() {
  if (!restarted_) {
    write_frame();
    if (clock_->initial_row()) write_row();
    next_frame_ = run_.fields_interval, next_checkpoint_ = run_.checkpoint_interval;
    next_row_ = clock_->initial_row() ? run_.series_interval : 0.0;
  }
  StopSignals signals;
  Progress progress(comm_, run_.time_end, run_.progress_interval);
  const double output_before = wall_.output;
  const auto start = Clock::now();
  while (!finished()) {
    for (auto& physics : physics_) physics->before_step(clock_->next_dt());
    clock_->step();
    for (auto& physics : physics_) physics->after_step(*clock_);
    if (clock_->row_due(next_row_)) {
      write_row();
      next_row_ = clock_->row_time() + run_.series_interval;
    }
    if (run_.fields_interval > 0 && clock_->time() >= next_frame_ && !clock_->reached_end()) {
      write_frame();
      next_frame_ += run_.fields_interval * std::floor((clock_->time() - next_frame_) / run_.fields_interval + 1);
    }
    progress.update(clock_->time(), clock_->step_count());
    after_step(clock_->time(), signals);
  }
  wall_.steps = seconds(start) - (wall_.output - output_before);
  finish_checkpoint(!clock_->reached_end());
  write_frame();
  progress.finish(clock_->time(), clock_->step_count());
  write_summary("complete", "");
  print_end();
  write_plots();
}

// Every rank builds the frame (a decomposed physics gathers its fields onto rank 0); rank 0 writes.
void Driver::write_frame() {
  const auto start = Clock::now();
  LogStageScope stage(log_stages().output);
  FieldFrame frame;
  frame.time = clock_->frame_time();
  int written = rank_ == 0 && fields_->frame_count() > 0 && fields_->last_time() == frame.time;  // this state
  MPI_Bcast(&written, 1, MPI_INT, 0, comm_);
  if (written) return;
  for (const auto& physics : physics_) physics->frame_fields(layout_, frame);
  if (rank_ == 0) fields_->write(frame);
  wall_.output += seconds(start);
}

// One row of series.csv from every physics, built on every rank (a decomposed physics may reduce for
// it), written by rank 0; the watched pressure's peak follows the rows.
void Driver::write_row() {
  const auto start = Clock::now();
  LogStageScope stage(log_stages().output);
  SeriesRow row;
  row.add("time", clock_->row_time());
  row.add("step", static_cast<double>(clock_->row_step()));
  for (const auto& physics : physics_) physics->series(*clock_, row);
  for (size_t k = 0; k < row.values().size(); ++k)
    if (!std::isfinite(row.values()[k]))
      throw InstabilityError(std::string(clock_->step_name()) + " " + std::to_string(clock_->step_count()) +
                             ": the series value " + row.columns()[k] + " is not finite");
  if (rank_ == 0) series_->row(row.values());
  for (const auto& physics : physics_) {
    double pressure;
    std::string what;
    if (!physics->watched_pressure(pressure, what)) continue;
    if (!peak_.seen || pressure > peak_.pressure) peak_.pressure = pressure, peak_.time = row.values()[0];
    peak_.seen = true, peak_.what = what;
  }
  wall_.output += seconds(start);
}

void Driver::print_start() const {
  PetscPrintf(comm_, "hydrofrac %s: scene %s\n", HYDROFRAC_VERSION, scene_.empty() ? "(options only)" : scene_.c_str());
  PetscPrintf(comm_, "effects:\n");
  for (const EffectLine& effect : effects_.listing())
    PetscPrintf(comm_, "  %-24s (%s)\n", effect.text().c_str(), effect.option.c_str());
  PetscPrintf(comm_, "mesh %s: %d vertices, %d triangles, h in [%.3g, %.3g] m\n", mesh_.source.c_str(),
              mesh_.vertex_count(), mesh_.triangle_count(), mesh_.min_edge_length(), mesh_.mean_edge_length());
  Lines lines;
  for (const auto& physics : physics_) physics->start_lines(*clock_, lines);
  for (const std::string& line : lines) PetscPrintf(comm_, "%s\n", line.c_str());
  PetscPrintf(comm_, "run: %ss to t_end = %.4g s\n", clock_->step_name(), run_.time_end);
}

void Driver::print_end() const {
  JsonObject unused;
  std::string split;
  clock_->wall_split(wall_.steps, unused, split);
  PetscPrintf(comm_, "done: %ld %ss to t = %.4e s; wall time: mesh %.2f s, setup %.2f s, %s, output %.2f s\n",
              clock_->step_count(), clock_->step_name(), clock_->time(), wall_.mesh, wall_.setup, split.c_str(),
              wall_.output);
  Lines lines;
  for (const auto& physics : physics_) physics->end_lines(*clock_, lines);
  for (const std::string& line : lines) PetscPrintf(comm_, "%s\n", line.c_str());
  bool broken = false;
  for (const auto& physics : physics_) broken = broken || physics->rock_broken();
  if (peak_.seen)
    PetscPrintf(comm_, "peak %s pressure: %.4g MPa at t = %.4g s%s\n", peak_.what.c_str(), peak_.pressure / 1e6,
                peak_.time, broken ? " (breakdown)" : "");
  PetscPrintf(comm_, "results in %s: fields.xmf (open in ParaView), fields.h5, series.csv, summary.json\n",
              run_.output_dir.c_str());
}

void Driver::fail(const std::string& message) {
  if (output_ready_) write_summary("failed", message);
}

}  // namespace hydrofrac
