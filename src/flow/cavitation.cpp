// Cavitation: the fluid pulls no lower than -flow_cavitation_pressure. Where a fracture opens faster
// than the fluid can follow, the flow would otherwise answer with an unbounded suction; instead the
// vertex is held at the cavitation pressure and the volume the fluid cannot fill is vapour (a void
// in the fracture: fluid lag). The hold is a linear complementarity per vertex,
//   p >= p_c,  void made >= -vapour held,  (p - p_c) (vapour after the step) = 0,
// solved by a primal-dual active set: solve, hold the vertices below p_c and keep those still holding
// vapour, solve again from the step's start, until the set settles. The hold is a stiff penalty
// k (p_c - p), k a thousand times the row's own conductance and storage (the held pressure is off
// by about a thousandth of the pull), and what it injects is booked as vapour, from the held rows'
// other terms, so the fluid's balance is exact whatever the solver's tolerance.
#include <algorithm>
#include <numeric>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/flow/solver.hpp"

namespace hydrofrac {

namespace {
// Each pass frees the vertices the fluid reaches; along a fracture that is about one vertex per pass.
// Beyond, the last set stands (the next step goes on from it).
constexpr int kMostPasses = 64;
}

// One pass of the active set: held -> filling (the step fills its vapour) or free (it had none);
// free or filling -> held (pulled below p_c).
void FlowSolver::settle_cavitation() {
  const double pc = options_.cavitation_pressure, tolerance = 1e-3 * std::max(std::abs(pc), 1e3);  // Pa
  for (int pass = 0; pass < kMostPasses; ++pass) {
    const double dt = time_ - step_start_, theta = flux_weight();
    std::vector<char> wanted = cavitating_;
    bool stiffened = false;
    for (int d = 0; d < dof_count_; ++d) {
      if (dirichlet_source_[d] != -1) continue;
      const double step_pressure = theta * pressure_[d] + (1.0 - theta) * pressure_old_[d];
      if (cavitating_[d] == kHeld && vapour_[d] + cavitation_penalty_[d] * (pc - step_pressure) * dt <= 0.0)
        wanted[d] = vapour_[d] > 0.0 ? kFilling : kFree;
      else if (cavitating_[d] != kHeld && pressure_[d] < pc)
        wanted[d] = kHeld;
      else if (cavitating_[d] == kHeld && pressure_[d] < pc - tolerance) {  // the void's pull outweighs the hold
        // Stiffer than needed, the hold's large source loosens what the solver's relative tolerance
        // leaves on the other rows: 2 x what the miss asks, 1e3 at most.
        const double boost = std::min(1e3, penalty_boost_[d] * 2.0 * (pc - pressure_[d]) / tolerance);
        stiffened = stiffened || boost > penalty_boost_[d];
        penalty_boost_[d] = std::max(penalty_boost_[d], boost);
      }
      if (wanted[d] != kHeld) penalty_boost_[d] = 1.0;
    }
    if (wanted == cavitating_ && !stiffened) return;
    cavitating_ = std::move(wanted);
    operator_terms_moved_ = true;
    restore_state(step_start_state_);
    begin_and_solve();
  }
}

// After the step: the void each vertex made or had filled. A filling vertex is empty now, and is free
// from the next step on.
void FlowSolver::account_cavitation(double dt) {
  if (!cavitation_on()) return;
  const double theta = flux_weight();
  std::vector<double> held_flux(dof_count_, 0.0);  // conduction out of each held vertex over the step
  for (const Coupling& c : held_rows_)
    held_flux[c.row] += c.value * (theta * pressure_[c.column] + (1.0 - theta) * pressure_old_[c.column]);
  for (int d = 0; d < dof_count_; ++d) {
    vapour_rate_[d] = cavitating_[d] == kFilling && dt > 0.0 ? -vapour_[d] / dt : 0.0;
    if (cavitating_[d] == kHeld)  // what the row's other terms leave: exact, whatever the solver's tolerance
      vapour_rate_[d] = (matrix_storage_[d] + fracture_storage_[d] + regularised_[d] +
                         (poro_storage_.empty() ? 0.0 : poro_storage_[d])) * (pressure_[d] - pressure_old_[d]) / dt -
                        sources_[d] + held_flux[d];
    vapour_[d] += vapour_rate_[d] * dt;
    if (cavitating_[d] == kFilling) vapour_[d] = 0.0, cavitating_[d] = kFree, operator_terms_moved_ = true;
    volumes_.vapour += vapour_rate_[d] * dt;
  }
}

// A thousand times what else holds the row (its conductance, its storage over the step): the held
// pressure is off by about a thousandth of the pull, whatever the row's scale.
void FlowSolver::set_cavitation_penalty(const std::vector<double>& conductance_diagonal) {
  PetscReal dt = first_dt_;  // before the TS exists (the first assembly), its first step
  if (ts_) HF_PETSC(TSGetTimeStep(ts_, &dt));
  if (!(dt > 0.0)) dt = first_dt_;
  cavitation_penalty_.resize(dof_count_);
  for (int d = 0; d < dof_count_; ++d) {
    const double storage = matrix_storage_[d] + fracture_storage_[d] + (poro_storage_.empty() ? 0.0 : poro_storage_[d]);
    const double own = conductance_diagonal[d] + storage / dt;
    cavitation_penalty_[d] = 1e3 * (own > 0.0 ? own : dirichlet_scale_) * penalty_boost_[d];
  }
}

// The conductance rows of the held vertices, as the operator has them (triangles, edges, perforations).
void FlowSolver::collect_held_rows(const std::vector<double>& edge_conductance) {
  held_rows_.clear();
  auto held = [&](int d) { return cavitating_[d] == kHeld; };
  if (options_.leakoff == Leakoff::Darcy)
    for (int t = 0; t < mesh_.triangle_count(); ++t) {
      const int* v = &mesh_.triangle_vertices[3 * t];
      const int dofs[3] = {dof_of_vertex_[v[0]], dof_of_vertex_[v[1]], dof_of_vertex_[v[2]]};
      if (!held(dofs[0]) && !held(dofs[1]) && !held(dofs[2])) continue;
      double k[3][3];
      triangle_conductance_of(t, k);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3 && held(dofs[a]); ++b) held_rows_.push_back({dofs[a], dofs[b], k[a][b]});
    }
  for (int e = 0; e < edges_.count(); ++e) {
    const int a = dof_of_vertex_[edges_.vertex0[e]], b = dof_of_vertex_[edges_.vertex1[e]];
    const double c = edge_conductance[e];
    if (held(a)) held_rows_.push_back({a, a, c}), held_rows_.push_back({a, b, -c});
    if (held(b)) held_rows_.push_back({b, b, c}), held_rows_.push_back({b, a, -c});
  }
  for (const PerforatedWell& p : perforated_) {
    const std::vector<int>& dofs = well_dofs_[p.well];
    const double total = std::accumulate(p.conductance.begin(), p.conductance.end(), 0.0);
    for (size_t i = 0; i < dofs.size(); ++i) {
      if (!held(dofs[i])) continue;
      held_rows_.push_back({dofs[i], dofs[i], p.conductance[i]});
      for (size_t j = 0; j < dofs.size(); ++j)
        held_rows_.push_back({dofs[i], dofs[j], -p.conductance[i] * p.conductance[j] / total});
    }
  }
}

void FlowSolver::vapour(std::vector<double>& per_vertex) const {
  per_vertex.assign(mesh_.vertex_count(), 0.0);
  if (!cavitation_on()) return;
  for (int v = 0; v < mesh_.vertex_count(); ++v)
    if (dof_of_vertex_[v] >= 0) per_vertex[v] = vapour_[dof_of_vertex_[v]];
}

}  // namespace hydrofrac
