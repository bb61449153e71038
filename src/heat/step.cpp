// The heat TS: its residual and Jacobian, one step, and the heat balance booked from the held rows.
#include <algorithm>
#include <cmath>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/core/solvers.hpp"
#include "hydrofrac/heat/solver.hpp"

namespace hydrofrac {

// F = C Tdot + K T - load(t): the held rows read held_scale (T - T_held(t)).
PetscErrorCode heat_ifunction(TS, PetscReal t, Vec temperature, Vec rate, Vec residual, void* context) {
  auto* heat = static_cast<HeatSolver*>(context);
  PetscFunctionBeginUser;
  PetscCall(VecPointwiseMult(residual, heat->capacity_vec_, rate));
  PetscCall(MatMultAdd(heat->operator_, temperature, residual, residual));
  std::vector<double> load;
  try {
    heat->flux_load(t, load);
    for (int v = 0; v < heat->mesh_.vertex_count(); ++v) {
      if (heat->held_condition_[v] >= 0) {
        load[v] = heat->held_scale_ * heat->held_value(v, t);
        continue;
      }
      for (const HeatSolver::RowEntry& entry : heat->free_into_held_[v])
        load[v] -= entry.value * heat->held_value(entry.column, t);
    }
  } catch (const std::exception& e) {
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "%s", e.what());
  }
  double* f = nullptr;
  PetscCall(VecGetArray(residual, &f));
  for (size_t v = 0; v < load.size(); ++v) f[v] -= load[v];
  PetscCall(VecRestoreArray(residual, &f));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode heat_ijacobian(TS, PetscReal, Vec, Vec, PetscReal shift, Mat, Mat jacobian, void* context) {
  auto* heat = static_cast<HeatSolver*>(context);
  PetscFunctionBeginUser;
  if (shift != heat->jacobian_shift_) {
    PetscCall(MatCopy(heat->operator_, jacobian, SAME_NONZERO_PATTERN));
    Vec diagonal;
    PetscCall(VecDuplicate(heat->capacity_vec_, &diagonal));
    PetscCall(VecAXPBY(diagonal, shift, 0.0, heat->capacity_vec_));
    PetscCall(MatDiagonalSet(jacobian, diagonal, ADD_VALUES));
    PetscCall(VecDestroy(&diagonal));
    heat->jacobian_shift_ = shift;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

void HeatSolver::create_time_stepper() {
  HF_PETSC(TSCreate(PETSC_COMM_SELF, &ts_));  // each rank the whole field (see HeatSolver)
  HF_PETSC(TSSetOptionsPrefix(ts_, "heat_"));
  HF_PETSC(TSSetProblemType(ts_, TS_LINEAR));
  HF_PETSC(TSSetType(ts_, TSBEULER));
  HF_PETSC(TSSetIFunction(ts_, nullptr, heat_ifunction, this));
  HF_PETSC(TSSetIJacobian(ts_, jacobian_, jacobian_, heat_ijacobian, this));
  HF_PETSC(TSSetTime(ts_, 0.0));
  HF_PETSC(TSSetMaxSteps(ts_, PETSC_MAX_INT));
  HF_PETSC(TSSetExactFinalTime(ts_, TS_EXACTFINALTIME_MATCHSTEP));
  HF_PETSC(TSSetErrorIfStepFails(ts_, PETSC_FALSE));
  SNES snes;
  KSP ksp;
  PC pc;
  HF_PETSC(TSGetSNES(ts_, &snes));
  HF_PETSC(SNESSetType(snes, SNESKSPONLY));  // linear: one solve a step
  HF_PETSC(SNESGetKSP(snes, &ksp));
  HF_PETSC(KSPSetType(ksp, KSPCG));
  HF_PETSC(KSPSetNormType(ksp, KSP_NORM_UNPRECONDITIONED));
  HF_PETSC(KSPSetTolerances(ksp, 1e-12, 1e-50, PETSC_DEFAULT, 1000));
  HF_PETSC(KSPGetPC(ksp, &pc));
  set_default_amg(pc, AmgOperator::Continuum);
  TSAdapt adapt;  // the step is the caller's
  HF_PETSC(TSGetAdapt(ts_, &adapt));
  HF_PETSC(TSAdaptSetType(adapt, TSADAPTNONE));
  HF_PETSC(TSSetFromOptions(ts_));
  TSType type = nullptr;
  HF_PETSC(TSGetType(ts_, &type));
  PetscBool beuler = PETSC_FALSE, cn = PETSC_FALSE;
  HF_PETSC(PetscStrcmp(type, TSBEULER, &beuler));
  HF_PETSC(PetscStrcmp(type, TSCN, &cn));
  if (!beuler && !cn)
    throw InputError(std::string("option -heat_ts_type = ") + type + ": allowed beuler (order 1) or cn (order 2), "
                     "the one-step schemes whose heat balance is booked exactly");
  HF_PETSC(TSSetSolution(ts_, solution_));
  HF_PETSC(TSSetUp(ts_));
}

const char* HeatSolver::scheme() const {
  TSType type = nullptr;
  HF_PETSC(TSGetType(ts_, &type));
  return type;
}

double HeatSolver::scheme_theta() const {
  PetscBool cn = PETSC_FALSE;
  HF_PETSC(PetscStrcmp(scheme(), TSCN, &cn));
  return cn ? 0.5 : 1.0;
}

void HeatSolver::set_advection_source(const AdvectionSource* source) {
  source_ = source;
  PetscBool chosen = PETSC_FALSE;
  HF_PETSC(PetscOptionsHasName(nullptr, nullptr, "-heat_ksp_type", &chosen));
  if (!source_ || chosen) return;
  SNES snes;
  KSP ksp;
  HF_PETSC(TSGetSNES(ts_, &snes));
  HF_PETSC(SNESGetKSP(snes, &ksp));
  HF_PETSC(KSPSetType(ksp, KSPGMRES));
}

void HeatSolver::step_to(double time) {
  const double dt = time - time_;
  if (!(dt > 0.0)) return;
  LogEventScope event(log_events().heat_step);
  if (source_) update_advection();
  const std::vector<double> before = temperature_;
  HF_PETSC(TSSetTime(ts_, time_));
  HF_PETSC(TSSetTimeStep(ts_, dt));
  HF_PETSC(TSSetMaxTime(ts_, time));
  HF_PETSC(TSStep(ts_));
  SNES snes;
  SNESConvergedReason reason;
  HF_PETSC(TSGetSNES(ts_, &snes));
  HF_PETSC(SNESGetConvergedReason(snes, &reason));
  if (reason < 0)
    throw InstabilityError("heat step at t = " + format_number(time) + " s: the linear solve failed (" +
                           SNESConvergedReasons[reason] + "); try -heat_ksp_type preonly -heat_pc_type lu");
  const double* x = nullptr;
  HF_PETSC(VecGetArrayRead(solution_, &x));
  std::copy(x, x + temperature_.size(), temperature_.begin());
  HF_PETSC(VecRestoreArrayRead(solution_, &x));
  PetscInt iterations = 0;
  HF_PETSC(TSGetKSPIterations(ts_, &iterations));
  linear_iterations_ = iterations;
  book_step(before, time_, time);
  time_ = time, last_dt_ = dt, ++steps_;
}

// Stored against what came in: the held rows' own (unconstrained) balance is what they took in, less the
// flux conditions' share at them; the sum over the free rows (the solve's residual) is what is left over.
void HeatSolver::book_step(const std::vector<double>& before, double t0, double t1) {
  LogEventScope event(log_events().heat_balance);
  const double theta = scheme_theta(), dt = t1 - t0;
  std::vector<double> load0, load1;
  flux_load(t0, load0);
  flux_load(t1, load1);
  auto at_theta = [&](int v) { return theta * temperature_[v] + (1.0 - theta) * before[v]; };
  double stored = 0.0, held = 0.0, flux = 0.0, fluid = 0.0;
  for (size_t v = 0; v < temperature_.size(); ++v) {
    const double change = capacity_[v] * (temperature_[v] - before[v]);
    const double load = dt * (theta * load1[v] + (1.0 - theta) * load0[v]);
    stored += change, flux += load;
    if (source_)
      for (const RowEntry& entry : advection_rows_[v]) fluid -= dt * entry.value * at_theta(entry.column);
    if (held_condition_[v] < 0) continue;
    double conducted = 0.0;
    for (const RowEntry& entry : held_rows_[v]) conducted += entry.value * at_theta(entry.column);
    held += change + dt * conducted - load;
  }
  HeatBalance& b = balance_;
  b.stored += stored, b.through_held += held, b.through_flux += flux, b.through_fluid += fluid;
  b.scale += std::abs(held) + std::abs(flux) + std::abs(fluid);
  // Relative to the heat moved; where next to nothing moves, to the round-off of the heat the rock holds.
  double content = 0.0;
  for (size_t v = 0; v < temperature_.size(); ++v) content += capacity_[v] * std::abs(temperature_[v]);
  const double measure = std::max({b.scale, std::abs(b.stored), 1e-12 * content});
  const double left = b.stored - b.through_held - b.through_flux - b.through_fluid;
  b.balance_error = measure > 0.0 ? std::abs(left) / measure : 0.0;
}

void HeatSolver::archive(StateArchive& a) {
  a.item("heat.temperature", temperature_, true);
  a.item("heat.time", time_);
  a.item("heat.last_dt", last_dt_);
  a.item("heat.steps", steps_);
  a.item("heat.linear_iterations", linear_iterations_);
  double balance[6] = {balance_.stored,        balance_.through_held, balance_.through_flux,
                       balance_.through_fluid, balance_.scale,        balance_.balance_error};
  a.item("heat.balance", balance, 6);
  if (!a.loading()) return;
  balance_ = {balance[0], balance[1], balance[2], balance[3], balance[4], balance[5]};
  double* x = nullptr;
  HF_PETSC(VecGetArray(solution_, &x));
  std::copy(temperature_.begin(), temperature_.end(), x);
  HF_PETSC(VecRestoreArray(solution_, &x));
  HF_PETSC(TSSetTime(ts_, time_));
}

}  // namespace hydrofrac
