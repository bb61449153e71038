// Volume bookkeeping after each flow step, and the fields handed to the output.
#include <algorithm>
#include <cmath>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/flow/solver.hpp"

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
  const double limit = leakoff_limit(t0, t1);
  for (int e = 0; e < edges_.count(); ++e) {
    const double taken = limit * sink_share(e), sunk = taken * leakoff_sink_volume(e, t0, t1);
    v.leaked += sunk;
    sink_rate_[e] = dt > 0.0 ? sunk / (dt * edges_.length[e]) : 0.0;
    if (options_.leakoff == Leakoff::Carter && edge_open_[e] && taken > 0.0) {  // the clock runs by what was taken
      const double root = std::sqrt(carter_exposure_[e]);
      const double advanced = root + taken * (std::sqrt(carter_exposure_[e] + dt) - root);
      carter_exposure_[e] = advanced * advanced;
    }
    v.fracture += edges_.length[e] * (aperture_[e] - aperture_old_[e] - anticipated_[e]);
  }
  for (const Borehole& b : boreholes_) v.fracture += b.volume - b.volume_old;
  for (int d = 0; d < dof_count_; ++d) {
    // alpha eps_v (poroelastic): what the strain made, everywhere (at a held vertex it leaves as outflow),
    // plus what the fixed-stress storage anticipated
    if (!poro_storage_.empty()) v.matrix += strain_fetched_[d] - strain_old_[d] - poro_anticipated_[d];
    if (dirichlet_source_[d] != -1) continue;
    const double change = pressure_[d] - pressure_old_[d];
    v.fracture += fracture_storage_[d] * change;
    v.matrix += matrix_storage_[d] * change;
    if (!poro_storage_.empty()) v.matrix += poro_storage_[d] * change;
  }
  // What leaves through a held vertex: its sources minus the conduction into it.
  // The conduction over the step as the scheme took it: theta p1 + (1 - theta) p0 (beuler 1, cn 1/2).
  const double theta = flux_weight();
  auto step_pressure = [&](int d) { return theta * pressure_[d] + (1.0 - theta) * pressure_old_[d]; };
  std::fill(dirichlet_inflow_.begin(), dirichlet_inflow_.end(), 0.0);
  for (const Coupling& c : dirichlet_rows_) dirichlet_inflow_[c.row] += c.value * step_pressure(c.column);
  for (int d = 0; d < dof_count_; ++d)
    if (dirichlet_source_[d] != -1) {
      dirichlet_inflow_[d] -= sources_[d];
      v.outflow -= dt * dirichlet_inflow_[d];
    }
  if (options_.leakoff == Leakoff::Darcy && edges_.count() > 0) {
    std::fill(leakoff_vertex_.begin(), leakoff_vertex_.end(), 0.0);
    std::vector<char> fracture_dof(dof_count_, 0);
    for (int e = 0; e < edges_.count(); ++e)
      fracture_dof[dof_of_vertex_[edges_.vertex0[e]]] = fracture_dof[dof_of_vertex_[edges_.vertex1[e]]] = 1;
    for (int t : fracture_triangles_) {
      const int* vertex = &mesh_.triangle_vertices[3 * t];
      const double x0 = mesh_.vertex_x[vertex[0]], y0 = mesh_.vertex_y[vertex[0]];
      const double x1 = mesh_.vertex_x[vertex[1]], y1 = mesh_.vertex_y[vertex[1]];
      const double x2 = mesh_.vertex_x[vertex[2]], y2 = mesh_.vertex_y[vertex[2]];
      const double twice_area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
      const double dndx[3] = {(y1 - y2) / twice_area, (y2 - y0) / twice_area, (y0 - y1) / twice_area};
      const double dndy[3] = {(x2 - x1) / twice_area, (x0 - x2) / twice_area, (x1 - x0) / twice_area};
      const MatrixProperties& m = options_.properties_of(t);
      double gx = 0.0, gy = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double p = step_pressure(dof_of_vertex_[vertex[a]]);
        gx += dndx[a] * p, gy += dndy[a] * p;
      }
      const double rg = options_.gravity_on ? options_.fluid_density : 0.0;
      gx -= rg * options_.gravity[0], gy -= rg * options_.gravity[1];
      const double qx = (m.permeability[0] * gx + m.permeability[2] * gy) / options_.viscosity;
      const double qy = (m.permeability[2] * gx + m.permeability[1] * gy) / options_.viscosity;
      for (int a = 0; a < 3; ++a) {
        const int d = dof_of_vertex_[vertex[a]];
        if (fracture_dof[d]) leakoff_vertex_[d] += 0.5 * twice_area * (dndx[a] * qx + dndy[a] * qy);
      }
    }
    for (int d = 0; d < dof_count_; ++d)
      if (fracture_dof[d]) {
        leakoff_vertex_[d] += matrix_storage_[d] * (pressure_[d] - pressure_old_[d]) / dt;
        if (!poro_storage_.empty())
          leakoff_vertex_[d] += (strain_fetched_[d] - strain_old_[d] - poro_anticipated_[d] +
                                 poro_storage_[d] * (pressure_[d] - pressure_old_[d])) / dt;
        v.leaked += dt * leakoff_vertex_[d];
      }
  }
  account_cavitation(dt);
  const double sink = options_.leakoff == Leakoff::Darcy ? 0.0 : v.leaked;
  const double residual = v.injected + v.vapour - v.fracture - v.matrix - sink - v.outflow;
  const double scale = std::max({std::abs(v.injected) + std::abs(v.vapour), std::abs(v.fracture) + std::abs(v.matrix) +
                                                                                std::abs(sink) + std::abs(v.outflow),
                                 1e-300});
  v.balance_error = std::abs(residual) / scale;
  account_perforations(t0, t1);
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
    const double x0 = mesh_.vertex_x[vertex[0]], y0 = mesh_.vertex_y[vertex[0]];
    const double x1 = mesh_.vertex_x[vertex[1]], y1 = mesh_.vertex_y[vertex[1]];
    const double x2 = mesh_.vertex_x[vertex[2]], y2 = mesh_.vertex_y[vertex[2]];
    const double twice_area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    const double p0 = pressure_[dof_of_vertex_[vertex[0]]], p1 = pressure_[dof_of_vertex_[vertex[1]]];
    const double p2 = pressure_[dof_of_vertex_[vertex[2]]];
    double gx = ((y1 - y2) * p0 + (y2 - y0) * p1 + (y0 - y1) * p2) / twice_area - rg * options_.gravity[0];
    double gy = ((x2 - x1) * p0 + (x0 - x2) * p1 + (x1 - x0) * p2) / twice_area - rg * options_.gravity[1];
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

void FlowSolver::leakoff_rate(std::vector<double>& rate) const {
  rate.assign(edges_.count(), 0.0);
  if (options_.leakoff == Leakoff::Uniform || options_.leakoff == Leakoff::Carter) {
    rate = sink_rate_;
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
