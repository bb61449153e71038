// The driver: builds the physics the scene asks for (through the registry), runs one stepping loop
// for any combination of them, and writes what each reports.
#pragma once
#include <petscsys.h>

#include <memory>
#include <string>
#include <vector>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/core/interrupt.hpp"
#include "hydrofrac/core/physics.hpp"
#include "hydrofrac/couple/effects.hpp"
#include "hydrofrac/io/output.hpp"
#include "hydrofrac/mesh/mesh.hpp"
#include "hydrofrac/mesh/topology.hpp"

namespace hydrofrac {

struct RunOptions {
  std::string scene;                 // -scene: shown in the summary
  double time_end = 0.0;             // -time_end, s
  PetscInt max_steps = 0;            // -time_max_steps: 0 = no limit
  std::string output_dir;            // -output_dir
  double fields_interval = 0.0;      // -output_fields_interval, s; 0 = first and last frame only
  double series_interval = 0.0;      // -output_series_interval, s; 0 = every guard interval
  double progress_interval = 2.0;    // -output_progress_interval, wall s; 0 = off
  PetscBool error_on_unused = PETSC_FALSE;  // -error_on_unused_options
  PetscBool plots = PETSC_TRUE;      // -output_plots: PNG plots (matplotlib) at the end of a run
  double checkpoint_interval = 0.0;  // -checkpoint_interval, simulated s; 0 = only at a step limit or a signal
  std::string checkpoint_file;       // -checkpoint_file: default OUTPUT_DIR/checkpoint.h5
  std::string restart;               // -restart: a checkpoint to continue from
};

RunOptions read_run_options(MPI_Comm comm, const std::string& scene);

// -help: every module's options with their units and defaults.
void print_option_help(MPI_Comm comm);

class Driver {
 public:
  Driver(MPI_Comm comm, const std::string& scene);
  ~Driver();
  void setup();  // reads and validates every option, meshes, builds the physics and the writers
  void run();    // the time loop; writes the summary (status complete or failed)
  void fail(const std::string& message);  // marks the run failed in summary.json, if it exists

 private:
  struct Wall {  // wall seconds
    double mesh = 0, setup = 0, steps = 0, output = 0;
  };
  struct Peak {  // the largest watched (injection or cavity) pressure so far
    double pressure = 0, time = 0;
    bool seen = false;
    std::string what = "injection";
  };
  void build_physics();
  void setup_output(StateArchive* restart, const std::vector<std::string>& columns);
  bool finished() const;
  void write_frame();
  void write_row();
  void print_start() const;
  void print_end() const;
  // Checkpoints (run_record.cpp): the run's identity (scene, effects, mesh, ranks), its marks and every
  // physics' state; after each step, a checkpoint when one is due and the stop a signal asked for.
  void archive_identity(StateArchive& a);
  void archive_state(StateArchive& a);
  void write_checkpoint();
  void after_step(double time, const StopSignals& signals);
  void finish_checkpoint(bool stopped_early);
  void write_summary(const std::string& status, const std::string& message);
  void write_plots();

  MPI_Comm comm_;
  std::string scene_;
  int rank_ = 0;
  Effects effects_;
  RunOptions run_;
  ContinuumMesh mesh_;
  FdemTopology topology_;
  std::vector<std::unique_ptr<Physics>> physics_;  // in registry order
  Stepper* clock_ = nullptr;                       // the physics that keeps the run's time
  OutputLayout layout_;
  std::unique_ptr<FieldWriter> fields_;
  std::unique_ptr<SeriesWriter> series_;
  Wall wall_;
  Peak peak_;
  bool output_ready_ = false, restarted_ = false;
  double next_frame_ = 0.0, next_row_ = 0.0, next_checkpoint_ = 0.0;  // simulated s
  double restart_time_ = 0.0;
  std::string restart_series_;  // series.csv as the checkpoint kept it
  std::string restart_file_;    // the checkpoint of -restart, while it is read
};

}  // namespace hydrofrac
