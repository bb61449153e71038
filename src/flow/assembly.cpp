// Assembly of the flow operator (P1 Darcy triangles + cubic-law edges), the storage and the sources.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/flow/solver.hpp"

namespace hydrofrac {

namespace {
struct TriangleGeometry {
  double area;
  double dndx[3], dndy[3];
};

TriangleGeometry triangle_geometry(const ContinuumMesh& mesh, int t) {
  const int* v = &mesh.triangle_vertices[3 * t];
  const double x0 = mesh.vertex_x[v[0]], y0 = mesh.vertex_y[v[0]];
  const double x1 = mesh.vertex_x[v[1]], y1 = mesh.vertex_y[v[1]];
  const double x2 = mesh.vertex_x[v[2]], y2 = mesh.vertex_y[v[2]];
  const double twice_area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
  TriangleGeometry g;
  g.area = 0.5 * twice_area;
  g.dndx[0] = (y1 - y2) / twice_area, g.dndy[0] = (x2 - x1) / twice_area;
  g.dndx[1] = (y2 - y0) / twice_area, g.dndy[1] = (x0 - x2) / twice_area;
  g.dndx[2] = (y0 - y1) / twice_area, g.dndy[2] = (x1 - x0) / twice_area;
  return g;
}

// Conductance matrix A grad(N_a) . (k/mu) grad(N_b) of one triangle.
void triangle_conductance(const TriangleGeometry& g, const MatrixProperties& m, double viscosity, double k[3][3]) {
  const double kxx = m.permeability[0] / viscosity, kyy = m.permeability[1] / viscosity;
  const double kxy = m.permeability[2] / viscosity;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      k[a][b] = g.area * (g.dndx[a] * (kxx * g.dndx[b] + kxy * g.dndy[b]) +
                          g.dndy[a] * (kxy * g.dndx[b] + kyy * g.dndy[b]));
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}
}  // namespace

void FlowSolver::set_poroelastic(double biot, double drained_bulk_modulus) {
  if (options_.leakoff != Leakoff::Darcy) throw Error("set_poroelastic: needs the darcy matrix flow");
  biot_ = biot;
  poro_storage_.assign(dof_count_, 0.0);
  for (int t = 0; t < mesh_.triangle_count(); ++t) {
    const double share = triangle_geometry(mesh_, t).area / 3.0 * biot * biot / drained_bulk_modulus;
    for (int a = 0; a < 3; ++a) poro_storage_[dof_of_vertex_[mesh_.triangle_vertices[3 * t + a]]] += share;
  }
  for (auto* v : {&strain_given_, &strain_fetched_, &strain_old_, &strain_rate_, &poro_anticipated_})
    v->assign(dof_count_, 0.0);
  poro_mechanics_pressure_ = pressure_, poro_fetched_pressure_ = pressure_, poro_start_pressure_ = pressure_;
  operator_dirty_ = true;
  assemble_operator();
}

void FlowSolver::set_volumetric_strain(const std::vector<double>& strain) {
  if (poro_storage_.empty()) return;
  std::fill(strain_given_.begin(), strain_given_.end(), 0.0);
  for (int t = 0; t < mesh_.triangle_count(); ++t) {
    const double share = biot_ * strain[t] * triangle_geometry(mesh_, t).area / 3.0;
    for (int a = 0; a < 3; ++a) strain_given_[dof_of_vertex_[mesh_.triangle_vertices[3 * t + a]]] += share;
  }
}

void FlowSolver::build_matrix_terms() {
  if (options_.leakoff != Leakoff::Darcy) return;
  const double gx = options_.gravity[0] * options_.fluid_density, gy = options_.gravity[1] * options_.fluid_density;
  for (int t = 0; t < mesh_.triangle_count(); ++t) {
    const MatrixProperties& m = options_.properties_of(t);
    TriangleGeometry g = triangle_geometry(mesh_, t);
    const double qx = (m.permeability[0] * gx + m.permeability[2] * gy) / options_.viscosity;
    const double qy = (m.permeability[2] * gx + m.permeability[1] * gy) / options_.viscosity;
    for (int a = 0; a < 3; ++a) {
      int d = dof_of_vertex_[mesh_.triangle_vertices[3 * t + a]];
      matrix_storage_[d] += m.storage * g.area / 3.0;
      if (options_.gravity_on) gravity_source_[d] += g.area * (g.dndx[a] * qx + g.dndy[a] * qy);
    }
  }
}

void FlowSolver::triangle_conductance_of(int triangle, double k[3][3]) const {
  triangle_conductance(triangle_geometry(mesh_, triangle), options_.properties_of(triangle), options_.viscosity, k);
}

double FlowSolver::dirichlet_value(int dof, double t) const {
  const int source = dirichlet_source_[dof], v = vertex_of_dof_[dof];
  const Expression& value =
      source >= 0 ? options_.boundaries[source].value : options_.wells[-2 - source].pressure;
  return value(mesh_.vertex_x[v], mesh_.vertex_y[v], t);
}

void FlowSolver::update_apertures(double t) {
  aperture_source_->apertures(t, edges_, aperture_.data());
  const double span = t - step_start_;
  bool changed = false;
  for (int e = 0; e < edges_.count(); ++e) edge_open_now_[e] = aperture_[e] > 0.0;
  // Within a step, an open edge that no source reaches (through open edges, or the matrix) is dry: the
  // fluid has not got there, so its opening is void, not fluid. It keeps the fluid it held, and with it
  // its pressure, until it joins; then the flow fills the void. (Left to the solve, an isolated opening
  // part would be given a suction that nothing in the rock could exert.)
  std::vector<char> wet;
  if (span > 0.0) wet_edges(wet);
  // The stored opening is w_m + b (p - p_m), (w_m, p_m) the mechanics' state at a fetch and b = dw/dp
  // then. At the step-start pressure p_s, going from the last fetch (w0, p0, b0) to this one (w1, p1, b1)
  // books w1 - w0 + b1 (p_s - p1) - b0 (p_s - p0) as new opening: b changes as the fracture grows, and
  // a new edge had none.
  fetched_mechanics_pressure_ = mechanics_pressure_;
  for (int e = 0; e < edges_.count(); ++e) {
    const double start = pressure_.empty() ? 0.0
                                           : 0.5 * (pressure_[dof_of_vertex_[edges_.vertex0[e]]] +
                                                    pressure_[dof_of_vertex_[edges_.vertex1[e]]]);
    const double now = compliance_.empty() ? 0.0 : compliance_[e];
    const double before = fetched_compliance_.empty() ? 0.0 : fetched_compliance_[e];
    anticipated_[e] = now * (mechanics_pressure_[e] - start) - before * (start_mechanics_pressure_[e] - start);
    if (!wet.empty() && edge_open_now_[e] && !wet[e]) aperture_[e] = aperture_old_[e], anticipated_[e] = 0.0;
  }
  fetched_compliance_ = compliance_;
  fetch_hole_volumes(span);
  // The same for the matrix (poroelastic), per vertex, with a constant alpha^2/K_dr.
  if (!poro_storage_.empty()) {
    for (int d = 0; d < dof_count_; ++d) {
      poro_anticipated_[d] = poro_storage_[d] * (poro_mechanics_pressure_[d] - poro_start_pressure_[d]);
      strain_rate_[d] = span > 0.0 ? (strain_given_[d] - strain_old_[d] - poro_anticipated_[d]) / span : 0.0;
    }
    strain_fetched_ = strain_given_;
    poro_fetched_pressure_ = poro_mechanics_pressure_;
  }
  for (int e = 0; e < edges_.count(); ++e) {
    const double raw = aperture_[e];
    if (!std::isfinite(raw))
      throw InputError("the aperture (-flow_aperture = \"" + options_.aperture.text() + "\") is not finite at (" +
                       format_number(edges_.mid_x[e]) + ", " + format_number(edges_.mid_y[e]) + ") m, t = " +
                       format_number(t) + " s");
    if (raw > 0.0 && !edge_open_[e] && (wet.empty() || wet[e])) edge_open_[e] = 1;  // leak-off starts with the fluid
    aperture_[e] = std::max(raw, options_.min_aperture);  // never negative
    aperture_rate_[e] = span > 0.0 ? (aperture_[e] - aperture_old_[e] - anticipated_[e]) / span : 0.0;
    changed |= aperture_[e] != assembled_aperture_[e];
  }
  for (const Borehole& b : boreholes_) changed |= b.volume != b.volume_old;  // its storage V c_f
  if (changed || operator_dirty_ || operator_terms_moved_) assemble_operator();
}

void FlowSolver::assemble_operator() {
  LogEventScope scope(events_.flow_assemble);
  const double twelve_mu = 12.0 * options_.viscosity;
  auto is_dirichlet = [&](int d) { return dirichlet_source_[d] != -1; };
  auto owned = [&](int d) { return d >= first_ && d < last_; };
  // Conductance diagonal and fracture storage of every unknown (redundant on each rank: O(fractures)).
  std::vector<double> diagonal(dof_count_, 0.0);
  std::fill(fracture_storage_.begin(), fracture_storage_.end(), 0.0);
  std::vector<double> edge_conductance(edges_.count());
  for (int e = 0; e < edges_.count(); ++e) {
    const double w = aperture_[e];
    edge_conductance[e] = w * w * w / (twelve_mu * edges_.length[e]);
    const double storage =
        0.5 * (w * options_.fluid_compressibility + (compliance_.empty() ? 0.0 : compliance_[e])) * edges_.length[e];
    for (int v : {edges_.vertex0[e], edges_.vertex1[e]}) {
      diagonal[dof_of_vertex_[v]] += edge_conductance[e];
      fracture_storage_[dof_of_vertex_[v]] += storage;
    }
  }
  for (const Borehole& b : boreholes_) fracture_storage_[b.dof] += b.volume * options_.fluid_compressibility;
  if (options_.leakoff == Leakoff::Darcy && matrix_diagonal_.empty()) {
    matrix_diagonal_.assign(dof_count_, 0.0);
    for (int t = 0; t < mesh_.triangle_count(); ++t) {
      double k[3][3];
      triangle_conductance(triangle_geometry(mesh_, t), options_.properties_of(t), options_.viscosity, k);
      for (int a = 0; a < 3; ++a) matrix_diagonal_[dof_of_vertex_[mesh_.triangle_vertices[3 * t + a]]] += k[a][a];
    }
  }
  for (size_t d = 0; d < matrix_diagonal_.size(); ++d) diagonal[d] += matrix_diagonal_[d];
  if (operator_dirty_) {  // the scale of the Dirichlet rows: a typical conductance, fixed after the first assembly
    double sum = 0.0;
    int count = 0;
    for (double k : diagonal)
      if (k > 0.0) sum += k, ++count;
    double storage_sum = std::accumulate(matrix_storage_.begin(), matrix_storage_.end(), 0.0) +
                         std::accumulate(fracture_storage_.begin(), fracture_storage_.end(), 0.0);
    dirichlet_scale_ = count ? sum / count : (storage_sum > 0.0 ? storage_sum / dof_count_ / first_dt_ : 1.0);
  }

  HF_PETSC(MatZeroEntries(operator_));
  lift_.clear();
  dirichlet_rows_.clear();
  auto add_owned = [&](int a, int b, double k) {
    if (!owned(a) || is_dirichlet(a)) return;
    if (is_dirichlet(b)) {
      lift_.push_back({a, b, k});
      return;
    }
    HF_PETSC(MatSetValue(operator_, a, b, k, ADD_VALUES));
  };
  auto add_dirichlet_row = [&](int a, int b, double k) {
    if (is_dirichlet(a)) dirichlet_rows_.push_back({a, b, k});
  };
  for (int t : local_triangles_) {
    double k[3][3];
    triangle_conductance(triangle_geometry(mesh_, t), options_.properties_of(t), options_.viscosity, k);
    const int* v = &mesh_.triangle_vertices[3 * t];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) add_owned(dof_of_vertex_[v[a]], dof_of_vertex_[v[b]], k[a][b]);
  }
  for (int t : dirichlet_triangles_) {
    double k[3][3];
    triangle_conductance(triangle_geometry(mesh_, t), options_.properties_of(t), options_.viscosity, k);
    const int* v = &mesh_.triangle_vertices[3 * t];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) add_dirichlet_row(dof_of_vertex_[v[a]], dof_of_vertex_[v[b]], k[a][b]);
  }
  for (int e = 0; e < edges_.count(); ++e) {
    const int a = dof_of_vertex_[edges_.vertex0[e]], b = dof_of_vertex_[edges_.vertex1[e]];
    const double c = edge_conductance[e];
    for (auto [row, column, value] : {Coupling{a, a, c}, Coupling{a, b, -c}, Coupling{b, b, c}, Coupling{b, a, -c}}) {
      add_dirichlet_row(row, column, value);
      if (std::binary_search(local_edges_.begin(), local_edges_.end(), e)) add_owned(row, column, value);
    }
  }
  for (int d = first_; d < last_; ++d)
    if (is_dirichlet(d)) HF_PETSC(MatSetValue(operator_, d, d, dirichlet_scale_, ADD_VALUES));
  add_perforation_operator();
  if (cavitation_on()) collect_held_rows(edge_conductance), set_cavitation_penalty(diagonal);
  for (int d = first_; d < last_ && cavitation_on(); ++d)
    if (cavitating_[d] == kHeld) HF_PETSC(MatSetValue(operator_, d, d, cavitation_penalty_[d], ADD_VALUES));
  HF_PETSC(MatAssemblyBegin(operator_, MAT_FINAL_ASSEMBLY));
  HF_PETSC(MatAssemblyEnd(operator_, MAT_FINAL_ASSEMBLY));
  find_floating_parts(edge_conductance);

  PetscScalar* storage = nullptr;
  HF_PETSC(VecGetArray(storage_, &storage));
  for (int d = first_; d < last_; ++d)
    storage[d - first_] = is_dirichlet(d) ? 0.0
                                          : matrix_storage_[d] + fracture_storage_[d] + regularised_[d] +
                                                (poro_storage_.empty() ? 0.0 : poro_storage_[d]);
  HF_PETSC(VecRestoreArray(storage_, &storage));
  assembled_aperture_ = aperture_;
  operator_dirty_ = operator_terms_moved_ = false;
}

// A connected set of unknowns with no storage and no pressure condition has no defined pressure: hold
// it with a small storage (its pressure then stays put), or stop when fluid is injected into it.
// Union-find over the unknowns joined by the listed fracture edges and by permeable triangles (darcy).
std::vector<int> FlowSolver::connected_parts(const std::vector<char>& edge_joins) const {
  std::vector<int> parent(dof_count_);
  std::iota(parent.begin(), parent.end(), 0);
  auto unite = [&](int a, int b) { parent[find_root(parent, a)] = find_root(parent, b); };
  for (int e = 0; e < edges_.count(); ++e)
    if (edge_joins[e]) unite(dof_of_vertex_[edges_.vertex0[e]], dof_of_vertex_[edges_.vertex1[e]]);
  for (const PerforatedWell& p : perforated_)  // joined through the wellbore
    for (int d : well_dofs_[p.well]) unite(d, well_dofs_[p.well].front());
  if (options_.leakoff == Leakoff::Darcy)
    for (int t = 0; t < mesh_.triangle_count(); ++t) {
      const MatrixProperties& m = options_.properties_of(t);
      if (m.permeability[0] <= 0.0 && m.permeability[1] <= 0.0) continue;
      const int* v = &mesh_.triangle_vertices[3 * t];
      unite(dof_of_vertex_[v[0]], dof_of_vertex_[v[1]]);
      unite(dof_of_vertex_[v[0]], dof_of_vertex_[v[2]]);
    }
  return parent;
}

void FlowSolver::find_floating_parts(const std::vector<double>& edge_conductance) {
  std::vector<char> conducts(edges_.count());
  for (int e = 0; e < edges_.count(); ++e) conducts[e] = edge_conductance[e] > 0.0;
  std::vector<int> parent = connected_parts(conducts);
  std::vector<char> held(dof_count_, 0), fed(dof_count_, 0);
  for (int d = 0; d < dof_count_; ++d) {
    int root = find_root(parent, d);
    const double poro = poro_storage_.empty() ? 0.0 : poro_storage_[d];
    if (dirichlet_source_[d] != -1 || matrix_storage_[d] + fracture_storage_[d] + poro > 0.0) held[root] = 1;
    if (cavitation_on() && cavitating_[d] == kHeld) held[root] = 1;
  }
  for (size_t w = 0; w < well_dofs_.size(); ++w)
    if (options_.wells[w].kind == FlowWell::Kind::Rate)
      for (int d : well_dofs_[w]) fed[find_root(parent, d)] = 1;
  for (int v : flux_vertex_) fed[find_root(parent, dof_of_vertex_[v])] = 1;
  const double regularising = dirichlet_scale_ * first_dt_;
  closed_and_fed_.clear();
  for (int d = 0; d < dof_count_; ++d) {
    int root = find_root(parent, d);
    regularised_[d] = held[root] ? 0.0 : regularising;
    if (!held[root] && fed[root] && closed_and_fed_.empty()) {
      int v = vertex_of_dof_[d];
      closed_and_fed_ = "fluid is injected into a closed region with no storage and no pressure condition (near (" +
                        format_number(mesh_.vertex_x[v]) + ", " + format_number(mesh_.vertex_y[v]) +
                        ") m): set -flow_fluid_compressibility, a matrix storage, or a pressure condition";
    }
  }
}

void FlowSolver::wet_edges(std::vector<char>& wet) const {
  std::vector<int> parent = connected_parts(edge_open_now_);
  std::vector<char> fed(dof_count_, 0);
  for (int d = 0; d < dof_count_; ++d)
    if (dirichlet_source_[d] != -1) fed[find_root(parent, d)] = 1;
  for (const std::vector<int>& dofs : well_dofs_)
    for (int d : dofs) fed[find_root(parent, d)] = 1;
  for (int v : flux_vertex_) fed[find_root(parent, dof_of_vertex_[v])] = 1;
  wet.assign(edges_.count(), 0);
  for (int e = 0; e < edges_.count(); ++e)
    wet[e] = edge_open_now_[e] && fed[find_root(parent, dof_of_vertex_[edges_.vertex0[e]])];
}

// Step averages over [t0, t1] of the wells, flux conditions, sinks, opening rate and gravity, per unknown.
void FlowSolver::compute_sources(double t0, double t1) {
  std::copy(gravity_source_.begin(), gravity_source_.end(), sources_.begin());
  const double span = t1 - t0, limit = leakoff_limit(t0, t1);
  for (size_t w = 0; w < options_.wells.size(); ++w) {
    const FlowWell& well = options_.wells[w];
    if (well.kind != FlowWell::Kind::Rate || well.perforation_friction > 0.0) continue;
    const double rate = well.mean_rate(t0, t1);
    for (size_t k = 0; k < well_dofs_[w].size(); ++k) sources_[well_dofs_[w][k]] += rate * well_shares_[w][k];
  }
  add_perforation_sources(t0, t1);
  for (int d = 0; d < dof_count_ && cavitation_on(); ++d)  // the vapour filled (the hold's pull: assemble_rhs)
    if (cavitating_[d] == kFilling && span > 0.0) sources_[d] -= vapour_[d] / span;
  for (size_t k = 0; k < flux_vertex_.size(); ++k) {
    const int v = flux_vertex_[k];
    sources_[dof_of_vertex_[v]] +=
        options_.boundaries[flux_condition_[k]].value(mesh_.vertex_x[v], mesh_.vertex_y[v], t1) * flux_weight_[k];
  }
  for (size_t d = 0; d < strain_rate_.size(); ++d) sources_[d] -= strain_rate_[d];
  for (const Borehole& b : boreholes_) sources_[b.dof] -= b.rate;  // a hole that grows takes fluid
  const double rho = options_.fluid_density, twelve_mu = 12.0 * options_.viscosity;
  for (int e = 0; e < edges_.count(); ++e) {
    const int a = dof_of_vertex_[edges_.vertex0[e]], b = dof_of_vertex_[edges_.vertex1[e]];
    double sink = 0.0;
    if (options_.leakoff == Leakoff::Uniform || options_.leakoff == Leakoff::Carter)
      sink = span > 0.0 ? limit * leakoff_sink_volume(e, t0, t1) / span
                        : (edge_open_[e] && options_.leakoff == Leakoff::Uniform
                               ? edges_.faces[e] * edges_.length[e] * options_.leakoff_rate
                               : 0.0);
    const double opening = aperture_rate_[e] * edges_.length[e];
    sources_[a] -= 0.5 * (sink * sink_fraction_[a] + opening);
    sources_[b] -= 0.5 * (sink * sink_fraction_[b] + opening);
    if (options_.gravity_on) {
      const double w = aperture_[e];
      const double along = rho * (options_.gravity[0] * edges_.tangent_x[e] + options_.gravity[1] * edges_.tangent_y[e]);
      const double flux = w * w * w / twelve_mu * along;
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
  for (int d = first_; d < last_ && cavitation_on(); ++d)  // kept out of sources_: the void is their balance
    if (cavitating_[d] == kHeld) f[d - first_] += cavitation_penalty_[d] * options_.cavitation_pressure;
  for (const Coupling& c : lift_) f[c.row - first_] -= c.value * dirichlet_value(c.column, t);
  HF_PETSC(VecRestoreArray(rhs, &f));
}

}  // namespace hydrofrac
