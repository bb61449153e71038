#include "hydrofrac/couple/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/core/progress.hpp"
#include "hydrofrac/io/checkpoint.hpp"
#include "hydrofrac/io/scripts.hpp"

namespace hydrofrac {

namespace {
using Clock = std::chrono::steady_clock;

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
  PetscCall(PetscOptionsString("-restart", "Continue from this checkpoint (same scene, mesh and ranks)", "",
                               paths.restart, paths.restart, length, nullptr));
  PetscOptionsEnd();
  PetscFunctionReturn(PETSC_SUCCESS);
}

double seconds(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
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

namespace {
// The vertex where the first rate well injects, or -1.
int injection_vertex(const FlowOptions& options, const ContinuumMesh& mesh) {
  for (const FlowWell& well : options.wells)
    if (well.kind == FlowWell::Kind::Rate) {
      std::vector<int> vertices;
      std::vector<double> shares;
      well_vertices(well, mesh, vertices, shares);
      return vertices.front();
    }
  return -1;
}
}  // namespace

Simulation::Simulation(MPI_Comm comm, const std::string& scene) : comm_(comm), scene_(scene) {}
Simulation::~Simulation() = default;

void Simulation::setup() {
  LogStages stages = log_stages();
  std::unique_ptr<CheckpointReader> restart;
  int size = 1;
  MPI_Comm_size(comm_, &size);
  MPI_Comm_rank(comm_, &rank_);
  auto start = Clock::now();
  {
    LogStageScope stage(stages.mesh);
    effects_ = read_effects(comm_);
    if (size > 1 && effects_.mechanics != "none")
      throw InputError("the explicit mechanics runs on one MPI rank in this version; run without mpiexec "
                       "(flow-only scenes, -effects_mechanics none, run on several)");
    run_ = read_run_options(comm_, scene_);
    mesh_options_ = read_mesh_options(comm_);
    if (effects_.mechanics != "none")
      mech_options_ = read_mech_options(comm_, effects_.mechanics == "fdem", effects_.contact == "full");
    if (effects_.fluid == "lubrication") flow_options_ = read_flow_options(comm_, parse_leakoff(effects_.leakoff));
    if (effects_.fluid == "cavity") cavity_options_ = read_cavity_options(comm_);
    if (effects_.fluid == "lubrication" && effects_.mechanics != "none") {
      couple_options_ = read_coupling_options(comm_);
      couple_options_.poroelastic = effects_.poroelastic == "on";
      flow_options_.dt = couple_options_.dt;  // one flow step per coupling step
    }
    if (rank_ == 0) prepare_output_dir(run_.output_dir, "output_dir");
    mesh_ = load_mesh(mesh_options_);
    if (effects_.mechanics != "none") topology_ = build_fdem_topology(mesh_);
  }
  wall_mesh_ = seconds(start);
  start = Clock::now();
  {
    LogStageScope stage(stages.setup);
    if (effects_.mechanics != "none") {
      MechOptions mech = std::move(mech_options_);
      resolve_mech_options(mech, mesh_);
      effects_.gravity = mech.gravity_on;
      effects_.insitu_stress = mech.insitu_on;
      mech_options_ = std::move(mech);
    }
    if (flow_) flow_.reset();
    if (effects_.fluid == "lubrication") {
      resolve_flow_options(flow_options_, mesh_);
      effects_.gravity = effects_.gravity || flow_options_.gravity_on;
      effects_.cavitation = std::isfinite(flow_options_.cavitation_pressure);
      effects_.wells.clear();
      for (const FlowWell& well : flow_options_.wells)
        if (well.borehole || well.perforation_friction > 0.0)
          effects_.wells.push_back(std::string(well.borehole ? "borehole well" : "perforation friction") + " (-flow_well_" +
                                   well.name + ")");
    }
    std::vector<std::string> unused = report_unused_options(comm_);
    if (run_.error_on_unused && !unused.empty())
      throw InputError("option -" + unused.front() + " was given but no module uses it (-error_on_unused_options)");
    if (effects_.mechanics != "none")
      solver_ = std::make_unique<ExplicitSolver>(comm_, mesh_, topology_, std::move(mech_options_));
    if (effects_.fluid == "lubrication") flow_ = std::make_unique<FlowSolver>(comm_, mesh_, flow_options_, run_.time_end);
    if (solver_ && flow_)
      coupling_ = std::make_unique<CoupledLoop>(*solver_, *flow_, mesh_, topology_, couple_options_);
    if (coupling_) coupling_->set_end_time(run_.time_end);
    if (flow_) flow_->check_well_posed();
    if (flow_) injection_vertex_ = injection_vertex(flow_->options(), mesh_);
    if (effects_.fluid == "cavity") cavity_ = std::make_unique<CavityModel>(*solver_, mesh_, topology_, cavity_options_);
    if (!run_.restart.empty()) {
      restart = std::make_unique<CheckpointReader>(run_.restart, "restart");
      archive_identity(*restart);
      archive_state(*restart);
      restarted_ = true;
    }
  }
  wall_setup_ = seconds(start);
  start = Clock::now();
  {
    LogStageScope stage(stages.output);
    if (rank_ == 0) {
      if (solver_) setup_output(restart.get());
      else setup_flow_output(restart.get());
      if (restart && !fields_->resumed())
        PetscPrintf(comm_, "note: %s/fields.h5 is not the one the checkpoint's run wrote; its frames start at the "
                    "restart (t = %.6g s)\n", run_.output_dir.c_str(), restart_time_);
    }
    output_ready_ = true;
    write_summary("running", "");
  }
  wall_output_ += seconds(start);
  if (solver_) print_start();
  else print_flow_start();
  if (restarted_) PetscPrintf(comm_, "restart: from %s at t = %.6g s\n", run_.restart.c_str(), restart_time_);
}

void Simulation::setup_output(StateArchive* restart) {
  OutputMesh out;
  const NodeState& nodes = solver_->nodes();
  for (int i = 0; i < topology_.node_count(); ++i) out.node_xy.insert(out.node_xy.end(), {nodes.ref_x[i], nodes.ref_y[i]});
  out.triangle_nodes.resize(topology_.node_count());
  for (int i = 0; i < topology_.node_count(); ++i) out.triangle_nodes[i] = i;
  for (int c = 0; c < topology_.crack_count(); ++c)
    out.crack_nodes.insert(out.crack_nodes.end(), {topology_.crack_a0[c], topology_.crack_a1[c]});
  out.triangle_region = mesh_.triangle_region;
  for (int t = 0; t < topology_.triangle_count; ++t) out.triangle_material.push_back(solver_->triangle_material(t));
  out.crack_preexisting.assign(topology_.crack_preexisting.begin(), topology_.crack_preexisting.end());
  fields_ = std::make_unique<FieldWriter>(run_.output_dir, out, restart);
  std::vector<std::string> columns{"time", "step", "kinetic_energy", "elastic_energy", "external_work",
                                   "damping_dissipation", "energy_balance_error", "max_velocity"};
  if (solver_->fracturing())
    columns.insert(columns.end(), {"fracture_energy", "friction_energy", "broken_count", "broken_length_tensile",
                                   "broken_length_shear", "broken_length_mixed"});
  for (const BoundaryCondition& bc : solver_->options().boundary_conditions)  // the load on each support, N/m
    if (bc.is_displacement())
      columns.insert(columns.end(), {"reaction_" + bc.boundary + "_x", "reaction_" + bc.boundary + "_y"});
  if (cavity_)
    columns.insert(columns.end(), {"cavity_pressure", "cavity_volume", "injected_mass", "wet_crack_count", "wet_length",
                                   "fluid_work"});
  if (coupling_) columns = coupled_series_columns();
  series_ = std::make_unique<SeriesWriter>(run_.output_dir + "/series.csv", columns,
                                           restart ? &restart_series_ : nullptr);
}


std::vector<std::string> Simulation::flow_series_columns() const {
  std::vector<std::string> columns{"time", "step", "dt"};
  if (injection_vertex_ >= 0) columns.push_back("injection_pressure");
  columns.insert(columns.end(), {"injected_volume", "fracture_volume", "matrix_volume", "leaked_volume",
                                 "outflow_volume", "mass_balance_error", "linear_iterations"});
  if (std::isfinite(flow_->options().cavitation_pressure)) columns.push_back("vapour_volume");
  const size_t perforations = flow_->perforation_rates().size();  // wells with friction: each one's rate
  for (size_t k = 0; k < perforations; ++k) columns.push_back("perforation_rate_" + std::to_string(k + 1));
  return columns;
}

// A flow-only run writes the continuum mesh: pressure on its vertices, the fractures as the line grid.
void Simulation::setup_flow_output(StateArchive* restart) {
  OutputMesh out;
  for (int v = 0; v < mesh_.vertex_count(); ++v) out.node_xy.insert(out.node_xy.end(), {mesh_.vertex_x[v], mesh_.vertex_y[v]});
  out.triangle_nodes = mesh_.triangle_vertices;
  const FractureEdges& edges = flow_->fractures();
  for (int e = 0; e < edges.count(); ++e) out.crack_nodes.insert(out.crack_nodes.end(), {edges.vertex0[e], edges.vertex1[e]});
  out.triangle_region = mesh_.triangle_region;
  out.triangle_material = mesh_.triangle_region;
  out.crack_preexisting.assign(edges.count(), 1);
  fields_ = std::make_unique<FieldWriter>(run_.output_dir, out, restart);
  series_ = std::make_unique<SeriesWriter>(run_.output_dir + "/series.csv", flow_series_columns(),
                                           restart ? &restart_series_ : nullptr);
}

void Simulation::print_start() {
  PetscPrintf(comm_, "hydrofrac %s: scene %s\n", HYDROFRAC_VERSION, scene_.empty() ? "(options only)" : scene_.c_str());
  PetscPrintf(comm_, "effects:\n");
  for (const auto& [effect, option] : effects_.listing()) PetscPrintf(comm_, "  %-24s (%s)\n", effect.c_str(), option.c_str());
  PetscPrintf(comm_, "mesh %s: %d vertices, %d triangles, %d FDEM nodes, %d crack elements, h in [%.3g, %.3g] m\n",
              mesh_.source.c_str(), mesh_.vertex_count(), mesh_.triangle_count(), topology_.node_count(),
              topology_.crack_count(), mesh_.min_edge_length(), mesh_.mean_edge_length());
  const StableStep& s = solver_->stable_step();
  PetscPrintf(comm_,
              "stable step: %.4e s (Lanczos 2/omega_max); classical estimates: CST h/c_p %.4e s, penalty spring %.4e s; "
              "using %.4e s (safety %.3g)\n",
              s.lanczos, s.triangle_cfl, s.penalty_limit, s.used, solver_->options().dt_safety);
  if (solver_->fracturing()) {
    double short_crack, long_crack;
    const double h = mesh_.mean_edge_length();
    solver_->process_zone(h, short_crack, long_crack);
    const double smallest = mesh_.min_edge_length();
    PetscPrintf(comm_, "process zone (seed 000 Eq. 7.15/7.16): %.4g m (short crack), %.4g m (long crack); "
                "mean h = %.4g m gives %.1f elements across the smaller, the smallest h = %.4g m %.1f\n", short_crack,
                long_crack, h, long_crack / h, smallest, long_crack / smallest);
    if (smallest > long_crack / 3.0)  // nowhere fine enough (a graded mesh is judged by its refined part)
      PetscPrintf(comm_, "warning: the mesh is too coarse for the process zone: aim for 3-5 elements across %.4g m "
                  "(-mesh_size or -mesh_refine_size <= %.3g m)\n", long_crack, long_crack / 3.0);
  }
  if (coupling_ && couple_options_.mode == "quasistatic")
    PetscPrintf(comm_, "penalty pn = %.4g Pa; one implicit quasi-static solve per coupling step (KSP prefix mech_)\n",
                solver_->penalty_normal());
  else
    PetscPrintf(comm_, "penalty pn = %.4g Pa, damping mu = %.4g kg/(m s), %.0f steps to t_end = %.4g s\n",
                solver_->penalty_normal(), solver_->damping(), std::ceil(run_.time_end / s.used), run_.time_end);
  if (flow_) print_flow_line();
}

void Simulation::write_frame() {
  auto start = Clock::now();
  LogStageScope stage(log_stages().output);
  const NodeState& nodes = solver_->nodes();
  FieldFrame frame;
  frame.time = solver_->time();
  const int n = topology_.node_count();
  Field displacement{"displacement", 3, std::vector<double>(3 * n, 0.0)};
  Field velocity{"velocity", 3, std::vector<double>(3 * n, 0.0)};
  for (int i = 0; i < n; ++i) {
    displacement.values[3 * i] = nodes.x[i] - nodes.ref_x[i];
    displacement.values[3 * i + 1] = nodes.y[i] - nodes.ref_y[i];
    velocity.values[3 * i] = nodes.vx[i];
    velocity.values[3 * i + 1] = nodes.vy[i];
  }
  Field stress{"stress", 6, std::vector<double>(6 * topology_.triangle_count, 0.0)};
  for (int t = 0; t < topology_.triangle_count; ++t) {
    double s[4];
    solver_->triangle_stress(t, s);
    double* out = &stress.values[6 * t];
    out[0] = s[0], out[1] = s[1], out[2] = s[3], out[3] = s[2];  // xx yy zz xy yz xz
  }
  const int nc = topology_.crack_count();
  Field state{"crack_state", 1, std::vector<double>(nc, 0.0)};  // 0 intact, 1 yielded, 2 broken
  Field damage{"crack_damage", 1, std::vector<double>(nc, 0.0)};
  Field opening{"crack_opening", 1, std::vector<double>(nc)}, slip{"crack_slip", 1, std::vector<double>(nc)};
  Field aperture{"crack_aperture", 1, std::vector<double>(nc)};
  for (int c = 0; c < nc; ++c) {
    solver_->crack_opening_slip(c, opening.values[c], slip.values[c]);
    state.values[c] = solver_->crack_state(c);
    damage.values[c] = solver_->crack_damage(c);
    aperture.values[c] = solver_->crack_aperture(c);
  }
  frame.node_fields = {std::move(displacement), std::move(velocity)};
  frame.triangle_fields = {std::move(stress)};
  frame.crack_fields = {std::move(state), std::move(damage), std::move(opening), std::move(slip), std::move(aperture)};
  if (flow_) {  // the fluid pressure on the crack elements that carry flow (0 elsewhere: dry)
    Field pressure{"fracture_pressure", 1, std::vector<double>(nc, 0.0)};
    std::vector<int> crack_of_edge(mesh_.edge_count(), -1);
    for (int c = 0; c < nc; ++c) crack_of_edge[topology_.crack_edge[c]] = c;
    std::vector<double> edge_pressure;
    flow_->fracture_pressure(edge_pressure);
    const FractureEdges& edges = flow_->fractures();
    for (int e = 0; e < edges.count(); ++e)
      if (crack_of_edge[edges.mesh_edge[e]] >= 0) pressure.values[crack_of_edge[edges.mesh_edge[e]]] = edge_pressure[e];
    frame.crack_fields.push_back(std::move(pressure));
    bool everywhere = true;
    for (int v = 0; v < mesh_.vertex_count() && everywhere; ++v) everywhere = flow_->in_solve(v);
    if (everywhere) {  // on the FDEM nodes, through the vertex each node copies
      Field node_pressure{"pressure", 1, std::vector<double>(n)};
      for (int i = 0; i < n; ++i) node_pressure.values[i] = flow_->vertex_pressure(mesh_.triangle_vertices[i]);
      frame.node_fields.push_back(std::move(node_pressure));
    }
    if (std::isfinite(flow_->options().cavitation_pressure)) {  // the void the fluid has not filled, per vertex
      std::vector<double> per_vertex;
      flow_->vapour(per_vertex);
      Field vapour{"vapour", 1, std::vector<double>(n)};
      for (int i = 0; i < n; ++i) vapour.values[i] = per_vertex[mesh_.triangle_vertices[i]];
      frame.node_fields.push_back(std::move(vapour));
    }
  }
  fields_->write(frame);
  wall_output_ += seconds(start);
}

void Simulation::write_series_row() {
  LogStageScope stage(log_stages().output);
  const EnergyTerms& e = solver_->energies();
  std::vector<double> row{e.time, static_cast<double>(solver_->step_count() - 1), e.kinetic, e.elastic,
                          e.external_work, e.damping_dissipation, e.balance_error, e.max_velocity};
  if (solver_->fracturing())
    row.insert(row.end(), {e.fracture_dissipation, e.friction_dissipation, static_cast<double>(solver_->broken_count()),
                           solver_->broken_length(0), solver_->broken_length(1), solver_->broken_length(2)});
  const auto& conditions = solver_->options().boundary_conditions;
  for (size_t k = 0; k < conditions.size(); ++k)
    if (conditions[k].is_displacement()) {
      double rx, ry;
      solver_->boundary_reaction(static_cast<int>(k), rx, ry);
      row.insert(row.end(), {rx, ry});
    }
  if (cavity_) note_pressure(e.time, cavity_->pressure());
  if (cavity_)
    row.insert(row.end(), {cavity_->pressure(), cavity_->volume(), cavity_->mass(),
                           static_cast<double>(cavity_->wet_cracks()), cavity_->wet_length(), e.fluid_work});
  series_->row(row);
}

void Simulation::run() {
  if (coupling_) run_coupled();
  else if (solver_) run_mechanics();
  else run_flow();
}

std::vector<std::string> Simulation::coupled_series_columns() const {
  std::vector<std::string> columns = flow_series_columns();
  columns.insert(columns.end(), {"crack_volume", "broken_count", "broken_length", "fracture_length"});
  if (injection_vertex_ >= 0) columns.push_back("well_opening");
  if (couple_options_.mode == "dynamic")
    columns.insert(columns.end(), {"kinetic_energy", "elastic_energy", "external_work", "fluid_work",
                                   "energy_balance_error"});
  return columns;
}

void Simulation::write_coupled_series_row() {
  if (rank_ != 0) return;
  LogStageScope stage(log_stages().output);
  std::vector<double> row = flow_row(coupling_->time(), coupling_->step_count());
  const double broken = solver_->broken_length(0) + solver_->broken_length(1) + solver_->broken_length(2);
  row.insert(row.end(), {coupling_->crack_volume(), static_cast<double>(solver_->broken_count()), broken,
                         coupling_->wet_length()});
  if (injection_vertex_ >= 0) row.push_back(coupling_->vertex_opening(injection_vertex_));
  if (couple_options_.mode == "dynamic") {
    const EnergyTerms& e = solver_->energies();
    row.insert(row.end(), {e.kinetic, e.elastic, e.external_work, e.fluid_work, e.balance_error});
  }
  for (double value : row)
    if (!std::isfinite(value))
      throw InstabilityError("coupling step " + std::to_string(coupling_->step_count()) + ": a series value is not finite");
  series_->row(row);
}

void Simulation::run_coupled() {
  if (!restarted_) {
    write_frame();
    write_coupled_series_row();
    next_frame_ = run_.fields_interval, next_checkpoint_ = run_.checkpoint_interval;
  }
  StopSignals signals;
  Progress progress(comm_, run_.time_end, run_.progress_interval);
  auto start = Clock::now();
  while (coupling_->time() < run_.time_end * (1 - 1e-12) &&
         !(run_.max_steps > 0 && coupling_->step_count() >= run_.max_steps)) {
    {
      LogStageScope stage(log_stages().flow);
      if (couple_options_.mode == "dynamic") solver_->request_energy();
      coupling_->step();
    }
    write_coupled_series_row();
    if (run_.fields_interval > 0 && coupling_->time() >= next_frame_ && coupling_->time() < run_.time_end * (1 - 1e-12)) {
      write_frame();
      next_frame_ += run_.fields_interval * std::floor((coupling_->time() - next_frame_) / run_.fields_interval + 1);
    }
    progress.update(coupling_->time(), coupling_->step_count());
    after_step(coupling_->time(), signals);
  }
  wall_flow_ = seconds(start) - wall_output_;
  finish_checkpoint(coupling_->time() < run_.time_end * (1 - 1e-12));
  write_frame();
  progress.finish(coupling_->time(), coupling_->step_count());
  write_summary("complete", "");
  if (couple_options_.mode == "dynamic") print_end();
  const CoupledLoop::Timings& split = coupling_->timings();
  PetscPrintf(comm_, "coupling: %ld steps to t = %.4e s; wall time in the steps: flow %.2f s, mechanics %.2f s, "
              "exchange %.3f s\n", coupling_->step_count(), coupling_->time(), split.flow, split.mechanics,
              split.exchange);
  print_flow_end();
  print_peak();
  write_plots();
}

void Simulation::run_mechanics() {
  LogStages stages = log_stages();
  if (!restarted_) {
    write_frame();
    next_frame_ = run_.fields_interval, next_row_ = 0.0, next_checkpoint_ = run_.checkpoint_interval;
  }
  StopSignals signals;
  Progress progress(comm_, run_.time_end, run_.progress_interval);
  auto start = Clock::now();
  auto finished = [&] {
    return solver_->time() >= run_.time_end * (1 - 1e-12) ||
           (run_.max_steps > 0 && solver_->step_count() >= run_.max_steps);
  };
  while (!finished()) {
    {
      LogStageScope stage(stages.mechanics);
      if (solver_->time() + solver_->dt() >= run_.time_end * (1 - 1e-12)) solver_->request_energy();
      if (cavity_) cavity_->update(solver_->dt());
      solver_->step();
    }
    if (solver_->energy_evaluated() && solver_->energies().time >= next_row_ - 1e-15) {
      write_series_row();
      next_row_ = solver_->energies().time + run_.series_interval;
    }
    if (run_.fields_interval > 0 && solver_->time() >= next_frame_ && !finished()) {
      write_frame();
      next_frame_ += run_.fields_interval * std::floor((solver_->time() - next_frame_) / run_.fields_interval + 1);
    }
    progress.update(solver_->time(), solver_->step_count());
    after_step(solver_->time(), signals);
  }
  wall_mech_ = seconds(start) - wall_output_;
  finish_checkpoint(solver_->time() < run_.time_end * (1 - 1e-12));
  write_frame();
  progress.finish(solver_->time(), solver_->step_count());
  write_summary("complete", "");
  print_end();
  print_peak();
  write_plots();
}

void Simulation::run_flow() {
  if (!restarted_) {
    write_flow_frame();
    write_flow_series_row();
    next_frame_ = run_.fields_interval, next_row_ = run_.series_interval, next_checkpoint_ = run_.checkpoint_interval;
  }
  StopSignals signals;
  Progress progress(comm_, run_.time_end, run_.progress_interval);
  auto start = Clock::now();
  while (!flow_->finished() && !(run_.max_steps > 0 && flow_->step_count() >= run_.max_steps)) {
    {
      LogStageScope stage(log_stages().flow);
      flow_->step();
    }
    if (flow_->time() >= next_row_ * (1 - 1e-12) || flow_->finished()) {
      write_flow_series_row();
      next_row_ = flow_->time() + run_.series_interval;
    }
    if (run_.fields_interval > 0 && flow_->time() >= next_frame_ && !flow_->finished()) {
      write_flow_frame();
      next_frame_ += run_.fields_interval * std::floor((flow_->time() - next_frame_) / run_.fields_interval + 1);
    }
    progress.update(flow_->time(), flow_->step_count());
    after_step(flow_->time(), signals);
  }
  wall_flow_ = seconds(start) - wall_output_;
  finish_checkpoint(!flow_->finished());
  write_flow_frame();
  progress.finish(flow_->time(), flow_->step_count());
  write_summary("complete", "");
  print_flow_end();
  print_peak();
  write_plots();
}

void Simulation::write_flow_frame() {
  if (rank_ != 0) return;
  auto start = Clock::now();
  LogStageScope stage(log_stages().output);
  FieldFrame frame;
  frame.time = flow_->time();
  if (flow_->has_matrix_flow()) {
    Field pressure{"pressure", 1, std::vector<double>(mesh_.vertex_count())};
    for (int v = 0; v < mesh_.vertex_count(); ++v) pressure.values[v] = flow_->vertex_pressure(v);
    std::vector<double> flux;
    flow_->darcy_flux(flux);
    Field darcy{"darcy_flux", 3, std::vector<double>(3 * mesh_.triangle_count(), 0.0)};
    for (int t = 0; t < mesh_.triangle_count(); ++t) darcy.values[3 * t] = flux[2 * t], darcy.values[3 * t + 1] = flux[2 * t + 1];
    frame.node_fields.push_back(std::move(pressure));
    frame.triangle_fields.push_back(std::move(darcy));
  }
  if (std::isfinite(flow_->options().cavitation_pressure)) {
    Field vapour{"vapour", 1, {}};
    flow_->vapour(vapour.values);
    frame.node_fields.push_back(std::move(vapour));
  }
  Field fracture_pressure{"fracture_pressure", 1, {}}, aperture{"aperture", 1, flow_->aperture()};
  Field leakoff{"leakoff_rate", 1, {}};
  flow_->fracture_pressure(fracture_pressure.values);
  flow_->leakoff_rate(leakoff.values);
  frame.crack_fields = {std::move(fracture_pressure), std::move(aperture), std::move(leakoff)};
  fields_->write(frame);
  wall_output_ += seconds(start);
}

// The flow's part of a series row (the columns of flow_series_columns); notes the injection pressure.
std::vector<double> Simulation::flow_row(double time, long step) {
  const FlowVolumes& v = flow_->volumes();
  std::vector<double> row{time, static_cast<double>(step), flow_->last_dt()};
  if (injection_vertex_ >= 0) {
    row.push_back(flow_->injection_pressure());
    note_pressure(time, row.back());
  }
  row.insert(row.end(), {v.injected, v.fracture, v.matrix, v.leaked, v.outflow, v.balance_error,
                         static_cast<double>(flow_->linear_iterations())});
  if (std::isfinite(flow_->options().cavitation_pressure)) row.push_back(v.vapour);
  const std::vector<double> perforations = flow_->perforation_rates();
  row.insert(row.end(), perforations.begin(), perforations.end());
  return row;
}

void Simulation::write_flow_series_row() {
  if (rank_ != 0) return;
  LogStageScope stage(log_stages().output);
  const std::vector<double> row = flow_row(flow_->time(), flow_->step_count());
  for (double value : row)
    if (!std::isfinite(value))
      throw InstabilityError("flow step " + std::to_string(flow_->step_count()) + ": a series value is not finite");
  series_->row(row);
}

void Simulation::print_flow_start() {
  PetscPrintf(comm_, "hydrofrac %s: scene %s\n", HYDROFRAC_VERSION, scene_.empty() ? "(options only)" : scene_.c_str());
  PetscPrintf(comm_, "effects:\n");
  for (const auto& [effect, option] : effects_.listing()) PetscPrintf(comm_, "  %-24s (%s)\n", effect.c_str(), option.c_str());
  PetscPrintf(comm_, "mesh %s: %d vertices, %d triangles, h in [%.3g, %.3g] m\n", mesh_.source.c_str(),
              mesh_.vertex_count(), mesh_.triangle_count(), mesh_.min_edge_length(), mesh_.mean_edge_length());
  print_flow_line();
}

void Simulation::print_flow_line() {
  int size = 1;
  MPI_Comm_size(comm_, &size);
  PetscPrintf(comm_, "flow: %d pressure unknowns on %d rank(s), %d fracture edges, leak-off %s, t_end = %.4g s\n",
              flow_->unknowns(), size, flow_->fractures().count(), leakoff_name(flow_->options().leakoff),
              run_.time_end);
  int column = 0;  // the series' perforation_rate_<k> columns
  for (const FlowWell& well : flow_->options().wells) {
    if (well.perforation_friction <= 0.0) continue;
    std::vector<int> vertices;
    std::vector<double> shares;
    well_vertices(well, mesh_, vertices, shares);
    PetscPrintf(comm_, "well %s: perforation friction %.4g Pa s2/m4;", well.name.c_str(), well.perforation_friction);
    for (int v : vertices)
      PetscPrintf(comm_, " perforation_rate_%d at (%.4g, %.4g) m", ++column, mesh_.vertex_x[v], mesh_.vertex_y[v]);
    PetscPrintf(comm_, "\n");
  }
  if (coupling_)
    PetscPrintf(comm_, "coupling: staggered, step %.4g s, mechanics %s, stabilisation %s (dw/dp = %.4g m/Pa)\n",
                couple_options_.dt, couple_options_.mode.c_str(), couple_options_.stabilise ? "on" : "off",
                coupling_->compliance());
}

void Simulation::print_flow_end() {
  const FlowVolumes& v = flow_->volumes();
  PetscPrintf(comm_, "done: %ld flow steps to t = %.4e s, %ld linear iterations, %ld preconditioner set-ups; "
              "wall time: mesh %.2f s, setup %.2f s, flow %.2f s, output %.2f s\n", flow_->step_count(), flow_->time(),
              flow_->linear_iterations(), flow_->preconditioner_setups(), wall_mesh_, wall_setup_, wall_flow_,
              wall_output_);
  PetscPrintf(comm_, "volumes (m2 per unit thickness): injected %.4e, fractures %.4e, matrix %.4e, leaked %.4e, "
              "outflow %.4e; mass balance error %.2e\n", v.injected, v.fracture, v.matrix, v.leaked, v.outflow,
              v.balance_error);
  PetscPrintf(comm_, "results in %s: fields.xmf (open in ParaView), fields.h5, series.csv, summary.json\n",
              run_.output_dir.c_str());
}

// Drawn by matplotlib (Debian's python3) from the files the run wrote; a missing plotter is a warning.
void Simulation::write_plots() {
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

void Simulation::note_pressure(double time, double pressure) {
  if (!has_peak_ || pressure > peak_pressure_) peak_pressure_ = pressure, peak_time_ = time;
  has_peak_ = true;
}

void Simulation::print_peak() {
  if (has_peak_)
    PetscPrintf(comm_, "peak %s pressure: %.4g MPa at t = %.4g s%s\n", cavity_ ? "cavity" : "injection",
                peak_pressure_ / 1e6, peak_time_, solver_ && solver_->broken_count() > 0 ? " (breakdown)" : "");
}

void Simulation::fail(const std::string& message) {
  if (output_ready_) write_summary("failed", message);
}

void Simulation::write_summary(const std::string& status, const std::string& message) {
  if (rank_ != 0) return;
  LogStageScope stage(log_stages().output);
  LogEventScope scope(log_events().io_summary);
  char* all = nullptr;
  PetscOptionsGetAll(nullptr, &all);
  std::string options = all ? all : "";
  PetscFree(all);
  JsonObject mesh, wall, effects;
  mesh.add("source", mesh_.source).add("vertices", static_cast<long>(mesh_.vertex_count()))
      .add("triangles", static_cast<long>(mesh_.triangle_count()))
      .add("min_edge_length_m", mesh_.min_edge_length()).add("mean_edge_length_m", mesh_.mean_edge_length());
  if (solver_)
    mesh.add("fdem_nodes", static_cast<long>(topology_.node_count()))
        .add("crack_elements", static_cast<long>(topology_.crack_count()))
        .add("boundary_edges", static_cast<long>(topology_.boundary_edge_count()));
  wall.add("mesh_s", wall_mesh_).add("setup_s", wall_setup_).add("mechanics_s", wall_mech_).add("flow_s", wall_flow_)
      .add("output_s", wall_output_);
  if (coupling_)  // the coupled loop's own split of its steps
    wall.add("coupling_flow_s", coupling_->timings().flow)
        .add("coupling_mechanics_s", coupling_->timings().mechanics)
        .add("coupling_exchange_s", coupling_->timings().exchange);
  for (const auto& [effect, option] : effects_.listing()) effects.add(effect.substr(0, effect.find(':')), effect.substr(effect.find(':') + 2));
  JsonObject summary;
  summary.add("status", status);
  if (!message.empty()) summary.add("message", message);
  summary.add("hydrofrac_version", std::string(HYDROFRAC_VERSION)).add("scene", scene_).add("options", options)
      .add_raw("effects", effects.str(2)).add_raw("mesh", mesh.str(2));
  if (solver_) {
    JsonObject step;
    const StableStep& s = solver_->stable_step();
    step.add("dt_s", s.used).add("lanczos_s", s.lanczos).add("triangle_cfl_s", s.triangle_cfl)
        .add("penalty_limit_s", s.penalty_limit).add("safety", solver_->options().dt_safety);
    summary.add_raw("time_step", step.str(2)).add("steps", solver_->step_count())
        .add("broken_crack_elements", solver_->broken_count()).add("simulated_time_s", solver_->time())
        .add("state_bytes_per_triangle", static_cast<double>(solver_->state_bytes()) / std::max(1, mesh_.triangle_count()));
    if (solver_->fracturing()) {
      JsonObject broken;
      broken.add("tensile", solver_->broken_length(0)).add("shear", solver_->broken_length(1))
          .add("mixed", solver_->broken_length(2));
      summary.add_raw("broken_length_m", broken.str(2));
    }
  }
  if (flow_) {
    JsonObject flow;
    const FlowVolumes& v = flow_->volumes();
    flow.add("unknowns", static_cast<long>(flow_->unknowns())).add("fracture_edges", static_cast<long>(flow_->fractures().count()))
        .add("steps", flow_->step_count()).add("simulated_time_s", flow_->time())
        .add("linear_iterations", flow_->linear_iterations()).add("preconditioner_setups", flow_->preconditioner_setups())
        .add("injected_volume_m2", v.injected).add("fracture_volume_m2", v.fracture).add("matrix_volume_m2", v.matrix)
        .add("leaked_volume_m2", v.leaked).add("outflow_volume_m2", v.outflow).add("mass_balance_error", v.balance_error);
    summary.add_raw("flow", flow.str(2));
  }
  if (has_peak_) summary.add("peak_pressure_Pa", peak_pressure_).add("peak_pressure_time_s", peak_time_);
  if (restarted_) summary.add("restarted_from", run_.restart).add("restart_time_s", restart_time_);
  summary.add_raw("wall_time", wall.str(2));
  write_file_atomically(run_.output_dir + "/summary.json", summary.str() + "\n");
}

void Simulation::print_end() {
  const EnergyTerms& e = solver_->energies();
  PetscPrintf(comm_, "done: %ld steps to t = %.4e s; wall time: mesh %.2f s, setup %.2f s, mechanics %.2f s, output %.2f s\n",
              solver_->step_count(), solver_->time(), wall_mesh_, wall_setup_, wall_mech_, wall_output_);
  PetscPrintf(comm_, "final energies (J/m): kinetic %.4e, elastic %.4e, external work %.4e, damping %.4e; balance error %.2e\n",
              e.kinetic, e.elastic, e.external_work, e.damping_dissipation, e.balance_error);
  if (solver_->fracturing())
    PetscPrintf(comm_, "fracture: %ld broken crack elements, length %.4g m tensile, %.4g m shear, %.4g m mixed; "
                "fracture energy %.4e J/m, friction %.4e J/m\n", solver_->broken_count(), solver_->broken_length(0),
                solver_->broken_length(1), solver_->broken_length(2), e.fracture_dissipation, e.friction_dissipation);
  PetscPrintf(comm_, "results in %s: fields.xmf (open in ParaView), fields.h5, series.csv, summary.json\n",
              run_.output_dir.c_str());
}

}  // namespace hydrofrac
