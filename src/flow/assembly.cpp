// Assembly of the flow operator (P1 Darcy triangles + cubic-law edges + the features' terms) and the
// storage, from the apertures fetched with the fixed-stress bookkeeping.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/flow/solver.hpp"
#include "hydrofrac/mesh/geometry.hpp"

namespace hydrofrac {

namespace {
// Conductance matrix A grad(N_a) . (k/mu) grad(N_b) of one triangle.
void triangle_conductance(const TriangleGeometry& g, const MatrixProperties& m, double viscosity, double k[3][3]) {
  const double kxx = m.permeability[0] / viscosity, kyy = m.permeability[1] / viscosity;
  const double kxy = m.permeability[2] / viscosity;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      k[a][b] = g.area * (g.dndx[a] * (kxx * g.dndx[b] + kxy * g.dndy[b]) +
                          g.dndy[a] * (kxy * g.dndx[b] + kyy * g.dndy[b]));
}
}  // namespace

void FlowSolver::set_poroelastic(double biot, std::vector<double> split_storage) {
  if (options_.leakoff != Leakoff::Darcy) throw Error("set_poroelastic: needs the darcy matrix flow");
  if (split_storage.size() != static_cast<size_t>(dof_count_))
    throw Error("set_poroelastic: one storage value per unknown is needed");
  biot_ = biot;
  split_matrix_storage_ = std::move(split_storage);
  for (auto* v : {&strain_given_, &strain_fetched_, &strain_old_, &strain_rate_, &matrix_anticipated_})
    v->assign(dof_count_, 0.0);
  operator_dirty_ = true;
  assemble_operator();
}

void FlowSolver::set_volumetric_strain(const std::vector<double>& strain) {
  if (strain_given_.empty()) return;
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

void FlowSolver::update_apertures(double t) {
  aperture_source_->apertures(t, edges_, aperture_.data());
  const double span = t - step_start_;
  for (int e = 0; e < edges_.count(); ++e) edge_open_now_[e] = aperture_[e] > 0.0;
  // Within a step, an open edge that no source reaches (through open edges, or the matrix) is dry: the
  // fluid has not got there, so its opening is void, not fluid. It keeps the fluid it held, and with it
  // its pressure, until it joins; then the flow fills the void. (Left to the solve, an isolated opening
  // part would be given a suction that nothing in the rock could exert.)
  std::vector<char> wet;
  if (span > 0.0) wet_edges(wet);
  anticipate_opening(wet);
  for (FlowFeature* feature : features_) feature->fetch(*aperture_source_, span);
  pass_matrix_strain(span);
  const bool changed = clip_apertures(t, span, wet);
  if (changed || operator_dirty_ || operator_terms_moved_ || operator_moved()) assemble_operator();
}

// What the split's storage already holds of the new openings (and strains); an open edge the fluid has
// not reached keeps its aperture (fluid lag) and stores nothing.
void FlowSolver::anticipate_opening(const std::vector<char>& wet) {
  if (split_)
    split_->anticipate(anticipated_, matrix_anticipated_);
  else
    std::fill(anticipated_.begin(), anticipated_.end(), 0.0);
  for (int e = 0; e < edges_.count(); ++e)
    if (!wet.empty() && edge_open_now_[e] && !wet[e]) aperture_[e] = aperture_old_[e], anticipated_[e] = 0.0;
}

// Poroelastic: the strain's new fluid content less the split's share, as a source over the span.
void FlowSolver::pass_matrix_strain(double span) {
  if (strain_given_.empty()) return;
  for (int d = 0; d < dof_count_; ++d)
    strain_rate_[d] = span > 0.0 ? (strain_given_[d] - strain_old_[d] - matrix_anticipated_[d]) / span : 0.0;
  strain_fetched_ = strain_given_;
}

bool FlowSolver::clip_apertures(double t, double span, const std::vector<char>& wet) {
  bool changed = false;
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
  return changed;
}

void FlowSolver::set_edge_viscosity(std::vector<double> viscosity) {
  if (!viscosity.empty() && viscosity.size() != static_cast<size_t>(edges_.count()))
    throw Error("set_edge_viscosity: one value per fracture edge is needed");
  if (viscosity == edge_viscosity_) return;
  edge_viscosity_ = std::move(viscosity);
  operator_terms_moved_ = true;  // assembled again before the next step
}

void FlowSolver::set_fracture_expansion(std::vector<double> rate) {
  if (!rate.empty() && rate.size() != static_cast<size_t>(edges_.count()))
    throw Error("set_fracture_expansion: one value per fracture edge is needed");
  expansion_ = std::move(rate);
}

void FlowSolver::set_matrix_expansion(const std::vector<double>& vertex_rate) {
  if (!vertex_rate.empty() && vertex_rate.size() != static_cast<size_t>(mesh_.vertex_count()))
    throw Error("set_matrix_expansion: one value per vertex is needed");
  matrix_expansion_.assign(vertex_rate.empty() ? 0 : dof_count_, 0.0);
  for (size_t v = 0; v < vertex_rate.size(); ++v)
    if (dof_of_vertex_[v] >= 0) matrix_expansion_[dof_of_vertex_[v]] += vertex_rate[v];
}

bool FlowSolver::operator_moved() const {
  for (const FlowFeature* feature : features_)
    if (feature->operator_moved()) return true;
  return false;
}

void FlowSolver::assemble_operator() {
  LogEventScope scope(events_.flow_assemble);
  std::vector<double>& edge_conductance = fracture_conductance_;
  edge_conductance.resize(edges_.count());
  const std::vector<double> diagonal = conductance_diagonal(edge_conductance);
  if (operator_dirty_) set_dirichlet_scale(diagonal);
  HF_PETSC(MatZeroEntries(operator_));
  add_conductances(edge_conductance);
  add_feature_terms(edge_conductance, diagonal);
  HF_PETSC(MatAssemblyBegin(operator_, MAT_FINAL_ASSEMBLY));
  HF_PETSC(MatAssemblyEnd(operator_, MAT_FINAL_ASSEMBLY));
  find_floating_parts(edge_conductance);
  set_storage_vector();
  assembled_aperture_ = aperture_;
  operator_dirty_ = operator_terms_moved_ = false;
  for (FlowFeature* feature : features_) feature->assembled();
}

// Conductance diagonal and fracture storage of every unknown (redundant on each rank: O(fractures)).
std::vector<double> FlowSolver::conductance_diagonal(std::vector<double>& edge_conductance) {
  std::vector<double> diagonal(dof_count_, 0.0);
  std::fill(fracture_storage_.begin(), fracture_storage_.end(), 0.0);
  for (int e = 0; e < edges_.count(); ++e) {
    const double w = aperture_[e];
    edge_conductance[e] = w * w * w / (12.0 * edge_viscosity(e) * edges_.length[e]);
    const double storage =
        0.5 * (w * options_.fluid_compressibility + (split_fracture_storage_.empty() ? 0.0 : split_fracture_storage_[e])) *
        edges_.length[e];
    for (int v : {edges_.vertex0[e], edges_.vertex1[e]}) {
      diagonal[dof_of_vertex_[v]] += edge_conductance[e];
      fracture_storage_[dof_of_vertex_[v]] += storage;
    }
  }
  for (const FlowFeature* feature : features_) feature->add_storage(fracture_storage_);
  if (options_.leakoff == Leakoff::Darcy && matrix_diagonal_.empty()) {
    matrix_diagonal_.assign(dof_count_, 0.0);
    for (int t = 0; t < mesh_.triangle_count(); ++t) {
      double k[3][3];
      triangle_conductance_of(t, k);
      for (int a = 0; a < 3; ++a) matrix_diagonal_[dof_of_vertex_[mesh_.triangle_vertices[3 * t + a]]] += k[a][a];
    }
  }
  for (size_t d = 0; d < matrix_diagonal_.size(); ++d) diagonal[d] += matrix_diagonal_[d];
  return diagonal;
}

// The scale of the Dirichlet rows: a typical conductance, fixed after the first assembly.
void FlowSolver::set_dirichlet_scale(const std::vector<double>& diagonal) {
  double sum = 0.0;
  int count = 0;
  for (double k : diagonal)
    if (k > 0.0) sum += k, ++count;
  double storage_sum = std::accumulate(matrix_storage_.begin(), matrix_storage_.end(), 0.0) +
                       std::accumulate(fracture_storage_.begin(), fracture_storage_.end(), 0.0);
  dirichlet_scale_ = count ? sum / count : (storage_sum > 0.0 ? storage_sum / dof_count_ / first_dt_ : 1.0);
}

// Triangles into the owned rows (a Dirichlet column lifted to the right-hand side), every row of a
// Dirichlet vertex kept for the outflow, and the Dirichlet rows' diagonal. The fracture edges stay out
// of the operator: the residual takes them in flux form (add_fracture_fluxes), the Jacobian as entries.
void FlowSolver::add_conductances(const std::vector<double>& edge_conductance) {
  auto is_dirichlet = [&](int d) { return dirichlet_source_[d] != -1; };
  lift_.clear();
  dirichlet_rows_.clear();
  auto add_owned = [&](int a, int b, double k) {
    if (!view_.owned(a) || is_dirichlet(a)) return;
    if (is_dirichlet(b)) {
      lift_.push_back({a, b, k});
      return;
    }
    HF_PETSC(MatSetValue(operator_, a, b, k, ADD_VALUES));
  };
  auto add_dirichlet_row = [&](int a, int b, double k) {
    if (is_dirichlet(a)) dirichlet_rows_.push_back({a, b, k});
  };
  auto add_triangle = [&](int t, auto add) {
    double k[3][3];
    triangle_conductance_of(t, k);
    const int* v = &mesh_.triangle_vertices[3 * t];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) add(dof_of_vertex_[v[a]], dof_of_vertex_[v[b]], k[a][b]);
  };
  for (int t : local_triangles_) add_triangle(t, add_owned);
  for (int t : dirichlet_triangles_) add_triangle(t, add_dirichlet_row);
  for (int e = 0; e < edges_.count(); ++e) {
    const int a = dof_of_vertex_[edges_.vertex0[e]], b = dof_of_vertex_[edges_.vertex1[e]];
    const double c = edge_conductance[e];
    for (auto [row, column, value] : {Coupling{a, a, c}, Coupling{a, b, -c}, Coupling{b, b, c}, Coupling{b, a, -c}})
      add_dirichlet_row(row, column, value);
  }
  for (int d = first_; d < last_; ++d)
    if (is_dirichlet(d)) HF_PETSC(MatSetValue(operator_, d, d, dirichlet_scale_, ADD_VALUES));
}

void FlowSolver::add_feature_terms(const std::vector<double>& edge_conductance, const std::vector<double>& diagonal) {
  if (features_.empty()) return;
  std::vector<MatrixEntry> entries;
  OperatorTerms terms{edge_conductance, diagonal, entries, feature_time_step(),
                      [this](int t, double k[3][3]) { triangle_conductance_of(t, k); }};
  for (FlowFeature* feature : features_) feature->add_operator(terms);
  for (const MatrixEntry& entry : entries)
    if (view_.owned(entry.row)) HF_PETSC(MatSetValue(operator_, entry.row, entry.column, entry.value, ADD_VALUES));
}

double FlowSolver::feature_time_step() const {
  PetscReal dt = first_dt_;  // before the TS exists (the first assembly), its first step
  if (ts_) HF_PETSC(TSGetTimeStep(ts_, &dt));
  return dt > 0.0 ? dt : first_dt_;
}

void FlowSolver::set_storage_vector() {
  PetscScalar* storage = nullptr;
  HF_PETSC(VecGetArray(storage_, &storage));
  for (int d = first_; d < last_; ++d)
    storage[d - first_] = dirichlet_source_[d] != -1 ? 0.0
                                                    : matrix_storage_[d] + fracture_storage_[d] + regularised_[d] +
                                                          (split_matrix_storage_.empty() ? 0.0 : split_matrix_storage_[d]);
  HF_PETSC(VecRestoreArray(storage_, &storage));
}

// The fracture edges in flux form: q = c (p_a - p_b), added to one end and taken from the other, so
// that the sum over the unknowns cancels to the rounding of the fluxes. An assembled row would leave
// eps c p in every fracture row instead (its diagonal is a rounded sum of conductances, and p the
// absolute pressure: 1e8 Pa against the differences that drive the flow), and the mass balance would
// drift by that much every step. A held end enters with its held value, as a lifted column would.
void FlowSolver::add_fracture_fluxes(double t, Vec pressure, Vec residual) {
  if (local_edges_.empty()) return;
  Vec every = pressure;
  if (last_ - first_ != dof_count_) {  // several ranks: the other ends may be another rank's
    HF_PETSC(VecScatterBegin(to_all_, pressure, pressure_all_, INSERT_VALUES, SCATTER_FORWARD));
    HF_PETSC(VecScatterEnd(to_all_, pressure, pressure_all_, INSERT_VALUES, SCATTER_FORWARD));
    every = pressure_all_;
  }
  const PetscScalar* p = nullptr;
  PetscScalar* f = nullptr;
  HF_PETSC(VecGetArrayRead(every, &p));
  HF_PETSC(VecGetArray(residual, &f));
  auto held = [&](int d) { return dirichlet_source_[d] != -1; };
  auto value = [&](int d) { return held(d) ? dirichlet_value(d, t) : p[d]; };
  for (int e : local_edges_) {
    const int a = dof_of_vertex_[edges_.vertex0[e]], b = dof_of_vertex_[edges_.vertex1[e]];
    const double flux = fracture_conductance_[e] * (value(a) - value(b));
    if (view_.owned(a) && !held(a)) f[a - first_] += flux;
    if (view_.owned(b) && !held(b)) f[b - first_] -= flux;
  }
  HF_PETSC(VecRestoreArray(residual, &f));
  HF_PETSC(VecRestoreArrayRead(every, &p));
}

// ... and their entries in a Jacobian (owned rows; a held column is lifted).
void FlowSolver::add_fracture_jacobian(Mat jacobian) {
  auto held = [&](int d) { return dirichlet_source_[d] != -1; };
  for (int e : local_edges_) {
    const int a = dof_of_vertex_[edges_.vertex0[e]], b = dof_of_vertex_[edges_.vertex1[e]];
    const double c = fracture_conductance_[e];
    for (auto [row, column, value] : {Coupling{a, a, c}, Coupling{a, b, -c}, Coupling{b, b, c}, Coupling{b, a, -c}})
      if (view_.owned(row) && !held(row) && !held(column)) HF_PETSC(MatSetValue(jacobian, row, column, value, ADD_VALUES));
  }
  HF_PETSC(MatAssemblyBegin(jacobian, MAT_FINAL_ASSEMBLY));
  HF_PETSC(MatAssemblyEnd(jacobian, MAT_FINAL_ASSEMBLY));
}

}  // namespace hydrofrac
