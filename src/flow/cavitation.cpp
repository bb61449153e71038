// Where a fracture opens faster than the fluid can follow, the flow would otherwise answer with an
// unbounded suction; instead the vertex is held at the cavitation pressure and the volume the fluid
// cannot fill is vapour (a void in the fracture: fluid lag). The hold is a linear complementarity per vertex,
//   p >= p_c,  void made >= -vapour held,  (p - p_c) (vapour after the step) = 0,
// solved by a primal-dual active set: solve, hold the vertices below p_c and keep those still holding
// vapour, solve again from the step's start, until the set settles. The hold is a stiff penalty
// k (p_c - p), k a thousand times the row's own conductance and storage (the held pressure is off
// by about a thousandth of the pull), and what it injects is booked as vapour, from the held rows'
// other terms, so the fluid's balance is exact whatever the solver's tolerance.
#include "hydrofrac/flow/cavitation.hpp"

#include <algorithm>
#include <numeric>

namespace hydrofrac {

namespace {
// Each pass frees the vertices the fluid reaches; along a fracture that is about one vertex per pass.
// Beyond, the last set stands (the next step goes on from it).
constexpr int kMostPasses = 64;
}  // namespace

Cavitation::Cavitation(const FlowView& view)
    : FlowFeature(view),
      state_(view.dof_count, kFree),
      vapour_(view.dof_count, 0.0),
      vapour_rate_(view.dof_count, 0.0),
      penalty_boost_(view.dof_count, 1.0) {}

double Cavitation::storage(int d) const {
  return view_.matrix_storage[d] + view_.fracture_storage[d] + (view_.split_storage.empty() ? 0.0 : view_.split_storage[d]);
}

void Cavitation::add_operator(OperatorTerms& terms) {
  collect_held_rows(terms);
  set_penalty(terms);
  for (int d = 0; d < view_.dof_count; ++d)
    if (state_[d] == kHeld) terms.entries.push_back({d, d, penalty_[d]});
}

// A thousand times what else holds the row (its conductance, its storage over the step): the held
// pressure is off by about a thousandth of the pull, whatever the row's scale.
void Cavitation::set_penalty(const OperatorTerms& terms) {
  penalty_.resize(view_.dof_count);
  for (int d = 0; d < view_.dof_count; ++d) {
    const double own = terms.conductance_diagonal[d] + storage(d) / terms.time_step;
    penalty_[d] = 1e3 * (own > 0.0 ? own : view_.dirichlet_scale) * penalty_boost_[d];
  }
}

// The conductance rows of the held vertices, as the operator has them (triangles, edges, the other
// features' terms).
void Cavitation::collect_held_rows(const OperatorTerms& terms) {
  held_rows_.clear();
  auto held = [&](int d) { return state_[d] == kHeld; };
  const ContinuumMesh& mesh = view_.mesh;
  const std::vector<int>& dof_of_vertex = view_.dof_of_vertex;
  if (view_.options.leakoff == Leakoff::Darcy)
    for (int t = 0; t < mesh.triangle_count(); ++t) {
      const int* v = &mesh.triangle_vertices[3 * t];
      const int dofs[3] = {dof_of_vertex[v[0]], dof_of_vertex[v[1]], dof_of_vertex[v[2]]};
      if (!held(dofs[0]) && !held(dofs[1]) && !held(dofs[2])) continue;
      double k[3][3];
      terms.triangle_conductance(t, k);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3 && held(dofs[a]); ++b) held_rows_.push_back({dofs[a], dofs[b], k[a][b]});
    }
  for (int e = 0; e < view_.edges.count(); ++e) {
    const int a = dof_of_vertex[view_.edges.vertex0[e]], b = dof_of_vertex[view_.edges.vertex1[e]];
    const double c = terms.edge_conductance[e];
    if (held(a)) held_rows_.push_back({a, a, c}), held_rows_.push_back({a, b, -c});
    if (held(b)) held_rows_.push_back({b, b, c}), held_rows_.push_back({b, a, -c});
  }
  for (const MatrixEntry& entry : terms.entries)
    if (held(entry.row)) held_rows_.push_back(entry);
}

void Cavitation::mark_held(std::vector<char>& held) const {
  for (int d = 0; d < view_.dof_count; ++d)
    if (state_[d] == kHeld) held[d] = 1;
}

void Cavitation::add_sources(double t0, double t1, std::vector<double>& sources) const {
  const double span = t1 - t0;
  for (int d = 0; d < view_.dof_count; ++d)  // the vapour filled (the hold's pull: add_owned_rhs)
    if (state_[d] == kFilling && span > 0.0) sources[d] -= vapour_[d] / span;
}

// Kept out of the sources: the void is the held rows' balance.
void Cavitation::add_owned_rhs(double* rhs) const {
  for (int d = view_.first; d < view_.last; ++d)
    if (state_[d] == kHeld) rhs[d - view_.first] += penalty_[d] * view_.options.cavitation_pressure;
}

// One pass of the active set: held -> filling (the step fills its vapour) or free (it had none);
// free or filling -> held (pulled below p_c).
void Cavitation::settle(StepRedo& redo) {
  const double pc = view_.options.cavitation_pressure, tolerance = 1e-3 * std::max(std::abs(pc), 1e3);  // Pa
  const std::vector<double>&pressure = view_.pressure, &pressure_old = view_.pressure_old;
  for (int pass = 0; pass < kMostPasses; ++pass) {
    const double dt = view_.time - view_.step_start, theta = view_.theta;
    std::vector<char> wanted = state_;
    bool stiffened = false;
    for (int d = 0; d < view_.dof_count; ++d) {
      if (view_.dirichlet_source[d] != -1) continue;
      const double step_pressure = theta * pressure[d] + (1.0 - theta) * pressure_old[d];
      if (state_[d] == kHeld && vapour_[d] + penalty_[d] * (pc - step_pressure) * dt <= 0.0)
        wanted[d] = vapour_[d] > 0.0 ? kFilling : kFree;
      else if (state_[d] != kHeld && pressure[d] < pc)
        wanted[d] = kHeld;
      else if (state_[d] == kHeld && pressure[d] < pc - tolerance) {  // the void's pull outweighs the hold
        // Stiffer than needed, the hold's large source loosens what the solver's relative tolerance
        // leaves on the other rows: 2 x what the miss asks, 1e3 at most.
        const double boost = std::min(1e3, penalty_boost_[d] * 2.0 * (pc - pressure[d]) / tolerance);
        stiffened = stiffened || boost > penalty_boost_[d];
        penalty_boost_[d] = std::max(penalty_boost_[d], boost);
      }
      if (wanted[d] != kHeld) penalty_boost_[d] = 1.0;
    }
    if (wanted == state_ && !stiffened) return;
    state_ = std::move(wanted);
    moved_ = true;
    redo.solve_again();
  }
}

// After the step: the void each vertex made or had filled. A filling vertex is empty now, and is free
// from the next step on.
void Cavitation::account(double t0, double t1, FlowVolumes& volumes) {
  const double dt = t1 - t0, theta = view_.theta;
  const std::vector<double>&pressure = view_.pressure, &pressure_old = view_.pressure_old;
  std::vector<double> held_flux(view_.dof_count, 0.0);  // conduction out of each held vertex over the step
  for (const MatrixEntry& c : held_rows_)
    held_flux[c.row] += c.value * (theta * pressure[c.column] + (1.0 - theta) * pressure_old[c.column]);
  for (int d = 0; d < view_.dof_count; ++d) {
    vapour_rate_[d] = state_[d] == kFilling && dt > 0.0 ? -vapour_[d] / dt : 0.0;
    if (state_[d] == kHeld)  // what the row's other terms leave: exact, whatever the solver's tolerance
      vapour_rate_[d] = (view_.matrix_storage[d] + view_.fracture_storage[d] + view_.regularised[d] +
                         (view_.split_storage.empty() ? 0.0 : view_.split_storage[d])) *
                            (pressure[d] - pressure_old[d]) / dt -
                        view_.sources[d] + held_flux[d];
    vapour_[d] += vapour_rate_[d] * dt;
    if (state_[d] == kFilling) vapour_[d] = 0.0, state_[d] = kFree, moved_ = true;
    volumes.vapour += vapour_rate_[d] * dt;
  }
}

void Cavitation::vapour(std::vector<double>& per_vertex) const {
  per_vertex.assign(view_.mesh.vertex_count(), 0.0);
  for (int v = 0; v < view_.mesh.vertex_count(); ++v)
    if (view_.dof_of_vertex[v] >= 0) per_vertex[v] = vapour_[view_.dof_of_vertex[v]];
}

void Cavitation::archive(StateArchive& a, FlowVolumes& volumes) {
  archive_per_unknown(a, "flow.vapour", vapour_, view_, true);
  archive_per_unknown(a, "flow.vapour_rate", vapour_rate_, view_, true);
  archive_per_unknown(a, "flow.cavitating", state_, view_, true);
  archive_per_unknown(a, "flow.penalty_boost", penalty_boost_, view_, true);
  a.item("flow.vapour_volume", volumes.vapour);
}

}  // namespace hydrofrac
