// The flow solve's PETSc objects, the TS and its callbacks, one step, and the saved states a step or
// a fixed-point pass is solved again from.
#include "hydrofrac/flow/solver.hpp"

#include <petscksp.h>

#include <algorithm>
#include <cmath>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/core/solvers.hpp"
#include "hydrofrac/flow/boreholes.hpp"
#include "hydrofrac/flow/cavitation.hpp"
#include "hydrofrac/flow/leakoff.hpp"
#include "hydrofrac/flow/perforations.hpp"

namespace hydrofrac {

PetscErrorCode flow_ifunction(TS, PetscReal, Vec, Vec, Vec, void*);
PetscErrorCode flow_ijacobian(TS, PetscReal, Vec, Vec, PetscReal, Mat, Mat, void*);
PetscErrorCode flow_prestage(TS, PetscReal);
PetscErrorCode flow_ksp_converged(KSP, PetscInt, PetscReal, KSPConvergedReason*, void*);
PetscErrorCode flow_snes_converged(SNES, PetscInt, PetscReal, PetscReal, PetscReal, SNESConvergedReason*, void*);

FlowSolver::~FlowSolver() { (void)destroy_petsc_objects(); }  // a destructor does not throw

PetscErrorCode FlowSolver::destroy_petsc_objects() {
  PetscFunctionBeginUser;
  PetscCall(TSDestroy(&ts_));
  if (default_convergence_) PetscCall(KSPConvergedDefaultDestroy(default_convergence_));
  default_convergence_ = nullptr;
  PetscCall(MatDestroy(&operator_));
  PetscCall(MatDestroy(&jacobian_));
  PetscCall(VecDestroy(&solution_));
  PetscCall(VecDestroy(&storage_));
  PetscCall(VecDestroy(&work_));
  PetscCall(VecDestroy(&residual_work_[0]));
  PetscCall(VecDestroy(&residual_work_[1]));
  PetscCall(VecDestroy(&pressure_all_));
  PetscCall(VecScatterDestroy(&to_all_));
  for (Checkpoint& c : saved_) PetscCall(VecDestroy(&c.solution));
  PetscFunctionReturn(PETSC_SUCCESS);
}

void FlowSolver::set_aperture_source(const ApertureSource* source) {
  aperture_source_ = source ? source : scene_aperture_.get();
  deformable_fractures_ = aperture_source_ != scene_aperture_.get();
  update_apertures(time_);
  std::copy(aperture_.begin(), aperture_.end(), aperture_old_.begin());
  for (FlowFeature* feature : features_) feature->restart_accounting();
  fracture_fluid_start_ = 0.0;  // the fluid the fractures hold when the bookkeeping starts
  for (int e = 0; e < edges_.count(); ++e) fracture_fluid_start_ += edges_.length[e] * aperture_[e];
}

void FlowSolver::set_fracture_storage(std::vector<double> storage) {
  if (!storage.empty() && storage.size() != static_cast<size_t>(edges_.count()))
    throw Error("set_fracture_storage: one value per fracture edge is needed");
  split_fracture_storage_ = std::move(storage);
  if (split_fracture_storage_.empty()) std::fill(anticipated_.begin(), anticipated_.end(), 0.0);
  operator_dirty_ = true;
  assemble_operator();
}

void FlowSolver::create_petsc_objects() {
  create_operator();
  HF_PETSC(MatCreateVecs(operator_, &solution_, &storage_));
  HF_PETSC(VecDuplicate(solution_, &work_));
  HF_PETSC(VecDuplicate(solution_, &residual_work_[0]));
  HF_PETSC(VecDuplicate(solution_, &residual_work_[1]));
  HF_PETSC(VecScatterCreateToAll(solution_, &to_all_, &pressure_all_));
  events_ = log_events();
  first_dt_ = options_.dt > 0.0 ? options_.dt : t_end_ / 100.0;
  for (auto* v : {&matrix_storage_, &gravity_source_, &fracture_storage_, &regularised_, &sources_, &leakoff_vertex_,
                  &dirichlet_inflow_})
    v->assign(dof_count_, 0.0);
  edge_open_.assign(edges_.count(), 0);
  edge_open_now_.assign(edges_.count(), 0);
  assembled_aperture_.assign(edges_.count(), -1.0);
  build_matrix_terms();
  update_apertures(0.0);
  std::copy(aperture_.begin(), aperture_.end(), aperture_old_.begin());
  set_initial_pressure();
  create_time_stepper();
}

// Every mesh edge between two unknowns is in the pattern, so a fracture that opens later never
// reallocates; so are the pairs the features couple.
void FlowSolver::create_operator() {
  const int local = last_ - first_;
  std::vector<PetscInt> diagonal(local, 1), off_diagonal(local, 0);
  std::vector<std::pair<int, int>> pairs, pattern;
  for (int e = 0; e < mesh_.edge_count(); ++e) {
    const int a = dof_of_vertex_[mesh_.edge_vertices[2 * e]], b = dof_of_vertex_[mesh_.edge_vertices[2 * e + 1]];
    if (a >= 0 && b >= 0) pairs.emplace_back(a, b), pairs.emplace_back(b, a);
  }
  for (const FlowFeature* feature : features_) feature->couple_dofs(pairs);
  for (const auto& [a, b] : pairs) {
    if (a < first_ || a >= last_) continue;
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
  for (FlowFeature* feature : features_) feature->start();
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
  configure_linear_solver();
  TSAdapt adapt;  // a fixed step unless the user asks for adaptivity (-flow_ts_adapt_type basic)
  HF_PETSC(TSGetAdapt(ts_, &adapt));
  HF_PETSC(TSAdaptSetType(adapt, TSADAPTNONE));
  HF_PETSC(TSSetFromOptions(ts_));
  configure_refinement();
  HF_PETSC(TSSetSolution(ts_, solution_));
  HF_PETSC(TSSetUp(ts_));
  theta_ = flux_weight();
  one_step_ = one_step_scheme();
  if (cavitation_ && !one_step_)
    throw InputError("option -flow_cavitation_pressure needs a one-step scheme (-flow_ts_type beuler or cn): each "
                     "step is solved again when the cavitating set changes, and bdf keeps earlier steps");
}

void FlowSolver::configure_linear_solver() {
  SNES snes;
  KSP ksp;
  PC pc;
  HF_PETSC(TSGetSNES(ts_, &snes));
  HF_PETSC(SNESGetKSP(snes, &ksp));
  HF_PETSC(KSPSetType(ksp, KSPCG));
  HF_PETSC(KSPSetNormType(ksp, KSP_NORM_UNPRECONDITIONED));
  // rtol is relative to the step's first residual, which a coupling step where a broken element joins
  // the fracture makes 1e4 times the injection rate or more: at 1e-10 one such step of the shale scene
  // left 6.5e-8 m2 (2e-7 of the volume pumped) unbalanced, at 1e-12 still 9e-10 m2. So the test also
  // asks for what the mass balance can afford (flow_ksp_converged); rtol is left to the pressure.
  HF_PETSC(KSPSetTolerances(ksp, 1e-10, 1e-50, PETSC_DEFAULT, 1000));
  double rate = 0.0;  // the largest total rate the wells pump, m2/s
  for (const FlowWell& well : options_.wells)
    if (well.kind == FlowWell::Kind::Rate) {
      double largest = 0.0;
      for (double q : well.schedule_rate) largest = std::max(largest, std::abs(q));
      rate += largest;
    }
  pumped_rate_ = rate;
  mass_residual_ = kMassShare * rate;
  HF_PETSC(KSPConvergedDefaultCreate(&default_convergence_));
  HF_PETSC(KSPSetConvergenceTest(ksp, flow_ksp_converged, this, nullptr));
  HF_PETSC(KSPGetPC(ksp, &pc));
  set_default_amg(pc, has_matrix_flow() ? AmgOperator::Continuum : AmgOperator::FractureNetwork);
}

// The system is linear, but one solve from the step's start leaves eps |J| |dp| in the residual, and a
// step where a dry part joins moves the pressure by its whole value (the KGD at 100 x its rate: 3e7 m2/s
// at the start, 7.7e-9 after the solve, 2.7e-8 of the pumped volume unbalanced). Unless the user chose a
// SNES, Newton with full steps refines such a step (flow_snes_converged): 1.1e-10 after the second pass.
void FlowSolver::configure_refinement() {
  SNES snes;
  PetscBool linear_only;
  HF_PETSC(TSGetSNES(ts_, &snes));
  HF_PETSC(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(snes), SNESKSPONLY, &linear_only));
  if (!linear_only) return;  // -flow_snes_type of the user's
  SNESLineSearch line_search;
  HF_PETSC(SNESSetType(snes, SNESNEWTONLS));
  HF_PETSC(SNESGetLineSearch(snes, &line_search));
  HF_PETSC(SNESLineSearchSetType(line_search, SNESLINESEARCHBASIC));
  HF_PETSC(SNESSetConvergenceTest(snes, flow_snes_converged, this, nullptr));
}

// After a pass the step is done unless its linear solve stopped at the round-off of a large first residual
// short of the mass-balance target (flow_ksp_converged), and another pass still gains (no gain: the
// rounding of the pressures themselves).
PetscErrorCode flow_snes_converged(SNES snes, PetscInt pass, PetscReal, PetscReal, PetscReal residual,
                                   SNESConvergedReason* reason, void* context) {
  auto* flow = static_cast<FlowSolver*>(context);
  PetscFunctionBeginUser;
  *reason = SNES_CONVERGED_ITERATING;
  bool refine = pass > 0 && flow->short_of_target_ && residual < 0.5 * flow->pass_residual_ &&
                pass < FlowSolver::kRefinementPasses;
  if (refine) {  // the new step's F itself
    Vec function;
    PetscCall(SNESGetFunction(snes, &function, nullptr, nullptr));
    PetscCall(flow->unbalanced_rate(function, refine));
  }
  if (pass > 0 ? !refine : residual == 0.0) *reason = SNES_CONVERGED_FNORM_ABS;
  flow->pass_residual_ = residual;
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Where no well pumps at a given rate (pressure conditions and wells only), the balance's own measure
// sets the target: what the run has moved so far, per second. A step then leaves below kMassShare of
// its share of the balance unbalanced. The first step, with nothing moved, goes to round-off.
void FlowSolver::update_mass_target() {
  if (pumped_rate_ > 0.0 || time_ <= 0.0) return;
  mass_residual_ = kMassShare * balance_scale(volumes_) / time_;
}

// PETSc's test (rtol of the first residual), and then what the step leaves unbalanced, dt |sum r| over
// the rows no condition holds (the linear residual r is minus the new step's F, a volume rate per
// unknown), below kMassShare of what the wells pump in the step. Below 1e-15 of the first residual
// the solve stops in any case (round-off).
PetscErrorCode flow_ksp_converged(KSP ksp, PetscInt iteration, PetscReal norm, KSPConvergedReason* reason,
                                  void* context) {
  auto* flow = static_cast<FlowSolver*>(context);
  PetscFunctionBeginUser;
  PetscCall(KSPConvergedDefault(ksp, iteration, norm, reason, flow->default_convergence_));
  if (iteration == 0) flow->first_residual_ = norm;
  if (*reason <= 0) PetscFunctionReturn(PETSC_SUCCESS);
  bool short_of_target = flow->mass_residual_ <= 0.0;  // nothing to measure by: round-off
  if (!short_of_target) {
    Vec residual;
    PetscCall(KSPBuildResidual(ksp, flow->residual_work_[0], flow->residual_work_[1], &residual));
    PetscCall(flow->unbalanced_rate(residual, short_of_target));
  }
  if (short_of_target && norm > 1e-15 * flow->first_residual_) *reason = KSP_CONVERGED_ITERATING;
  else flow->short_of_target_ = short_of_target && flow->mass_residual_ > 0.0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Whether |sum| of a residual's free rows (m2/s) exceeds the mass-balance target.
PetscErrorCode FlowSolver::unbalanced_rate(Vec residual, bool& above_target) const {
  PetscFunctionBeginUser;
  const PetscScalar* r = nullptr;
  double sum = 0.0;
  PetscCall(VecGetArrayRead(residual, &r));
  for (int d = first_; d < last_; ++d)
    if (dirichlet_source_[d] == -1) sum += r[d - first_];
  PetscCall(VecRestoreArrayRead(residual, &r));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &sum, 1, MPI_DOUBLE, MPI_SUM, comm_));
  above_target = std::abs(sum) > mass_residual_;
  PetscFunctionReturn(PETSC_SUCCESS);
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

// F = S dp/dt + A p - rhs(t): S the storage, A the conductance with Dirichlet rows lifted (its fracture
// edges in flux form).
PetscErrorCode flow_ifunction(TS, PetscReal t, Vec pressure, Vec rate, Vec residual, void* context) {
  auto* flow = static_cast<FlowSolver*>(context);
  PetscFunctionBeginUser;
  PetscCall(VecPointwiseMult(residual, flow->storage_, rate));
  PetscCall(MatMultAdd(flow->operator_, pressure, residual, residual));
  try {
    flow->add_fracture_fluxes(t, pressure, residual);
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
    flow->pc_source_ = {flow->aperture_, flow->split_fracture_storage_, flow->dirichlet_scale_, shift, false};
    for (FlowFeature* feature : flow->features_) feature->remember_preconditioner_terms();
  }
  PetscCall(MatCopy(flow->operator_, jacobian, SAME_NONZERO_PATTERN));
  try {
    flow->add_fracture_jacobian(jacobian);  // before the storage, as an assembled row would sum them
  } catch (const std::exception& e) {
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "%s", e.what());
  }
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

void FlowSolver::save_checkpoint() { save_state(kCouplingPass); }

void FlowSolver::restore_checkpoint() {
  if (!saved_[kCouplingPass].solution) throw Error("restore_checkpoint: no checkpoint was saved");
  restore_state(kCouplingPass);
}

void FlowSolver::save_state(StateSlot slot) {
  Checkpoint& c = saved_[slot];
  if (!c.solution) HF_PETSC(VecDuplicate(solution_, &c.solution));
  HF_PETSC(VecCopy(solution_, c.solution));
  PetscReal ts_dt = 0.0;
  HF_PETSC(TSGetTimeStep(ts_, &ts_dt));
  c.ts_dt = ts_dt;
  c.time = time_, c.last_dt = last_dt_, c.step_start = step_start_, c.steps = steps_, c.volumes = volumes_;
  c.pressure = pressure_, c.pressure_old = pressure_old_, c.aperture = aperture_, c.aperture_old = aperture_old_;
  c.anticipated = anticipated_, c.open = edge_open_, c.open_now = edge_open_now_;
  c.strain_fetched = strain_fetched_;
  if (split_) split_->save_state(slot);
  for (FlowFeature* feature : features_) feature->save_state(slot);
}

void FlowSolver::restore_state(StateSlot slot) {
  const Checkpoint& c = saved_[slot];
  HF_PETSC(VecCopy(c.solution, solution_));
  time_ = c.time, last_dt_ = c.last_dt, step_start_ = c.step_start, steps_ = c.steps, volumes_ = c.volumes;
  pressure_ = c.pressure, pressure_old_ = c.pressure_old, aperture_ = c.aperture, aperture_old_ = c.aperture_old;
  anticipated_ = c.anticipated, edge_open_ = c.open, edge_open_now_ = c.open_now;
  strain_fetched_ = c.strain_fetched;
  if (split_) split_->restore_state(slot);
  for (FlowFeature* feature : features_) feature->restore_state(slot);
  operator_terms_moved_ = true;  // the features' terms may differ from what is assembled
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
  bool settled = false;  // some feature may solve the step again: keep its start
  for (FlowFeature* feature : features_) feature->new_step(), settled = settled || feature->settles_steps();
  if (settled) save_state(kStepStart);
  begin_and_solve();
  for (FlowFeature* feature : features_)
    if (feature->settles_steps()) feature->settle(*this);
  account_step(step_start_, time_);
}

void FlowSolver::begin_and_solve() {
  PetscReal dt = 0.0;
  HF_PETSC(TSGetTimeStep(ts_, &dt));
  const double limit = stop_time_ > time_ * (1.0 + 1e-12) ? std::min(stop_time_, t_end_) : t_end_;
  if (time_ + dt > limit * (1.0 - 1e-12)) HF_PETSC(TSSetTimeStep(ts_, limit - time_));
  step_start_ = time_;
  update_mass_target();
  for (FlowFeature* feature : features_) feature->begin_solve();
  pressure_old_ = pressure_;
  std::copy(aperture_.begin(), aperture_.end(), aperture_old_.begin());
  if (split_) split_->begin_step();
  if (!strain_given_.empty()) strain_old_ = strain_fetched_;
  solve_step();
}

void FlowSolver::solve_again() {
  restore_state(kStepStart);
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

double FlowSolver::injection_pressure() const {
  for (size_t w = 0; w < options_.wells.size(); ++w) {
    if (options_.wells[w].kind != FlowWell::Kind::Rate) continue;
    double wellbore = 0.0;
    if (perforations_ && perforations_->wellbore_pressure(static_cast<int>(w), wellbore)) return wellbore;
    return pressure_[well_dofs_[w].front()];
  }
  return 0.0;
}

std::vector<double> FlowSolver::perforation_rates() const {
  return perforations_ ? perforations_->rates() : std::vector<double>{};
}

std::vector<int> FlowSolver::borehole_wells() const { return boreholes_ ? boreholes_->wells() : std::vector<int>{}; }

void FlowSolver::vapour(std::vector<double>& per_vertex) const {
  if (cavitation_) return cavitation_->vapour(per_vertex);
  per_vertex.assign(mesh_.vertex_count(), 0.0);
}

}  // namespace hydrofrac
