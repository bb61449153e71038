// The driver: builds the rooms the scene asks for and runs the time loop.
#pragma once
#include <petscsys.h>

#include <chrono>
#include <memory>
#include <string>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/core/interrupt.hpp"
#include "hydrofrac/couple/cavity.hpp"
#include "hydrofrac/couple/coupling.hpp"
#include "hydrofrac/couple/effects.hpp"
#include "hydrofrac/flow/solver.hpp"
#include "hydrofrac/io/output.hpp"
#include "hydrofrac/mech/solver.hpp"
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

class Simulation {
 public:
  Simulation(MPI_Comm comm, const std::string& scene);
  ~Simulation();
  void setup();  // reads and validates every option, meshes, builds the solver and writers
  void run();    // the time loop; writes the summary (status complete or failed)
  void fail(const std::string& message);  // marks the run failed in summary.json, if it exists

 private:
  void setup_output(StateArchive* restart);
  void setup_flow_output(StateArchive* restart);
  // Checkpoints: the run's identity (scene, effects, mesh, ranks), its own marks and every module's state.
  void archive_identity(StateArchive& a);
  void archive_state(StateArchive& a);
  void write_checkpoint();
  // After each step: a checkpoint when one is due, and the stop a signal asked for.
  void after_step(double time, const StopSignals& signals);
  void finish_checkpoint(bool stopped_early);  // at the end of the loop, before its last frame
  void write_last_frame();
  void run_mechanics();
  void run_flow();
  void run_coupled();
  void write_coupled_series_row();
  std::vector<std::string> coupled_series_columns() const;
  void write_frame();
  void write_flow_frame();
  void write_series_row();
  void write_flow_series_row();
  void print_flow_start();
  void print_flow_end();
  void print_flow_line();
  void write_plots();
  std::vector<std::string> flow_series_columns() const;
  std::vector<double> flow_row(double time, long step);
  int injection_vertex_ = -1;  // where the first rate well injects, or -1
  void write_summary(const std::string& status, const std::string& message);
  void print_start();
  void print_end();

  MPI_Comm comm_;
  std::string scene_;
  Effects effects_;
  RunOptions run_;
  MeshOptions mesh_options_;
  MechOptions mech_options_;  // read before meshing, resolved against the mesh after
  ContinuumMesh mesh_;
  FdemTopology topology_;
  std::unique_ptr<ExplicitSolver> solver_;   // only with mechanics
  FlowOptions flow_options_;
  std::unique_ptr<FlowSolver> flow_;         // only with a fluid
  CouplingOptions couple_options_;
  std::unique_ptr<CoupledLoop> coupling_;    // only with mechanics and a fluid
  CavityOptions cavity_options_;
  std::unique_ptr<CavityModel> cavity_;      // only with -effects_fluid cavity
  int rank_ = 0;
  std::unique_ptr<FieldWriter> fields_;
  std::unique_ptr<SeriesWriter> series_;
  double wall_mesh_ = 0, wall_setup_ = 0, wall_mech_ = 0, wall_flow_ = 0, wall_output_ = 0;
  bool output_ready_ = false;
  double peak_pressure_ = 0.0, peak_time_ = 0.0;  // largest injection or cavity pressure so far
  bool has_peak_ = false;
  double next_frame_ = 0.0, next_row_ = 0.0, next_checkpoint_ = 0.0;  // simulated s
  bool restarted_ = false;
  double restart_time_ = 0.0;
  std::string restart_series_;  // series.csv as the checkpoint kept it
  void note_pressure(double time, double pressure);
  void print_peak();
};

}  // namespace hydrofrac
