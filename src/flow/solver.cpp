// Set-up of the flow solve: fracture edges, unknowns, partition, PETSc objects and the TS callbacks.
#include "hydrofrac/flow/solver.hpp"

#include <petscksp.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/core/options.hpp"

namespace hydrofrac {

PetscErrorCode flow_ifunction(TS, PetscReal, Vec, Vec, Vec, void*);
PetscErrorCode flow_ijacobian(TS, PetscReal, Vec, Vec, PetscReal, Mat, Mat, void*);
PetscErrorCode flow_prestage(TS, PetscReal);

void ExpressionAperture::apertures(double t, const FractureEdges& edges, double* w) const {
  for (int e = 0; e < edges.count(); ++e) w[e] = w_(edges.mid_x[e], edges.mid_y[e], t);
}

FlowSolver::FlowSolver(MPI_Comm comm, const ContinuumMesh& mesh, FlowOptions options, double t_end)
    : comm_(comm), mesh_(mesh), options_(std::move(options)), t_end_(t_end) {
  LogEventScope scope(log_events().flow_setup);
  MPI_Comm_rank(comm_, &rank_);
  scene_aperture_ = std::make_unique<ExpressionAperture>(options_.aperture);
  aperture_source_ = scene_aperture_.get();
  build_fractures();
  build_dofs();
  partition_dofs();
  build_element_lists();
  create_petsc_objects();
}

FlowSolver::~FlowSolver() {
  TSDestroy(&ts_);
  MatDestroy(&operator_);
  MatDestroy(&jacobian_);
  VecDestroy(&solution_);
  VecDestroy(&storage_);
  VecDestroy(&work_);
  VecDestroy(&pressure_all_);
  VecScatterDestroy(&to_all_);
  VecDestroy(&checkpoint_.solution);
  VecDestroy(&step_start_state_.solution);
}

void FlowSolver::set_aperture_source(const ApertureSource* source) {
  aperture_source_ = source ? source : scene_aperture_.get();
  update_apertures(time_);
  std::copy(aperture_.begin(), aperture_.end(), aperture_old_.begin());
  for (Borehole& b : boreholes_) b.volume_old = b.volume, b.rate = 0.0;
  fracture_fluid_start_ = 0.0;  // the fluid the fractures hold when the bookkeeping starts
  for (int e = 0; e < edges_.count(); ++e) fracture_fluid_start_ += edges_.length[e] * aperture_[e];
}

void FlowSolver::set_fracture_compliance(std::vector<double> compliance) {
  if (!compliance.empty() && compliance.size() != static_cast<size_t>(edges_.count()))
    throw Error("set_fracture_compliance: one value per fracture edge is needed");
  compliance_ = std::move(compliance);
  if (compliance_.empty()) std::fill(anticipated_.begin(), anticipated_.end(), 0.0);
  operator_dirty_ = true;
  assemble_operator();
}

void FlowSolver::build_fractures() {
  std::vector<char> taken(mesh_.edge_count(), 0);
  // "all": every interior edge is a potential fracture (a crack element joins the flow when it opens).
  std::vector<int> all_interior;
  const bool all = options_.fracture_curves.size() == 1 && options_.fracture_curves[0] == "all";
  for (int e = 0; e < mesh_.edge_count() && all; ++e)
    if (!mesh_.is_boundary_edge(e)) all_interior.push_back(e);
  for (const std::string& curve : options_.fracture_curves) {
    const std::vector<int>& group_edges =
        all ? all_interior : mesh_.curve_groups[mesh_.curve_group_index(curve, "flow_fractures")].edges;
    for (int e : group_edges) {
      if (taken[e]) continue;
      taken[e] = 1;
      int a = mesh_.edge_vertices[2 * e], b = mesh_.edge_vertices[2 * e + 1];
      double dx = mesh_.vertex_x[b] - mesh_.vertex_x[a], dy = mesh_.vertex_y[b] - mesh_.vertex_y[a];
      double length = std::hypot(dx, dy);
      edges_.mesh_edge.push_back(e);
      edges_.vertex0.push_back(a);
      edges_.vertex1.push_back(b);
      edges_.length.push_back(length);
      edges_.mid_x.push_back(0.5 * (mesh_.vertex_x[a] + mesh_.vertex_x[b]));
      edges_.mid_y.push_back(0.5 * (mesh_.vertex_y[a] + mesh_.vertex_y[b]));
      edges_.tangent_x.push_back(dx / length);
      edges_.tangent_y.push_back(dy / length);
      edges_.faces.push_back(mesh_.is_boundary_edge(e) ? 1.0 : 2.0);
    }
  }
  const size_t n = edges_.mesh_edge.size();
  aperture_.assign(n, 0.0);
  aperture_old_.assign(n, 0.0);
  aperture_rate_.assign(n, 0.0);
  anticipated_.assign(n, 0.0);
  mechanics_pressure_.assign(n, 0.0);
  fetched_mechanics_pressure_.assign(n, 0.0);
  start_mechanics_pressure_.assign(n, 0.0);
  carter_exposure_.assign(n, 0.0);
  sink_rate_.assign(n, 0.0);
  cubic_pc_.assign(n, -1.0);
}

// Which vertices carry an unknown, and which of those a pressure condition or well holds.
void FlowSolver::build_dofs() {
  const int nv = mesh_.vertex_count();
  std::vector<char> active(nv, options_.leakoff == Leakoff::Darcy ? 1 : 0);
  for (int e = 0; e < edges_.count(); ++e) active[edges_.vertex0[e]] = active[edges_.vertex1[e]] = 1;
  std::vector<int> vertex_dirichlet(nv, -1);
  for (size_t b = 0; b < options_.boundaries.size(); ++b) {
    const FlowBoundary& bc = options_.boundaries[b];
    if (bc.kind != FlowBoundary::Kind::Pressure) continue;
    int touched = 0;
    for (int e : mesh_.curve_groups[bc.curve_group].edges)
      for (int k = 0; k < 2; ++k) {
        int v = mesh_.edge_vertices[2 * e + k];
        if (!active[v]) continue;
        vertex_dirichlet[v] = static_cast<int>(b);
        ++touched;
      }
    if (!touched)
      throw InputError("option -flow_bc_" + bc.curve + ": the curve touches no unknown of the flow (with leakoff " +
                       leakoff_name(options_.leakoff) + " only fracture vertices carry pressure)");
  }
  std::vector<std::vector<int>> well_vertex_lists(options_.wells.size());
  for (size_t w = 0; w < options_.wells.size(); ++w) {
    const FlowWell& well = options_.wells[w];
    std::vector<double> shares;
    well_vertices(well, mesh_, well_vertex_lists[w], shares);
    if (well.borehole) {  // the wall's vertices that meet a fracture (or the matrix) hold the hole's one pressure
      std::vector<int>& wall = well_vertex_lists[w];
      wall.erase(std::remove_if(wall.begin(), wall.end(), [&](int v) { return !active[v]; }), wall.end());
      if (wall.empty())
        throw InputError("option -flow_well_" + well.name + ": no fracture meets the hole's wall, and with leakoff " +
                         leakoff_name(options_.leakoff) + " the matrix carries no flow");
      shares.assign(wall.size(), 1.0 / wall.size());
    }
    well_shares_.push_back(shares);
    for (int v : well_vertex_lists[w]) {
      if (!active[v])
        throw InputError("option -flow_well_" + well.name + ": the well is not on a fracture, and with leakoff " +
                         leakoff_name(options_.leakoff) + " the matrix carries no flow");
      const int held = vertex_dirichlet[v];
      if (held != -1)
        throw InputError("option -flow_well_" + well.name + ": the well sits on a vertex whose pressure " +
                         (held >= 0 ? "-flow_bc_" + options_.boundaries[held].curve
                                    : "-flow_well_" + options_.wells[-2 - held].name) + " already prescribes");
      if (well.kind == FlowWell::Kind::Pressure) vertex_dirichlet[v] = -2 - static_cast<int>(w);
    }
  }
  // The perforations of a shared well are one unknown, numbered at its first vertex; with friction,
  // each keeps its own, and the wellbore pressure is eliminated (perforations.cpp).
  std::vector<int> same_as(nv, -1);
  for (size_t w = 0; w < options_.wells.size(); ++w)
    if (options_.wells[w].shared && options_.wells[w].perforation_friction > 0.0) {
      PerforatedWell perforated;
      perforated.well = static_cast<int>(w);
      for (double share : well_shares_[w]) perforated.rate.push_back(share * options_.wells[w].rate(0.0));
      perforated.conductance.assign(well_shares_[w].size(), 0.0);
      perforated.offset = perforated.conductance;
      perforated_.push_back(perforated);
    } else if (options_.wells[w].shared) {
      const std::vector<int>& points = well_vertex_lists[w];
      for (int v : points) {
        if (same_as[v] != -1)
          throw InputError("option -flow_well_" + options_.wells[w].name + ": a perforation is in two shared wells");
        same_as[v] = points.front();
      }
      well_vertex_lists[w] = {points.front()};
      well_shares_[w] = {1.0};
    }
  dof_of_vertex_.assign(nv, -1);
  for (int v = 0; v < nv; ++v)
    if (active[v] && (same_as[v] == -1 || same_as[v] == v)) {
      dof_of_vertex_[v] = static_cast<int>(vertex_of_dof_.size());
      vertex_of_dof_.push_back(v);
    }
  for (int v = 0; v < nv; ++v)
    if (same_as[v] != -1) dof_of_vertex_[v] = dof_of_vertex_[same_as[v]];
  dof_count_ = static_cast<int>(vertex_of_dof_.size());
  dirichlet_source_.assign(dof_count_, -1);
  for (int d = 0; d < dof_count_; ++d) dirichlet_source_[d] = vertex_dirichlet[vertex_of_dof_[d]];
  for (size_t w = 0; w < options_.wells.size(); ++w) {
    std::vector<int> dofs;
    for (int v : well_vertex_lists[w]) dofs.push_back(v);  // vertices for now; numbered after the partition
    well_dofs_.push_back(dofs);
  }
  for (size_t b = 0; b < options_.boundaries.size(); ++b) {
    const FlowBoundary& bc = options_.boundaries[b];
    if (bc.kind != FlowBoundary::Kind::Flux) continue;
    std::vector<double> weight(nv, 0.0);
    for (int e : mesh_.curve_groups[bc.curve_group].edges) {
      int a = mesh_.edge_vertices[2 * e], c = mesh_.edge_vertices[2 * e + 1];
      double length = std::hypot(mesh_.vertex_x[c] - mesh_.vertex_x[a], mesh_.vertex_y[c] - mesh_.vertex_y[a]);
      weight[a] += 0.5 * length;
      weight[c] += 0.5 * length;
    }
    for (int v = 0; v < nv; ++v)
      if (weight[v] > 0.0 && active[v]) {
        flux_vertex_.push_back(v);
        flux_weight_.push_back(weight[v]);
        flux_condition_.push_back(static_cast<int>(b));
      }
  }
}

void FlowSolver::partition_dofs() {
  int size = 1;
  MPI_Comm_size(comm_, &size);
  std::vector<int> new_of_old(dof_count_);
  std::iota(new_of_old.begin(), new_of_old.end(), 0);
  first_ = 0;
  last_ = dof_count_;
  if (size > 1) {
    std::vector<std::vector<int>> neighbours(dof_count_);
    for (int e = 0; e < mesh_.edge_count(); ++e) {
      int a = dof_of_vertex_[mesh_.edge_vertices[2 * e]], b = dof_of_vertex_[mesh_.edge_vertices[2 * e + 1]];
      if (a < 0 || b < 0) continue;
      neighbours[a].push_back(b);
      neighbours[b].push_back(a);
    }
    PetscInt local = PETSC_DECIDE, global = dof_count_, start = 0;
    HF_PETSC(PetscSplitOwnership(comm_, &local, &global));
    MPI_Scan(&local, &start, 1, MPIU_INT, MPI_SUM, comm_);
    start -= local;
    PetscInt *row_start = nullptr, *columns = nullptr, nonzeros = 0;
    for (PetscInt d = start; d < start + local; ++d) nonzeros += neighbours[d].size();
    HF_PETSC(PetscMalloc1(local + 1, &row_start));
    HF_PETSC(PetscMalloc1(std::max<PetscInt>(nonzeros, 1), &columns));
    row_start[0] = 0;
    for (PetscInt d = start, k = 0; d < start + local; ++d) {
      for (int n : neighbours[d]) columns[k++] = n;
      row_start[d - start + 1] = k;
    }
    Mat adjacency;  // owns row_start and columns
    HF_PETSC(MatCreateMPIAdj(comm_, local, global, row_start, columns, nullptr, &adjacency));
    MatPartitioning partitioning;
    HF_PETSC(MatPartitioningCreate(comm_, &partitioning));
    HF_PETSC(MatPartitioningSetAdjacency(partitioning, adjacency));
#if defined(PETSC_HAVE_PTSCOTCH)
    HF_PETSC(MatPartitioningSetType(partitioning, MATPARTITIONINGPTSCOTCH));
#endif
    HF_PETSC(PetscObjectSetOptionsPrefix(reinterpret_cast<PetscObject>(partitioning), "flow_"));
    HF_PETSC(MatPartitioningSetFromOptions(partitioning));
    IS owner, numbering, gathered;
    HF_PETSC(MatPartitioningApply(partitioning, &owner));
    HF_PETSC(ISPartitioningToNumbering(owner, &numbering));
    std::vector<PetscInt> counts(size);
    HF_PETSC(ISPartitioningCount(owner, size, counts.data()));
    HF_PETSC(ISAllGather(numbering, &gathered));
    const PetscInt* index = nullptr;
    HF_PETSC(ISGetIndices(gathered, &index));
    for (int d = 0; d < dof_count_; ++d) new_of_old[d] = static_cast<int>(index[d]);
    HF_PETSC(ISRestoreIndices(gathered, &index));
    first_ = 0;
    for (int r = 0; r < rank_; ++r) first_ += static_cast<int>(counts[r]);
    last_ = first_ + static_cast<int>(counts[rank_]);
    ISDestroy(&gathered);
    ISDestroy(&numbering);
    ISDestroy(&owner);
    MatPartitioningDestroy(&partitioning);
    MatDestroy(&adjacency);
  }
  std::vector<int> vertex_of_dof(dof_count_), dirichlet(dof_count_);
  for (int d = 0; d < dof_count_; ++d) {
    vertex_of_dof[new_of_old[d]] = vertex_of_dof_[d];
    dirichlet[new_of_old[d]] = dirichlet_source_[d];
  }
  vertex_of_dof_ = std::move(vertex_of_dof);
  dirichlet_source_ = std::move(dirichlet);
  for (int& d : dof_of_vertex_)  // every vertex, the perforations of a shared well with their one unknown
    if (d >= 0) d = new_of_old[d];
  for (auto& dofs : well_dofs_)
    for (int& v : dofs) v = dof_of_vertex_[v];
  for (size_t w = 0; w < options_.wells.size(); ++w)
    if (options_.wells[w].borehole) {
      const double area = options_.wells[w].hole_area;
      boreholes_.push_back({static_cast<int>(w), well_dofs_[w].front(), area, area, 0.0});
    }
}

void FlowSolver::build_element_lists() {
  auto owned = [&](int vertex) {
    int d = dof_of_vertex_[vertex];
    return d >= first_ && d < last_;
  };
  auto dirichlet = [&](int vertex) { return dof_of_vertex_[vertex] >= 0 && dirichlet_source_[dof_of_vertex_[vertex]] != -1; };
  std::vector<char> fracture_vertex(mesh_.vertex_count(), 0);
  for (int e = 0; e < edges_.count(); ++e) {
    fracture_vertex[edges_.vertex0[e]] = fracture_vertex[edges_.vertex1[e]] = 1;
    if (owned(edges_.vertex0[e]) || owned(edges_.vertex1[e])) local_edges_.push_back(e);
  }
  if (options_.leakoff == Leakoff::Darcy)
    for (int t = 0; t < mesh_.triangle_count(); ++t) {
      const int* v = &mesh_.triangle_vertices[3 * t];
      if (owned(v[0]) || owned(v[1]) || owned(v[2])) local_triangles_.push_back(t);
      if (dirichlet(v[0]) || dirichlet(v[1]) || dirichlet(v[2])) dirichlet_triangles_.push_back(t);
      if (fracture_vertex[v[0]] || fracture_vertex[v[1]] || fracture_vertex[v[2]]) fracture_triangles_.push_back(t);
    }
}

void FlowSolver::create_petsc_objects() {
  const int local = last_ - first_;
  std::vector<PetscInt> diagonal(local, 1), off_diagonal(local, 0);
  std::vector<std::pair<int, int>> pattern;
  auto couple = [&](int va, int vb) {
    int a = dof_of_vertex_[va], b = dof_of_vertex_[vb];
    if (a < 0 || b < 0) return;
    for (int k = 0; k < 2; ++k, std::swap(a, b)) {
      if (a < first_ || a >= last_) continue;
      (b >= first_ && b < last_ ? diagonal : off_diagonal)[a - first_]++;
      pattern.emplace_back(a, b);
    }
  };
  // Every mesh edge between two unknowns is in the pattern, so a fracture that opens later never reallocates.
  for (int e = 0; e < mesh_.edge_count(); ++e) couple(mesh_.edge_vertices[2 * e], mesh_.edge_vertices[2 * e + 1]);
  for (const PerforatedWell& p : perforated_)  // every pair of perforations of a well with friction
    for (int a : well_dofs_[p.well])
      for (int b : well_dofs_[p.well])
        if (a != b && a >= first_ && a < last_) {
          (b >= first_ && b < last_ ? diagonal : off_diagonal)[a - first_]++;
          pattern.emplace_back(a, b);
        }
  HF_PETSC(MatCreate(comm_, &operator_));
  HF_PETSC(MatSetSizes(operator_, local, local, dof_count_, dof_count_));
  HF_PETSC(MatSetType(operator_, MATAIJ));
  HF_PETSC(MatSeqAIJSetPreallocation(operator_, 0, diagonal.data()));
  HF_PETSC(MatMPIAIJSetPreallocation(operator_, 0, diagonal.data(), 0, off_diagonal.data()));
  HF_PETSC(MatSetOption(operator_, MAT_SYMMETRIC, PETSC_TRUE));
  HF_PETSC(MatSetOption(operator_, MAT_SYMMETRY_ETERNAL, PETSC_TRUE));
  for (int d = first_; d < last_; ++d) HF_PETSC(MatSetValue(operator_, d, d, 0.0, ADD_VALUES));
  for (const auto& [a, b] : pattern) HF_PETSC(MatSetValue(operator_, a, b, 0.0, ADD_VALUES));
  HF_PETSC(MatAssemblyBegin(operator_, MAT_FINAL_ASSEMBLY));
  HF_PETSC(MatAssemblyEnd(operator_, MAT_FINAL_ASSEMBLY));
  HF_PETSC(MatSetOption(operator_, MAT_NEW_NONZERO_LOCATION_ERR, PETSC_TRUE));
  HF_PETSC(MatDuplicate(operator_, MAT_DO_NOT_COPY_VALUES, &jacobian_));
  HF_PETSC(MatCreateVecs(operator_, &solution_, &storage_));
  HF_PETSC(VecDuplicate(solution_, &work_));
  HF_PETSC(VecScatterCreateToAll(solution_, &to_all_, &pressure_all_));

  events_ = log_events();
  first_dt_ = options_.dt > 0.0 ? options_.dt : t_end_ / 100.0;
  matrix_storage_.assign(dof_count_, 0.0);
  gravity_source_.assign(dof_count_, 0.0);
  fracture_storage_.assign(dof_count_, 0.0);
  regularised_.assign(dof_count_, 0.0);
  sources_.assign(dof_count_, 0.0);
  if (cavitation_on())
    cavitating_.assign(dof_count_, 0), vapour_.assign(dof_count_, 0.0), vapour_rate_ = vapour_,
        penalty_boost_.assign(dof_count_, 1.0);
  leakoff_vertex_.assign(dof_count_, 0.0);
  dirichlet_inflow_.assign(dof_count_, 0.0);
  edge_open_.assign(edges_.count(), 0);
  edge_open_now_.assign(edges_.count(), 0);
  assembled_aperture_.assign(edges_.count(), -1.0);
  build_matrix_terms();
  update_apertures(0.0);
  std::copy(aperture_.begin(), aperture_.end(), aperture_old_.begin());
  set_initial_pressure();
  create_time_stepper();
}

void FlowSolver::set_initial_pressure() {
  PetscScalar* p = nullptr;
  HF_PETSC(VecGetArray(solution_, &p));
  for (int d = first_; d < last_; ++d) {
    int v = vertex_of_dof_[d];
    p[d - first_] = dirichlet_source_[d] != -1 ? dirichlet_value(d, 0.0)
                                               : options_.initial_pressure(mesh_.vertex_x[v], mesh_.vertex_y[v], 0.0);
  }
  HF_PETSC(VecRestoreArray(solution_, &p));
  gather_pressure();
  pressure_old_ = pressure_;
  for (PerforatedWell& well : perforated_) well.pressure = pressure_[well_dofs_[well.well].front()];
  sink_fraction_.assign(dof_count_, 1.0);
  formation_pressure_.resize(dof_count_);
  for (int d = 0; d < dof_count_; ++d) {
    const int v = vertex_of_dof_[d];
    formation_pressure_[d] = options_.initial_pressure(mesh_.vertex_x[v], mesh_.vertex_y[v], 0.0);
  }
}

void FlowSolver::create_time_stepper() {
  HF_PETSC(TSCreate(comm_, &ts_));
  HF_PETSC(TSSetOptionsPrefix(ts_, "flow_"));
  HF_PETSC(TSSetApplicationContext(ts_, this));
  HF_PETSC(TSSetProblemType(ts_, TS_LINEAR));
  HF_PETSC(TSSetType(ts_, TSBEULER));
  HF_PETSC(TSSetIFunction(ts_, nullptr, flow_ifunction, this));
  HF_PETSC(TSSetIJacobian(ts_, jacobian_, jacobian_, flow_ijacobian, this));
  HF_PETSC(TSSetPreStage(ts_, flow_prestage));
  HF_PETSC(TSSetTime(ts_, 0.0));
  HF_PETSC(TSSetTimeStep(ts_, first_dt_));
  HF_PETSC(TSSetMaxTime(ts_, t_end_));
  HF_PETSC(TSSetMaxSteps(ts_, PETSC_MAX_INT));
  HF_PETSC(TSSetExactFinalTime(ts_, TS_EXACTFINALTIME_MATCHSTEP));
  HF_PETSC(TSSetErrorIfStepFails(ts_, PETSC_FALSE));
  SNES snes;
  KSP ksp;
  PC pc;
  HF_PETSC(TSGetSNES(ts_, &snes));
  HF_PETSC(SNESGetKSP(snes, &ksp));
  HF_PETSC(KSPSetType(ksp, KSPCG));
  HF_PETSC(KSPSetNormType(ksp, KSP_NORM_UNPRECONDITIONED));
  HF_PETSC(KSPSetTolerances(ksp, 1e-10, 1e-50, PETSC_DEFAULT, 1000));
  HF_PETSC(KSPGetPC(ksp, &pc));
#if defined(PETSC_HAVE_HYPRE)
  HF_PETSC(PCSetType(pc, PCHYPRE));
#else
  HF_PETSC(PCSetType(pc, PCGAMG));
#endif
  TSAdapt adapt;  // a fixed step unless the user asks for adaptivity (-flow_ts_adapt_type basic)
  HF_PETSC(TSGetAdapt(ts_, &adapt));
  HF_PETSC(TSAdaptSetType(adapt, TSADAPTNONE));
  HF_PETSC(TSSetFromOptions(ts_));
  HF_PETSC(TSSetSolution(ts_, solution_));
  HF_PETSC(TSSetUp(ts_));
  if (cavitation_on() && !one_step_scheme())
    throw InputError("option -flow_cavitation_pressure needs a one-step scheme (-flow_ts_type beuler or cn): each "
                     "step is solved again when the cavitating set changes, and bdf keeps earlier steps");
}

PetscErrorCode flow_prestage(TS ts, PetscReal stage_time) {
  void* context = nullptr;
  PetscFunctionBeginUser;
  PetscCall(TSGetApplicationContext(ts, &context));
  auto* flow = static_cast<FlowSolver*>(context);
  try {
    flow->update_apertures(stage_time);
  } catch (const std::exception& e) {
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "%s", e.what());
  }
  // Keep the preconditioner while the time step and the fracture conductances move little. SNES owns
  // the decision (its lag overrides the KSP's reuse flag): -2 rebuilds once, -1 keeps.
  PetscReal dt = 0.0;
  PetscCall(TSGetTimeStep(ts, &dt));
  double change = flow->dt_pc_ > 0.0 ? std::abs(dt - flow->dt_pc_) / flow->dt_pc_ : 1.0;
  for (size_t e = 0; e < flow->aperture_.size() && change <= flow->options_.reuse_pc_tolerance; ++e) {
    const double cubic = std::pow(flow->aperture_[e], 3), before = flow->cubic_pc_[e];
    if (cubic != before) change = std::max(change, std::abs(cubic - before) / std::max(before, 1e-300));
  }
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &change, 1, MPI_DOUBLE, MPI_MAX, flow->comm_));
  const bool rebuild = change > flow->options_.reuse_pc_tolerance;
  SNES snes;
  PetscCall(TSGetSNES(ts, &snes));
  PetscCall(SNESSetLagPreconditioner(snes, rebuild ? -2 : -1));
  if (rebuild) {
    flow->pc_source_.pending = true;
    flow->dt_pc_ = dt;
    for (size_t e = 0; e < flow->aperture_.size(); ++e) flow->cubic_pc_[e] = std::pow(flow->aperture_[e], 3);
    flow->pc_setups_++;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// F = S dp/dt + A p - rhs(t): S the storage, A the conductance with Dirichlet rows lifted.
PetscErrorCode flow_ifunction(TS, PetscReal t, Vec pressure, Vec rate, Vec residual, void* context) {
  auto* flow = static_cast<FlowSolver*>(context);
  PetscFunctionBeginUser;
  PetscCall(VecPointwiseMult(residual, flow->storage_, rate));
  PetscCall(MatMultAdd(flow->operator_, pressure, residual, residual));
  try {
    flow->assemble_rhs(t, flow->work_);
  } catch (const std::exception& e) {
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "%s", e.what());
  }
  PetscCall(VecAXPY(residual, -1.0, flow->work_));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode flow_ijacobian(TS, PetscReal, Vec, Vec, PetscReal shift, Mat, Mat jacobian, void* context) {
  auto* flow = static_cast<FlowSolver*>(context);
  PetscFunctionBeginUser;
  if (flow->pc_source_.pending) {
    FlowSolver::PreconditionerSource& source = flow->pc_source_;
    source = {flow->aperture_, flow->compliance_, flow->dirichlet_scale_, shift, false, flow->hole_volumes(),
              flow->perforation_conductances()};
  }
  PetscCall(MatCopy(flow->operator_, jacobian, SAME_NONZERO_PATTERN));
  PetscCall(VecCopy(flow->storage_, flow->work_));
  PetscCall(VecScale(flow->work_, shift));
  PetscCall(MatDiagonalSet(jacobian, flow->work_, ADD_VALUES));
  PetscFunctionReturn(PETSC_SUCCESS);
}

void FlowSolver::gather_pressure() {
  HF_PETSC(VecScatterBegin(to_all_, solution_, pressure_all_, INSERT_VALUES, SCATTER_FORWARD));
  HF_PETSC(VecScatterEnd(to_all_, solution_, pressure_all_, INSERT_VALUES, SCATTER_FORWARD));
  const PetscScalar* p = nullptr;
  HF_PETSC(VecGetArrayRead(pressure_all_, &p));
  pressure_.assign(p, p + dof_count_);
  HF_PETSC(VecRestoreArrayRead(pressure_all_, &p));
}

void FlowSolver::set_time_step(double dt) { HF_PETSC(TSSetTimeStep(ts_, dt)); }

void FlowSolver::mechanics_followed() {
  if (!poro_storage_.empty()) poro_mechanics_pressure_ = pressure_;
  for (int e = 0; e < edges_.count(); ++e)
    mechanics_pressure_[e] =
        0.5 * (pressure_[dof_of_vertex_[edges_.vertex0[e]]] + pressure_[dof_of_vertex_[edges_.vertex1[e]]]);
}

void FlowSolver::save_checkpoint() { save_state(checkpoint_); }

void FlowSolver::restore_checkpoint() {
  if (!checkpoint_.solution) throw Error("restore_checkpoint: no checkpoint was saved");
  restore_state(checkpoint_);
}

void FlowSolver::save_state(Checkpoint& c) {
  if (!c.solution) HF_PETSC(VecDuplicate(solution_, &c.solution));
  HF_PETSC(VecCopy(solution_, c.solution));
  PetscReal ts_dt = 0.0;
  HF_PETSC(TSGetTimeStep(ts_, &ts_dt));
  c.ts_dt = ts_dt;
  c.time = time_, c.last_dt = last_dt_, c.step_start = step_start_, c.steps = steps_, c.volumes = volumes_;
  c.pressure = pressure_, c.pressure_old = pressure_old_, c.aperture = aperture_, c.aperture_old = aperture_old_;
  c.anticipated = anticipated_, c.carter_exposure = carter_exposure_, c.open = edge_open_, c.open_now = edge_open_now_,
  c.fetched_compliance = fetched_compliance_, c.fetched = fetched_mechanics_pressure_;
  c.strain_fetched = strain_fetched_, c.poro_fetched_pressure = poro_fetched_pressure_;
  c.perforated = perforated_;
  c.boreholes = boreholes_;
  c.vapour = vapour_;
}

void FlowSolver::restore_state(const Checkpoint& c) {
  HF_PETSC(VecCopy(c.solution, solution_));
  time_ = c.time, last_dt_ = c.last_dt, step_start_ = c.step_start, steps_ = c.steps, volumes_ = c.volumes;
  pressure_ = c.pressure, pressure_old_ = c.pressure_old, aperture_ = c.aperture, aperture_old_ = c.aperture_old;
  anticipated_ = c.anticipated, carter_exposure_ = c.carter_exposure, edge_open_ = c.open, edge_open_now_ = c.open_now,
  fetched_compliance_ = c.fetched_compliance, fetched_mechanics_pressure_ = c.fetched;
  strain_fetched_ = c.strain_fetched, poro_fetched_pressure_ = c.poro_fetched_pressure;
  perforated_ = c.perforated;
  boreholes_ = c.boreholes;
  vapour_ = c.vapour;
  operator_terms_moved_ = true;  // the wells and the cavitating set may differ from what is assembled
  HF_PETSC(TSSetTime(ts_, time_));
  HF_PETSC(TSSetStepNumber(ts_, steps_));
  HF_PETSC(TSSetConvergedReason(ts_, TS_CONVERGED_ITERATING));  // it may have reached its end time before
  HF_PETSC(TSSetTimeStep(ts_, c.ts_dt));  // not the clipped last step of the pass that went before
}

void FlowSolver::check_well_posed() const {
  if (!closed_and_fed_.empty()) throw InputError(closed_and_fed_);
}

bool FlowSolver::finished() const { return time_ >= t_end_ * (1.0 - 1e-12); }

void FlowSolver::step() {
  if (finished()) return;
  check_well_posed();
  const bool driven_sinks = (options_.leakoff == Leakoff::Uniform || options_.leakoff == Leakoff::Carter) &&
                            one_step_scheme();
  if (driven_sinks) std::fill(sink_fraction_.begin(), sink_fraction_.end(), 1.0);
  if (driven_sinks || cavitation_on()) save_state(step_start_state_);
  begin_and_solve();
  if (driven_sinks) settle_sinks();
  if (cavitation_on()) settle_cavitation();
  account_step(step_start_, time_);
}

void FlowSolver::begin_and_solve() {
  PetscReal dt = 0.0;
  HF_PETSC(TSGetTimeStep(ts_, &dt));
  const double limit = stop_time_ > time_ * (1.0 + 1e-12) ? std::min(stop_time_, t_end_) : t_end_;
  if (time_ + dt > limit * (1.0 - 1e-12)) HF_PETSC(TSSetTimeStep(ts_, limit - time_));
  step_start_ = time_;
  linearise_perforations();
  pressure_old_ = pressure_;
  std::copy(aperture_.begin(), aperture_.end(), aperture_old_.begin());
  for (Borehole& b : boreholes_) b.volume_old = b.volume;
  start_mechanics_pressure_ = fetched_mechanics_pressure_;
  if (!poro_storage_.empty()) strain_old_ = strain_fetched_, poro_start_pressure_ = poro_fetched_pressure_;
  solve_step();
}

// A linear complementarity problem per step: at every vertex with a sink, p >= p_formation, and the
// sink is cut below its full value only where p = p_formation. The step is solved with every sink
// full; each vertex that this leaves below the formation pressure is held there: the pressure is
// affine in the sinks, so one more solve per held vertex gives its response, a small dense problem
// the fractions, and a last solve the step with them.
void FlowSolver::settle_sinks() {
  constexpr size_t most_held = 64;  // beyond, the rest are switched off without their responses
  const std::vector<double> base = pressure_;
  std::vector<double> predicted = base;
  std::vector<int> held;
  std::vector<std::vector<double>> rise;  // per held vertex: the pressure rise, per dof, without its sink
  for (int round = 0; round < 16; ++round) {
    const std::vector<int> fresh = undriven_sinks(predicted, held);
    if (fresh.empty()) break;
    for (int d : fresh) {
      if (held.size() == most_held) {
        sink_fraction_[d] = 0.0;
        continue;
      }
      rise.push_back(response_without_sink(d, base));
      held.push_back(d);
    }
    hold_at_formation(held, rise, base, predicted);
  }
  if (held.empty()) return;
  restore_state(step_start_state_);
  begin_and_solve();
}

void FlowSolver::solve_step() {
  HF_PETSC(TSStep(ts_));
  SNES snes;
  SNESConvergedReason reason;
  TSConvergedReason ts_reason;
  PetscInt iterations = 0;
  HF_PETSC(TSGetSNES(ts_, &snes));
  HF_PETSC(SNESGetConvergedReason(snes, &reason));
  HF_PETSC(TSGetConvergedReason(ts_, &ts_reason));
  HF_PETSC(SNESGetLinearSolveIterations(snes, &iterations));
  linear_iterations_ += iterations;
  PetscReal t = 0.0;
  HF_PETSC(TSGetTime(ts_, &t));
  if (reason < 0 || ts_reason < 0)
    throw InstabilityError("flow step " + std::to_string(steps_ + 1) + " at t = " + format_number(time_) +
                           " s: the linear solve failed (" + SNESConvergedReasons[reason] +
                           "); try -flow_pc_type lu -flow_pc_factor_mat_solver_type mumps or a smaller -flow_dt");
  last_dt_ = t - time_;
  time_ = t;
  ++steps_;
  gather_pressure();
  for (int d = 0; d < dof_count_; ++d)
    if (!std::isfinite(pressure_[d]))
      throw InstabilityError("flow step " + std::to_string(steps_) + " at t = " + format_number(time_) +
                             " s: the pressure at vertex " + std::to_string(vertex_of_dof_[d]) + " is not finite; "
                             "try a smaller -flow_dt, -flow_ts_type beuler or -flow_min_aperture");
}

double FlowSolver::vertex_pressure(int vertex) const { return pressure_[dof_of_vertex_[vertex]]; }

}  // namespace hydrofrac
