#include "hydrofrac/heat/solver.hpp"

#include <algorithm>
#include <cmath>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/mesh/geometry.hpp"

namespace hydrofrac {

PetscErrorCode heat_ifunction(TS, PetscReal, Vec, Vec, Vec, void*);
PetscErrorCode heat_ijacobian(TS, PetscReal, Vec, Vec, PetscReal, Mat, Mat, void*);

HeatSolver::HeatSolver(MPI_Comm comm, const ContinuumMesh& mesh, HeatOptions options)
    : comm_(comm), mesh_(mesh), options_(std::move(options)) {
  LogEventScope event(log_events().heat_setup);
  const int n = mesh_.vertex_count();
  initial_.resize(n);
  for (int v = 0; v < n; ++v) initial_[v] = options_.initial_temperature(mesh_.vertex_x[v], mesh_.vertex_y[v], 0.0);
  set_held();
  set_flux_loads();
  assemble();
  temperature_ = initial_;
  for (int v = 0; v < n; ++v)  // a step change acts from t = 0: the held vertices' own heat leaves at once
    if (held_condition_[v] >= 0) {
      temperature_[v] = held_value(v, 0.0);
      balance_.stored += capacity_[v] * (temperature_[v] - initial_[v]);
      balance_.through_held += capacity_[v] * (temperature_[v] - initial_[v]);
      balance_.scale += std::abs(capacity_[v] * (temperature_[v] - initial_[v]));
    }
  HF_PETSC(VecCreateSeq(PETSC_COMM_SELF, n, &solution_));
  HF_PETSC(VecDuplicate(solution_, &load_));
  double* x = nullptr;
  HF_PETSC(VecGetArray(solution_, &x));
  std::copy(temperature_.begin(), temperature_.end(), x);
  HF_PETSC(VecRestoreArray(solution_, &x));
  create_time_stepper();
}

HeatSolver::~HeatSolver() { (void)destroy(); }

PetscErrorCode HeatSolver::destroy() {
  PetscFunctionBeginUser;
  PetscCall(TSDestroy(&ts_));
  PetscCall(MatDestroy(&operator_));
  PetscCall(MatDestroy(&jacobian_));
  PetscCall(VecDestroy(&solution_));
  PetscCall(VecDestroy(&capacity_vec_));
  PetscCall(VecDestroy(&load_));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Vertices on a temperature curve are held (the last such condition named wins where curves meet).
void HeatSolver::set_held() {
  held_condition_.assign(mesh_.vertex_count(), -1);
  for (size_t k = 0; k < options_.boundaries.size(); ++k) {
    const HeatBoundary& bc = options_.boundaries[k];
    if (bc.kind != HeatBoundary::Kind::Temperature) continue;
    if (bc.point_group >= 0) {
      for (int v : mesh_.point_groups[bc.point_group].vertices) held_condition_[v] = static_cast<int>(k);
      continue;
    }
    for (int e : mesh_.curve_groups[bc.curve_group].edges)
      for (int end = 0; end < 2; ++end) held_condition_[mesh_.edge_vertices[2 * e + end]] = static_cast<int>(k);
  }
}

void HeatSolver::set_flux_loads() {
  for (size_t k = 0; k < options_.boundaries.size(); ++k) {
    const HeatBoundary& bc = options_.boundaries[k];
    if (bc.kind != HeatBoundary::Kind::Flux) continue;
    for (int e : mesh_.curve_groups[bc.curve_group].edges) {
      if (!mesh_.is_boundary_edge(e))
        throw InputError("option -heat_bc_" + bc.curve + ": a flux condition needs a boundary curve; '" + bc.curve +
                         "' runs inside the mesh");
      flux_edges_.push_back(e), flux_condition_.push_back(static_cast<int>(k));
    }
  }
}

double HeatSolver::held_value(int vertex, double t) const {
  return options_.boundaries[held_condition_[vertex]].value(mesh_.vertex_x[vertex], mesh_.vertex_y[vertex], t);
}

// What the flux conditions bring in at t, per vertex (W/m): the edge midpoint's value, half to each end.
void HeatSolver::flux_load(double t, std::vector<double>& load) const {
  load.assign(mesh_.vertex_count(), 0.0);
  for (size_t k = 0; k < flux_edges_.size(); ++k) {
    const int e = flux_edges_[k], a = mesh_.edge_vertices[2 * e], b = mesh_.edge_vertices[2 * e + 1];
    const double length = std::hypot(mesh_.vertex_x[b] - mesh_.vertex_x[a], mesh_.vertex_y[b] - mesh_.vertex_y[a]);
    const double q = options_.boundaries[flux_condition_[k]].value(
        0.5 * (mesh_.vertex_x[a] + mesh_.vertex_x[b]), 0.5 * (mesh_.vertex_y[a] + mesh_.vertex_y[b]), t);
    load[a] += 0.5 * q * length, load[b] += 0.5 * q * length;
  }
}

int HeatSolver::held_count() const {
  return static_cast<int>(std::count_if(held_condition_.begin(), held_condition_.end(), [](int k) { return k >= 0; }));
}

}  // namespace hydrofrac
