// The complementarity of the leak-off sinks: at every vertex with a sink, p >= p_formation, and the
// sink is cut below its full value only where p = p_formation. The step is solved with every sink
// full; each vertex that this leaves below the formation pressure is held there: the pressure is
// affine in the sinks, so one more solve per held vertex gives its response, a small dense problem
// the fractions, and a last solve the step with them.
#include <algorithm>
#include <cmath>
#include <vector>

#include "hydrofrac/flow/leakoff.hpp"

namespace hydrofrac {

void LeakoffSinks::settle(StepRedo& redo) {
  constexpr size_t most_held = 64;  // beyond, the rest are switched off without their responses
  const std::vector<double> base = view_.pressure;
  std::vector<double> predicted = base;
  std::vector<int> held;
  std::vector<std::vector<double>> rise;  // per held vertex: the pressure rise, per dof, without its sink
  for (int round = 0; round < 16; ++round) {
    const std::vector<int> fresh = undriven(predicted, held);
    if (fresh.empty()) break;
    for (int d : fresh) {
      if (held.size() == most_held) {
        sink_fraction_[d] = 0.0;
        continue;
      }
      rise.push_back(response_without_sink(d, base, redo));
      held.push_back(d);
    }
    hold_at_formation(held, rise, base, predicted);
  }
  if (!held.empty()) redo.solve_again();
}

// Vertices with a sink, not yet held, whose pressure is below the formation's (beyond round-off).
std::vector<int> LeakoffSinks::undriven(const std::vector<double>& pressure, const std::vector<int>& held) const {
  const int dofs = view_.dof_count;
  std::vector<char> sinks(dofs, 0);
  for (int e = 0; e < view_.edges.count(); ++e)
    if (sink_volume(e, view_.step_start, view_.time) > 0.0)
      sinks[view_.dof_of_vertex[view_.edges.vertex0[e]]] = sinks[view_.dof_of_vertex[view_.edges.vertex1[e]]] = 1;
  for (int d : held) sinks[d] = 0;
  double scale = 0.0;
  for (int d = 0; d < dofs; ++d) scale = std::max(scale, std::abs(pressure[d] - formation_pressure_[d]));
  std::vector<int> below;
  for (int d = 0; d < dofs; ++d)
    if (sinks[d] && sink_fraction_[d] > 0.0 && pressure[d] < formation_pressure_[d] - 1e-9 * scale) below.push_back(d);
  return below;
}

// The step solved again without the sink of one vertex (the others full): the rise of every pressure.
std::vector<double> LeakoffSinks::response_without_sink(int dof, const std::vector<double>& base, StepRedo& redo) {
  std::vector<double> fractions = sink_fraction_;
  std::fill(sink_fraction_.begin(), sink_fraction_.end(), 1.0);
  sink_fraction_[dof] = 0.0;
  redo.solve_again();
  sink_fraction_ = fractions;
  std::vector<double> rise(view_.dof_count);
  for (int d = 0; d < view_.dof_count; ++d) rise[d] = view_.pressure[d] - base[d];
  return rise;
}

// The fractions of the held vertices' sinks, cut = 1 - fraction in [0, 1]: p = base + sum cut_k rise_k
// is the formation pressure at each held vertex with 0 < cut < 1; cut = 1 where even no sink leaves it
// below, cut = 0 where the full sink leaves it above. rise_k = J^-1 (sink of k) with J symmetric
// positive definite, so projected Gauss-Seidel converges (it minimises a convex quadratic on the box).
void LeakoffSinks::hold_at_formation(const std::vector<int>& held, const std::vector<std::vector<double>>& rise,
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
    for (int d = 0; d < view_.dof_count; ++d) predicted[d] += cut[i] * rise[i][d];
  }
}

}  // namespace hydrofrac
