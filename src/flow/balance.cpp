// Volume bookkeeping after each flow step, and the fields handed to the output.
#include <algorithm>
#include <cmath>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/flow/leakoff.hpp"
#include "hydrofrac/flow/solver.hpp"
#include "hydrofrac/mesh/geometry.hpp"

namespace hydrofrac {

// Backward Euler and the theta methods close this balance to the solver tolerance: every source is
// the step average the residual used, and the outflow is the residual of the Dirichlet rows with the
// scheme's weighting of the step's two pressures.
void FlowSolver::account_step(double t0, double t1) {
  LogEventScope scope(events_.flow_balance);
  const double dt = t1 - t0;
  compute_sources(t0, t1);
  FlowVolumes& v = volumes_;
  for (size_t w = 0; w < options_.wells.size(); ++w)
    if (options_.wells[w].kind == FlowWell::Kind::Rate) v.injected += options_.wells[w].volume(t0, t1);
  for (size_t k = 0; k < flux_vertex_.size(); ++k) {
    const int vertex = flux_vertex_[k];
    v.injected += dt * flux_weight_[k] *
                  options_.boundaries[flux_condition_[k]].value(mesh_.vertex_x[vertex], mesh_.vertex_y[vertex], t1);
  }
  for (int e = 0; e < edges_.count(); ++e)
    v.fracture += edges_.length[e] * (aperture_[e] - aperture_old_[e] - anticipated_[e]);
  for (double rate : expansion_) v.expanded += dt * rate;
  for (double rate : matrix_expansion_) v.expanded += dt * rate;
  for (FlowFeature* feature : features_) feature->account(t0, t1, v);
  account_storage(v);
  account_outflow(dt, v);
  if (options_.leakoff == Leakoff::Darcy && edges_.count() > 0) account_matrix_leakoff(dt, v);
  const double sink = options_.leakoff == Leakoff::Darcy ? 0.0 : v.leaked;
  const double residual = v.injected + v.vapour + v.expanded - v.fracture - v.matrix - sink - v.outflow;
  v.balance_error = std::abs(residual) / std::max(balance_scale(v), 1e-300);
}

// The balance's measure: the larger side, or what poroelastic storage moved where the two cancel.
double FlowSolver::balance_scale(const FlowVolumes& v) const {
  const double sink = options_.leakoff == Leakoff::Darcy ? 0.0 : v.leaked;
  return std::max({std::abs(v.injected) + std::abs(v.vapour) + std::abs(v.expanded),
                   std::abs(v.fracture) + std::abs(v.matrix) + std::abs(sink) + std::abs(v.outflow), v.moved});
}

void FlowSolver::account_storage(FlowVolumes& v) {
  for (int d = 0; d < dof_count_; ++d) {
    // alpha eps_v (poroelastic): what the strain made, everywhere (at a held vertex it leaves as outflow),
    // plus what the fixed-stress storage anticipated
    if (!strain_given_.empty()) {
      const double strained = strain_fetched_[d] - strain_old_[d] - matrix_anticipated_[d];
      v.matrix += strained, v.moved += std::abs(strained);
    }
    if (dirichlet_source_[d] != -1) continue;
    const double change = pressure_[d] - pressure_old_[d];
    v.fracture += fracture_storage_[d] * change;
    v.matrix += matrix_storage_[d] * change;
    if (!split_matrix_storage_.empty()) v.matrix += split_matrix_storage_[d] * change;
    if (!strain_given_.empty()) v.moved += std::abs((matrix_storage_[d] + (split_matrix_storage_.empty() ? 0.0 :
                                                     split_matrix_storage_[d])) * change);
  }
}

// What leaves through a held vertex: its sources minus the conduction into it, the conduction over
// the step as the scheme took it: theta p1 + (1 - theta) p0 (beuler 1, cn 1/2).
void FlowSolver::account_outflow(double dt, FlowVolumes& v) {
  auto step_pressure = [&](int d) { return theta_ * pressure_[d] + (1.0 - theta_) * pressure_old_[d]; };
  std::fill(dirichlet_inflow_.begin(), dirichlet_inflow_.end(), 0.0);
  for (const Coupling& c : dirichlet_rows_) dirichlet_inflow_[c.row] += c.value * step_pressure(c.column);
  for (int d = 0; d < dof_count_; ++d)
    if (dirichlet_source_[d] != -1) {
      dirichlet_inflow_[d] -= sources_[d];
      v.outflow -= dt * dirichlet_inflow_[d];
    }
}

// Darcy leak-off: the matrix flow out of the fracture vertices, and what their matrix storage took.
void FlowSolver::account_matrix_leakoff(double dt, FlowVolumes& v) {
  auto step_pressure = [&](int d) { return theta_ * pressure_[d] + (1.0 - theta_) * pressure_old_[d]; };
  std::fill(leakoff_vertex_.begin(), leakoff_vertex_.end(), 0.0);
  std::vector<char> fracture_dof(dof_count_, 0);
  for (int e = 0; e < edges_.count(); ++e)
    fracture_dof[dof_of_vertex_[edges_.vertex0[e]]] = fracture_dof[dof_of_vertex_[edges_.vertex1[e]]] = 1;
  const double rg = options_.gravity_on ? options_.fluid_density : 0.0;
  for (int t : fracture_triangles_) {
    const int* vertex = &mesh_.triangle_vertices[3 * t];
    const TriangleGeometry g = triangle_geometry(mesh_, t);
    const MatrixProperties& m = options_.properties_of(t);
    const double p[3] = {step_pressure(dof_of_vertex_[vertex[0]]), step_pressure(dof_of_vertex_[vertex[1]]),
                         step_pressure(dof_of_vertex_[vertex[2]])};
    double gx = 0.0, gy = 0.0;
    g.gradient(p, gx, gy);
    gx -= rg * options_.gravity[0], gy -= rg * options_.gravity[1];
    const double qx = (m.permeability[0] * gx + m.permeability[2] * gy) / options_.viscosity;
    const double qy = (m.permeability[2] * gx + m.permeability[1] * gy) / options_.viscosity;
    for (int a = 0; a < 3; ++a) {
      const int d = dof_of_vertex_[vertex[a]];
      if (fracture_dof[d]) leakoff_vertex_[d] += g.area * (g.dndx[a] * qx + g.dndy[a] * qy);
    }
  }
  for (int d = 0; d < dof_count_; ++d)
    if (fracture_dof[d]) {
      leakoff_vertex_[d] += matrix_storage_[d] * (pressure_[d] - pressure_old_[d]) / dt;
      if (!strain_given_.empty())
        leakoff_vertex_[d] += (strain_fetched_[d] - strain_old_[d] - matrix_anticipated_[d] +
                               split_matrix_storage_[d] * (pressure_[d] - pressure_old_[d])) / dt;
      v.leaked += dt * leakoff_vertex_[d];
    }
}

// The weight of the new pressure in the scheme's fluxes: 1 for backward Euler, theta for the theta
// methods (cn: 1/2). BDF2 has no such weight; its balance is that of backward Euler.
double FlowSolver::flux_weight() const {
  TSType type = nullptr;
  HF_PETSC(TSGetType(ts_, &type));
  PetscBool is_theta = PETSC_FALSE, is_cn = PETSC_FALSE;
  HF_PETSC(PetscStrcmp(type, TSTHETA, &is_theta));
  HF_PETSC(PetscStrcmp(type, TSCN, &is_cn));
  if (!is_theta && !is_cn) return 1.0;
  PetscReal theta = 1.0;
  HF_PETSC(TSThetaGetTheta(ts_, &theta));
  return theta;
}

bool FlowSolver::one_step_scheme() const {
  TSType type = nullptr;
  HF_PETSC(TSGetType(ts_, &type));
  PetscBool bdf = PETSC_FALSE;
  HF_PETSC(PetscStrcmp(type, TSBDF, &bdf));
  return !bdf;
}

void FlowSolver::darcy_flux(std::vector<double>& flux) const {
  flux.assign(2 * mesh_.triangle_count(), 0.0);
  if (options_.leakoff != Leakoff::Darcy) return;
  const double rg = options_.gravity_on ? options_.fluid_density : 0.0;
  for (int t = 0; t < mesh_.triangle_count(); ++t) {
    const int* vertex = &mesh_.triangle_vertices[3 * t];
    const double p[3] = {pressure_[dof_of_vertex_[vertex[0]]], pressure_[dof_of_vertex_[vertex[1]]],
                         pressure_[dof_of_vertex_[vertex[2]]]};
    double gx = 0.0, gy = 0.0;
    triangle_geometry(mesh_, t).gradient(p, gx, gy);
    gx -= rg * options_.gravity[0], gy -= rg * options_.gravity[1];
    const MatrixProperties& m = options_.properties_of(t);
    flux[2 * t] = -(m.permeability[0] * gx + m.permeability[2] * gy) / options_.viscosity;
    flux[2 * t + 1] = -(m.permeability[2] * gx + m.permeability[1] * gy) / options_.viscosity;
  }
}

void FlowSolver::fracture_pressure(std::vector<double>& p) const {
  p.resize(edges_.count());
  for (int e = 0; e < edges_.count(); ++e)
    p[e] = 0.5 * (pressure_[dof_of_vertex_[edges_.vertex0[e]]] + pressure_[dof_of_vertex_[edges_.vertex1[e]]]);
}

void FlowSolver::fracture_flux(std::vector<double>& q) const {
  q.resize(edges_.count());
  for (int e = 0; e < edges_.count(); ++e)
    q[e] = fracture_conductance_[e] *
           (pressure_[dof_of_vertex_[edges_.vertex0[e]]] - pressure_[dof_of_vertex_[edges_.vertex1[e]]]);
}

void FlowSolver::leakoff_rate(std::vector<double>& rate) const {
  rate.assign(edges_.count(), 0.0);
  if (sinks_) {
    rate = sinks_->rates();
    return;
  }
  if (options_.leakoff != Leakoff::Darcy) return;
  std::vector<double> length(dof_count_, 0.0);  // fracture length served by each vertex
  for (int e = 0; e < edges_.count(); ++e)
    for (int v : {edges_.vertex0[e], edges_.vertex1[e]}) length[dof_of_vertex_[v]] += 0.5 * edges_.length[e];
  for (int e = 0; e < edges_.count(); ++e) {
    const int a = dof_of_vertex_[edges_.vertex0[e]], b = dof_of_vertex_[edges_.vertex1[e]];
    rate[e] = 0.5 * (leakoff_vertex_[a] / length[a] + leakoff_vertex_[b] / length[b]);
  }
}

void FlowSolver::vertex_inflow(std::vector<double>& inflow) const {
  inflow.assign(mesh_.vertex_count(), 0.0);
  for (int d = 0; d < dof_count_; ++d) inflow[vertex_of_dof_[d]] = dirichlet_inflow_[d];
}

}  // namespace hydrofrac
