// The flow's state for checkpoints: pressures, apertures and a coupling split's bookkeeping; the
// operator is assembled again from them, exactly as it stood.
#include <utility>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/core/error.hpp"
#include "hydrofrac/flow/solver.hpp"

namespace hydrofrac {

void FlowSolver::archive(StateArchive& a) {
  using Named = std::pair<const char*, std::vector<double>*>;
  for (auto [name, values] : {Named{"flow.pressure", &pressure_}, Named{"flow.pressure_old", &pressure_old_},
                              Named{"flow.leakoff_vertex", &leakoff_vertex_},
                              Named{"flow.dirichlet_inflow", &dirichlet_inflow_}})
    archive_per_unknown(a, name, *values, view_, true);
  for (auto [name, values] : {Named{"flow.aperture", &aperture_}, Named{"flow.aperture_old", &aperture_old_},
                              Named{"flow.aperture_rate", &aperture_rate_},
                              Named{"flow.assembled_aperture", &assembled_aperture_},
                              Named{"flow.anticipated", &anticipated_}})  // per fracture edge
    a.item(name, *values, true);
  a.item("flow.compliance", split_fracture_storage_);  // sized by the coupling, or empty without it
  for (auto [name, values] : {Named{"flow.strain_given", &strain_given_}, Named{"flow.strain_fetched", &strain_fetched_},
                              Named{"flow.strain_old", &strain_old_}, Named{"flow.strain_rate", &strain_rate_},
                              Named{"flow.poro_anticipated", &matrix_anticipated_}})  // poroelastic, or empty
    archive_per_unknown(a, name, *values, view_);
  if (split_) split_->archive(a);
  for (FlowFeature* feature : features_) feature->archive(a, volumes_);
  a.item("flow.edge_open", edge_open_, true);
  a.item("flow.edge_open_now", edge_open_now_, true);
  double scalars[6] = {time_, last_dt_, step_start_, stop_time_, fracture_fluid_start_, dirichlet_scale_};
  a.item("flow.times", scalars, 6);
  time_ = scalars[0], last_dt_ = scalars[1], step_start_ = scalars[2], stop_time_ = scalars[3];
  fracture_fluid_start_ = scalars[4], dirichlet_scale_ = scalars[5];
  double volumes[6] = {volumes_.injected, volumes_.fracture, volumes_.matrix,
                       volumes_.leaked,   volumes_.outflow,  volumes_.balance_error};
  a.item("flow.volumes", volumes, 6);
  volumes_.injected = volumes[0], volumes_.fracture = volumes[1], volumes_.matrix = volumes[2];
  volumes_.leaked = volumes[3], volumes_.outflow = volumes[4], volumes_.balance_error = volumes[5];
  a.item("flow.moved", volumes_.moved);
  a.item("flow.expanded", volumes_.expanded);
  a.item("flow.expansion", expansion_);  // empty until the first heat step
  a.item("flow.matrix_expansion", matrix_expansion_);
  a.item("flow.steps", steps_);
  a.item("flow.linear_iterations", linear_iterations_);
  a.item("flow.preconditioner_setups", pc_setups_);
  PetscReal ts_dt = 0.0;
  HF_PETSC(TSGetTimeStep(ts_, &ts_dt));
  double next_dt = ts_dt;
  a.item("flow.ts_dt", next_dt);
  a.item("flow.pc_cubic_aperture", cubic_pc_, true);
  a.item("flow.pc_aperture", pc_source_.aperture);
  a.item("flow.pc_compliance", pc_source_.compliance);
  double pc[3] = {dt_pc_, pc_source_.dirichlet_scale, pc_source_.shift};
  a.item("flow.pc_scalars", pc, 3);
  dt_pc_ = pc[0], pc_source_.dirichlet_scale = pc[1], pc_source_.shift = pc[2];
  if (a.loading()) resume(next_dt);
}

// After loading: the solution, the TS, the operator as it was assembled and the preconditioner.
void FlowSolver::resume(double next_dt) {
  PetscScalar* p = nullptr;
  HF_PETSC(VecGetArray(solution_, &p));
  for (int d = first_; d < last_; ++d) p[d - first_] = pressure_[d];
  HF_PETSC(VecRestoreArray(solution_, &p));
  HF_PETSC(TSSetTime(ts_, time_));
  HF_PETSC(TSSetStepNumber(ts_, steps_));
  HF_PETSC(TSSetConvergedReason(ts_, TS_CONVERGED_ITERATING));
  HF_PETSC(TSSetTimeStep(ts_, next_dt));
  operator_dirty_ = false;  // keeps the saved scale of the pressure-condition rows
  std::vector<double> fetched = aperture_;
  aperture_ = assembled_aperture_;  // the operator as it was assembled, storage and floating parts with it
  assemble_operator();
  aperture_ = std::move(fetched);
  if (pc_source_.shift > 0.0) rebuild_preconditioner();
}

// The preconditioner the checkpoint's run was using: its Jacobian assembled again from the apertures,
// compliance, row scale and shift of the step that built it, and the features' terms then; then the
// current operator is restored.
void FlowSolver::rebuild_preconditioner() {
  swap_preconditioner_terms();
  assemble_operator();
  HF_PETSC(MatCopy(operator_, jacobian_, SAME_NONZERO_PATTERN));
  add_fracture_jacobian(jacobian_);
  HF_PETSC(VecCopy(storage_, work_));
  HF_PETSC(VecScale(work_, pc_source_.shift));
  HF_PETSC(MatDiagonalSet(jacobian_, work_, ADD_VALUES));
  SNES snes;
  KSP ksp;
  HF_PETSC(TSGetSNES(ts_, &snes));
  HF_PETSC(SNESGetKSP(snes, &ksp));
  HF_PETSC(KSPSetOperators(ksp, jacobian_, jacobian_));
  HF_PETSC(KSPSetUp(ksp));
  swap_preconditioner_terms();
  assemble_operator();
}

// Twice: back as they were.
void FlowSolver::swap_preconditioner_terms() {
  std::swap(aperture_, pc_source_.aperture);
  std::swap(split_fracture_storage_, pc_source_.compliance);
  std::swap(dirichlet_scale_, pc_source_.dirichlet_scale);
  for (FlowFeature* feature : features_) feature->swap_preconditioner_terms();
}

}  // namespace hydrofrac
