// The step-averaged sources of the flow and the right-hand side the TS residual takes.
#include <algorithm>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/flow/solver.hpp"

namespace hydrofrac {

double FlowSolver::dirichlet_value(int dof, double t) const {
  const int source = dirichlet_source_[dof], v = vertex_of_dof_[dof];
  const Expression& value =
      source >= 0 ? options_.boundaries[source].value : options_.wells[-2 - source].pressure;
  return value(mesh_.vertex_x[v], mesh_.vertex_y[v], t);
}

// Step averages over [t0, t1] of the wells, the features, flux conditions, strain, thermal expansion,
// opening rate and gravity, per unknown.
void FlowSolver::compute_sources(double t0, double t1) {
  std::copy(gravity_source_.begin(), gravity_source_.end(), sources_.begin());
  for (size_t w = 0; w < options_.wells.size(); ++w) {
    const FlowWell& well = options_.wells[w];
    if (well.kind != FlowWell::Kind::Rate || well.perforation_friction > 0.0) continue;  // PerforatedWells
    const double rate = well.mean_rate(t0, t1);
    for (size_t k = 0; k < well_dofs_[w].size(); ++k) sources_[well_dofs_[w][k]] += rate * well_shares_[w][k];
  }
  for (const FlowFeature* feature : features_) feature->add_sources(t0, t1, sources_);
  for (size_t k = 0; k < flux_vertex_.size(); ++k) {
    const int v = flux_vertex_[k];
    sources_[dof_of_vertex_[v]] +=
        options_.boundaries[flux_condition_[k]].value(mesh_.vertex_x[v], mesh_.vertex_y[v], t1) * flux_weight_[k];
  }
  for (size_t d = 0; d < strain_rate_.size(); ++d) sources_[d] -= strain_rate_[d];
  for (size_t d = 0; d < matrix_expansion_.size(); ++d) sources_[d] += matrix_expansion_[d];
  add_fracture_sources(t0, t1);
}

// Along each fracture edge: what its ends lose to the features' sinks, the opening, the gravity flux.
void FlowSolver::add_fracture_sources(double t0, double t1) {
  std::fill(edge_sink0_.begin(), edge_sink0_.end(), 0.0);
  std::fill(edge_sink1_.begin(), edge_sink1_.end(), 0.0);
  for (FlowFeature* feature : features_) feature->add_edge_sinks(t0, t1, edge_sink0_, edge_sink1_);
  const double rho = options_.fluid_density;
  for (int e = 0; e < edges_.count(); ++e) {
    const int a = dof_of_vertex_[edges_.vertex0[e]], b = dof_of_vertex_[edges_.vertex1[e]];
    const double opening = aperture_rate_[e] * edges_.length[e];
    const double expansion = expansion_.empty() ? 0.0 : expansion_[e];
    sources_[a] -= 0.5 * (edge_sink0_[e] + opening - expansion);
    sources_[b] -= 0.5 * (edge_sink1_[e] + opening - expansion);
    if (options_.gravity_on) {
      const double w = aperture_[e];
      const double along = rho * (options_.gravity[0] * edges_.tangent_x[e] + options_.gravity[1] * edges_.tangent_y[e]);
      const double flux = w * w * w / (12.0 * edge_viscosity(e)) * along;
      sources_[a] -= flux;
      sources_[b] += flux;
    }
  }
}

void FlowSolver::assemble_rhs(double t, Vec rhs) {
  LogEventScope scope(events_.flow_rhs);
  compute_sources(step_start_, t);
  PetscScalar* f = nullptr;
  HF_PETSC(VecGetArray(rhs, &f));
  for (int d = first_; d < last_; ++d)
    f[d - first_] = dirichlet_source_[d] != -1 ? dirichlet_scale_ * dirichlet_value(d, t) : sources_[d];
  for (const FlowFeature* feature : features_) feature->add_owned_rhs(f);
  for (const Coupling& c : lift_) f[c.row - first_] -= c.value * dirichlet_value(c.column, t);
  HF_PETSC(VecRestoreArray(rhs, &f));
}

}  // namespace hydrofrac
