// The fixed-stress split's state and bookkeeping (see fixed_stress.hpp).
#include "hydrofrac/couple/fixed_stress.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "hydrofrac/mesh/geometry.hpp"

namespace hydrofrac {

FixedStressSplit::FixedStressSplit(FlowSolver& flow) : flow_(flow), view_(flow.view()) {
  const size_t edges = flow_.fractures().count();
  for (auto* v : {&mechanics_pressure_, &fetched_mechanics_pressure_, &start_mechanics_pressure_}) v->assign(edges, 0.0);
  flow_.set_split(this);
}

FixedStressSplit::~FixedStressSplit() { flow_.set_split(nullptr); }

void FixedStressSplit::update_compliance(const std::vector<double>& face_modulus, const std::vector<char>& loaded,
                                         double factor) {
  const FractureEdges& edges = flow_.fractures();
  double length = 0.0, loaded_length = 0.0;
  long open = 0, loaded_count = 0;
  for (int e = 0; e < edges.count(); ++e) {
    if (!(face_modulus[e] > 0.0)) continue;
    length += edges.length[e], ++open;
    if (loaded[e]) loaded_length += edges.length[e], ++loaded_count;
  }
  const long key = open * (edges.count() + 1L) + loaded_count;
  if (key == open_edges_ && !compliance_.empty()) return;
  open_edges_ = key;
  // The crack the fluid loads: a dry joint or an open crack ahead of the fluid adds little to the
  // opening of the wet part (a notch under 0.5 MPa with 1.2 m of dry joints beside it: b 7 x too large).
  if (loaded_length > 0.0) length = loaded_length;
  max_compliance_ = 0.0;
  compliance_.assign(edges.count(), 0.0);
  for (int e = 0; e < edges.count(); ++e) {
    if (!(face_modulus[e] > 0.0)) continue;
    compliance_[e] = factor * M_PI * 0.5 * length / face_modulus[e];
    max_compliance_ = std::max(max_compliance_, compliance_[e]);
  }
  flow_.set_fracture_storage(compliance_);
}

void FixedStressSplit::set_matrix(const ContinuumMesh& mesh, double biot, double drained_bulk_modulus) {
  std::vector<double> storage(view_.dof_count, 0.0);
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const double share = triangle_geometry(mesh, t).area / 3.0 * biot * biot / drained_bulk_modulus;
    for (int a = 0; a < 3; ++a) storage[view_.dof_of_vertex[mesh.triangle_vertices[3 * t + a]]] += share;
  }
  matrix_mechanics_pressure_ = view_.pressure, matrix_fetched_pressure_ = view_.pressure;
  matrix_start_pressure_ = view_.pressure;
  flow_.set_poroelastic(biot, std::move(storage));
}

void FixedStressSplit::mechanics_followed() {
  if (!view_.split_storage.empty()) matrix_mechanics_pressure_ = view_.pressure;
  for (int e = 0; e < view_.edges.count(); ++e) mechanics_pressure_[e] = view_.edge_pressure(e);
}

// The stored opening is w_m + b (p - p_m), (w_m, p_m) the mechanics' state at a fetch and b = dw/dp
// then. At the step-start pressure p_s, going from the last fetch (w0, p0, b0) to this one (w1, p1, b1)
// books w1 - w0 + b1 (p_s - p1) - b0 (p_s - p0) as new opening: b changes as the fracture grows, and
// a new edge had none. The matrix does the same with a constant alpha^2/K_dr.
void FixedStressSplit::anticipate(std::vector<double>& fracture, std::vector<double>& matrix) {
  fetched_mechanics_pressure_ = mechanics_pressure_;
  for (int e = 0; e < view_.edges.count(); ++e) {
    const double start = view_.pressure.empty() ? 0.0 : view_.edge_pressure(e);
    const double now = compliance_.empty() ? 0.0 : compliance_[e];
    const double before = fetched_compliance_.empty() ? 0.0 : fetched_compliance_[e];
    fracture[e] = now * (mechanics_pressure_[e] - start) - before * (start_mechanics_pressure_[e] - start);
  }
  fetched_compliance_ = compliance_;
  if (view_.split_storage.empty()) return;
  for (int d = 0; d < view_.dof_count; ++d)
    matrix[d] = view_.split_storage[d] * (matrix_mechanics_pressure_[d] - matrix_start_pressure_[d]);
  matrix_fetched_pressure_ = matrix_mechanics_pressure_;
}

void FixedStressSplit::begin_step() {
  start_mechanics_pressure_ = fetched_mechanics_pressure_;
  if (!view_.split_storage.empty()) matrix_start_pressure_ = matrix_fetched_pressure_;
}

void FixedStressSplit::save_state(StateSlot slot) {
  saved_[slot] = {fetched_compliance_, fetched_mechanics_pressure_, matrix_fetched_pressure_};
}

void FixedStressSplit::restore_state(StateSlot slot) {
  const Saved& s = saved_[slot];
  fetched_compliance_ = s.fetched_compliance, fetched_mechanics_pressure_ = s.fetched_mechanics_pressure;
  matrix_fetched_pressure_ = s.matrix_fetched_pressure;
}

// Under the names the flow and the coupling stored them by before the split had its own object, so
// that earlier checkpoints restart.
void FixedStressSplit::archive(StateArchive& a) {
  using Named = std::pair<const char*, std::vector<double>*>;
  for (auto [name, values] : {Named{"flow.mechanics_pressure", &mechanics_pressure_},
                              Named{"flow.fetched_mechanics_pressure", &fetched_mechanics_pressure_},
                              Named{"flow.start_mechanics_pressure", &start_mechanics_pressure_}})
    a.item(name, *values, true);
  for (auto [name, values] : {Named{"couple.compliance_by_edge", &compliance_},
                              Named{"flow.fetched_compliance", &fetched_compliance_}})
    a.item(name, *values);
  for (auto [name, values] : {Named{"flow.poro_mechanics_pressure", &matrix_mechanics_pressure_},
                              Named{"flow.poro_fetched_pressure", &matrix_fetched_pressure_},
                              Named{"flow.poro_start_pressure", &matrix_start_pressure_}})  // per unknown, or empty
    archive_per_unknown(a, name, *values, view_);
  a.item("couple.open_edges", open_edges_);
  if (a.loading()) max_compliance_ = compliance_.empty() ? 0.0 : *std::max_element(compliance_.begin(), compliance_.end());
}

}  // namespace hydrofrac
