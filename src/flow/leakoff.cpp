// Leak-off as a sink (uniform and Carter): how much a fracture edge can lose over a step, and the
// complementarity that keeps a sink from pulling a vertex below the formation pressure.
#include <algorithm>
#include <cmath>
#include <vector>

#include "hydrofrac/flow/solver.hpp"

namespace hydrofrac {

double FlowSolver::leakoff_sink_volume(int e, double t0, double t1) const {
  if (!edge_open_[e] || t1 <= t0) return 0.0;
  const double faces_length = edges_.faces[e] * edges_.length[e];
  if (options_.leakoff == Leakoff::Uniform) return faces_length * options_.leakoff_rate * (t1 - t0);
  if (options_.leakoff == Leakoff::Carter) {
    const double exposed = carter_exposure_[e];
    return faces_length * 2.0 * options_.carter_coefficient * (std::sqrt(exposed + t1 - t0) - std::sqrt(exposed));
  }
  return 0.0;
}

double FlowSolver::sink_share(int e) const {
  return 0.5 * (sink_fraction_[dof_of_vertex_[edges_.vertex0[e]]] + sink_fraction_[dof_of_vertex_[edges_.vertex1[e]]]);
}

// The global cap on the sinks (a fracture exposed at t = 0 leaks at a rate that starts infinite): over a
// step they take at most what is pumped in, plus what a deformable fracture holds at the step start,
// shared in proportion. The factor on every sink; the complementarity (settle_sinks) then keeps each
// vertex at or above the formation pressure, with the one-step schemes.
double FlowSolver::leakoff_limit(double t0, double t1) const {
  if (options_.leakoff != Leakoff::Uniform && options_.leakoff != Leakoff::Carter) return 1.0;
  // A prescribed aperture cannot give fluid up; a deformable (coupled) fracture can close onto its fluid.
  const bool deformable = aperture_source_ != scene_aperture_.get();
  double sinks = 0.0, available = deformable ? fracture_fluid_start_ + volumes_.fracture : 0.0;
  // Over the full sinks, whatever the complementarity cuts: the factor stays one per step.
  for (int e = 0; e < edges_.count(); ++e) sinks += leakoff_sink_volume(e, t0, t1);
  for (const FlowWell& well : options_.wells)
    if (well.kind == FlowWell::Kind::Rate) available += well.volume(t0, t1);
  return sinks > available && sinks > 0.0 ? std::max(0.0, available) / sinks : 1.0;
}

// Vertices with a sink, not yet held, whose pressure is below the formation's (beyond round-off).
std::vector<int> FlowSolver::undriven_sinks(const std::vector<double>& pressure, const std::vector<int>& held) const {
  std::vector<char> sinks(dof_count_, 0);
  for (int e = 0; e < edges_.count(); ++e)
    if (leakoff_sink_volume(e, step_start_, time_) > 0.0)
      sinks[dof_of_vertex_[edges_.vertex0[e]]] = sinks[dof_of_vertex_[edges_.vertex1[e]]] = 1;
  for (int d : held) sinks[d] = 0;
  double scale = 0.0;
  for (int d = 0; d < dof_count_; ++d) scale = std::max(scale, std::abs(pressure[d] - formation_pressure_[d]));
  std::vector<int> below;
  for (int d = 0; d < dof_count_; ++d)
    if (sinks[d] && sink_fraction_[d] > 0.0 && pressure[d] < formation_pressure_[d] - 1e-9 * scale) below.push_back(d);
  return below;
}

// The step solved again without the sink of one vertex (the others full): the rise of every pressure.
std::vector<double> FlowSolver::response_without_sink(int dof, const std::vector<double>& base) {
  std::vector<double> fractions = sink_fraction_;
  std::fill(sink_fraction_.begin(), sink_fraction_.end(), 1.0);
  sink_fraction_[dof] = 0.0;
  restore_state(step_start_state_);
  begin_and_solve();
  sink_fraction_ = fractions;
  std::vector<double> rise(dof_count_);
  for (int d = 0; d < dof_count_; ++d) rise[d] = pressure_[d] - base[d];
  return rise;
}

// The fractions of the held vertices' sinks, cut = 1 - fraction in [0, 1]: p = base + sum cut_k rise_k
// is the formation pressure at each held vertex with 0 < cut < 1; cut = 1 where even no sink leaves it
// below, cut = 0 where the full sink leaves it above. rise_k = J^-1 (sink of k) with J symmetric
// positive definite, so projected Gauss-Seidel converges (it minimises a convex quadratic on the box).
void FlowSolver::hold_at_formation(const std::vector<int>& held, const std::vector<std::vector<double>>& rise,
                                   const std::vector<double>& base, std::vector<double>& predicted) {
  const int n = static_cast<int>(held.size());
  std::vector<double> cut(n);
  for (int i = 0; i < n; ++i) cut[i] = 1.0 - sink_fraction_[held[i]];
  for (int sweep = 0; sweep < 20000; ++sweep) {
    double change = 0.0;
    for (int i = 0; i < n; ++i) {
      const int d = held[i];
      if (rise[i][d] <= 0.0) continue;  // its sink does not reach its own pressure (cannot happen for J SPD)
      double residual = base[d] - formation_pressure_[d];
      for (int k = 0; k < n; ++k) residual += cut[k] * rise[k][d];
      const double next = std::clamp(cut[i] - residual / rise[i][d], 0.0, 1.0);
      change = std::max(change, std::abs(next - cut[i]));
      cut[i] = next;
    }
    if (change < 1e-13) break;
  }
  predicted = base;
  for (int i = 0; i < n; ++i) {
    sink_fraction_[held[i]] = 1.0 - cut[i];
    for (int d = 0; d < dof_count_; ++d) predicted[d] += cut[i] * rise[i][d];
  }
}

}  // namespace hydrofrac
