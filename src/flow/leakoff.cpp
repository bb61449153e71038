#include "hydrofrac/flow/leakoff.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hydrofrac {

bool LeakoffSinks::wanted(const FlowOptions& options) {
  return options.leakoff == Leakoff::Uniform || options.leakoff == Leakoff::Carter;
}

LeakoffSinks::LeakoffSinks(const FlowView& view)
    : FlowFeature(view), carter_exposure_(view.edges.count(), 0.0), sink_rate_(view.edges.count(), 0.0) {}

void LeakoffSinks::start() {
  sink_fraction_.assign(view_.dof_count, 1.0);
  formation_pressure_.resize(view_.dof_count);
  for (int d = 0; d < view_.dof_count; ++d) {
    const int v = view_.vertex_of_dof[d];
    formation_pressure_[d] = view_.options.initial_pressure(view_.mesh.vertex_x[v], view_.mesh.vertex_y[v], 0.0);
  }
}

double LeakoffSinks::sink_volume(int e, double t0, double t1) const {
  if (!view_.edge_open[e] || t1 <= t0) return 0.0;
  const FlowOptions& o = view_.options;
  const double faces_length = view_.edges.faces[e] * view_.edges.length[e];
  if (o.leakoff == Leakoff::Uniform) return faces_length * o.leakoff_rate * (t1 - t0);
  const double exposed = carter_exposure_[e];
  return faces_length * 2.0 * o.carter_coefficient * (std::sqrt(exposed + t1 - t0) - std::sqrt(exposed));
}

double LeakoffSinks::sink_share(int e) const {
  const FractureEdges& edges = view_.edges;
  return 0.5 * (sink_fraction_[view_.dof_of_vertex[edges.vertex0[e]]] +
                sink_fraction_[view_.dof_of_vertex[edges.vertex1[e]]]);
}

// The global cap on the sinks (a fracture exposed at t = 0 leaks at a rate that starts infinite): over a
// step they take at most what is pumped in, plus what a deformable fracture holds at the step start,
// shared in proportion. The factor on every sink; the complementarity (settle) then keeps each
// vertex at or above the formation pressure, with the one-step schemes.
double LeakoffSinks::limit(double t0, double t1) const {
  // A prescribed aperture cannot give fluid up; a deformable (coupled) fracture can close onto its fluid.
  double sinks = 0.0, available = view_.deformable_fractures ? view_.fracture_fluid_start + view_.volumes.fracture : 0.0;
  // Over the full sinks, whatever the complementarity cuts: the factor stays one per step.
  for (int e = 0; e < view_.edges.count(); ++e) sinks += sink_volume(e, t0, t1);
  for (const FlowWell& well : view_.options.wells)
    if (well.kind == FlowWell::Kind::Rate) available += well.volume(t0, t1);
  return sinks > available && sinks > 0.0 ? std::max(0.0, available) / sinks : 1.0;
}

void LeakoffSinks::add_edge_sinks(double t0, double t1, std::vector<double>& at_vertex0,
                                  std::vector<double>& at_vertex1) {
  const FractureEdges& edges = view_.edges;
  const double span = t1 - t0, cap = cap_ = limit(t0, t1);
  for (int e = 0; e < edges.count(); ++e) {
    const double sink = span > 0.0 ? cap * sink_volume(e, t0, t1) / span
                                   : (view_.edge_open[e] && view_.options.leakoff == Leakoff::Uniform
                                          ? edges.faces[e] * edges.length[e] * view_.options.leakoff_rate
                                          : 0.0);
    at_vertex0[e] += sink * sink_fraction_[view_.dof_of_vertex[edges.vertex0[e]]];
    at_vertex1[e] += sink * sink_fraction_[view_.dof_of_vertex[edges.vertex1[e]]];
  }
}

void LeakoffSinks::new_step() {
  if (view_.one_step_scheme) std::fill(sink_fraction_.begin(), sink_fraction_.end(), 1.0);
}

void LeakoffSinks::account(double t0, double t1, FlowVolumes& volumes) {
  const double dt = t1 - t0;
  for (int e = 0; e < view_.edges.count(); ++e) {
    const double taken = cap_ * sink_share(e), sunk = taken * sink_volume(e, t0, t1);
    volumes.leaked += sunk;
    sink_rate_[e] = dt > 0.0 ? sunk / (dt * view_.edges.length[e]) : 0.0;
    if (view_.options.leakoff == Leakoff::Carter && view_.edge_open[e] && taken > 0.0) {  // the clock runs by what was taken
      const double root = std::sqrt(carter_exposure_[e]);
      const double advanced = root + taken * (std::sqrt(carter_exposure_[e] + dt) - root);
      carter_exposure_[e] = advanced * advanced;
    }
  }
}

void LeakoffSinks::archive(StateArchive& a, FlowVolumes&) {
  a.item("flow.carter_exposure", carter_exposure_, true);
  a.item("flow.sink_rate", sink_rate_, true);
}

}  // namespace hydrofrac
