// Run control options (-time_*, -output_*, -checkpoint_*, -restart) and the -help listing of every module's.
#include <cstdio>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/couple/driver.hpp"
#include "hydrofrac/couple/registry.hpp"

namespace hydrofrac {

namespace {
struct RunPaths {
  char dir[PETSC_MAX_PATH_LEN] = "output", checkpoint[PETSC_MAX_PATH_LEN] = "", restart[PETSC_MAX_PATH_LEN] = "";
};

PetscErrorCode read_run_block(MPI_Comm comm, RunOptions& o, RunPaths& paths) {
  const size_t length = PETSC_MAX_PATH_LEN;
  char* dir = paths.dir;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Run control and output", "couple/io");
  PetscCall(PetscOptionsReal("-time_end", "Simulated time to reach (s)", "", o.time_end, &o.time_end, nullptr));
  PetscCall(PetscOptionsInt("-time_max_steps", "Stop after this many steps; 0 = no limit (-)", "", o.max_steps,
                            &o.max_steps, nullptr));
  PetscCall(PetscOptionsString("-output_dir", "Folder for fields.h5/xmf, series.csv, summary.json", "", dir, dir,
                               length, nullptr));
  PetscCall(PetscOptionsReal("-output_fields_interval", "Simulated time between field frames (s); 0 = first/last",
                             "", o.fields_interval, &o.fields_interval, nullptr));
  PetscCall(PetscOptionsReal("-output_series_interval", "Simulated time between series.csv rows (s)", "",
                             o.series_interval, &o.series_interval, nullptr));
  PetscCall(PetscOptionsReal("-output_progress_interval", "Wall time between progress lines (s); 0 = off", "",
                             o.progress_interval, &o.progress_interval, nullptr));
  PetscCall(PetscOptionsBool("-error_on_unused_options", "Stop when an option is given that no module uses", "",
                             o.error_on_unused, &o.error_on_unused, nullptr));
  PetscCall(PetscOptionsBool("-output_plots", "PNG plots of pressure, fracture length and the fracture map at the end",
                             "", o.plots, &o.plots, nullptr));
  PetscCall(PetscOptionsReal("-checkpoint_interval",
                             "Simulated time between HDF5 checkpoints (s); 0 = only when stopped by -time_max_steps, "
                             "SIGINT or SIGTERM", "", o.checkpoint_interval, &o.checkpoint_interval, nullptr));
  PetscCall(PetscOptionsString("-checkpoint_file", "Checkpoint file (default OUTPUT_DIR/checkpoint.h5)", "",
                               paths.checkpoint, paths.checkpoint, length, nullptr));
  PetscCall(PetscOptionsString("-restart", "Continue from this checkpoint (same scene and mesh; with the flow, the same ranks)", "",
                               paths.restart, paths.restart, length, nullptr));
  PetscOptionsEnd();
  PetscFunctionReturn(PETSC_SUCCESS);
}

}  // namespace

RunOptions read_run_options(MPI_Comm comm, const std::string& scene) {
  RunOptions o;
  o.scene = scene;
  RunPaths paths;
  HF_PETSC(read_run_block(comm, o, paths));
  o.output_dir = paths.dir;
  o.checkpoint_file = paths.checkpoint[0] ? paths.checkpoint : o.output_dir + "/checkpoint.h5";
  o.restart = paths.restart;
  require_nonnegative("checkpoint_interval", o.checkpoint_interval, "s");
  require_positive("time_end", o.time_end, "s");
  if (o.max_steps < 0) throw InputError("option -time_max_steps = " + std::to_string(o.max_steps) + " must be >= 0");
  require_nonnegative("output_fields_interval", o.fields_interval, "s");
  require_nonnegative("output_series_interval", o.series_interval, "s");
  require_nonnegative("output_progress_interval", o.progress_interval, "s");
  if (o.output_dir.empty()) throw InputError("option -output_dir is empty: give a folder");
  return o;
}

void print_option_help(MPI_Comm comm) {
  read_for_help([&] { read_effects(comm); });
  read_for_help([&] { read_run_options(comm, ""); });
  read_for_help([&] { read_mesh_options(comm); });
  for (const auto& builder : physics_builders()) builder->help(comm);
}

}  // namespace hydrofrac
