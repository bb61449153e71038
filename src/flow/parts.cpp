// The connected parts of the flow network: unknowns that nothing holds (a small storage keeps them,
// or an error when fluid is injected into them), and the fracture edges the fluid has reached.
#include <numeric>

#include "hydrofrac/core/options.hpp"
#include "hydrofrac/flow/solver.hpp"

namespace hydrofrac {

namespace {
int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}
}  // namespace

// Union-find over the unknowns joined by the listed fracture edges, by the pairs the features
// couple, and by permeable triangles (darcy).
std::vector<int> FlowSolver::connected_parts(const std::vector<char>& edge_joins) const {
  std::vector<int> parent(dof_count_);
  std::iota(parent.begin(), parent.end(), 0);
  auto unite = [&](int a, int b) { parent[find_root(parent, a)] = find_root(parent, b); };
  for (int e = 0; e < edges_.count(); ++e)
    if (edge_joins[e]) unite(dof_of_vertex_[edges_.vertex0[e]], dof_of_vertex_[edges_.vertex1[e]]);
  std::vector<std::pair<int, int>> pairs;
  for (const FlowFeature* feature : features_) feature->couple_dofs(pairs);
  for (const auto& [a, b] : pairs) unite(a, b);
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

// A connected set of unknowns with no storage and no pressure condition has no defined pressure: hold
// it with a small storage (its pressure then stays put), or stop when fluid is injected into it.
void FlowSolver::find_floating_parts(const std::vector<double>& edge_conductance) {
  std::vector<char> conducts(edges_.count());
  for (int e = 0; e < edges_.count(); ++e) conducts[e] = edge_conductance[e] > 0.0;
  std::vector<int> parent = connected_parts(conducts);
  std::vector<char> held_by_feature(dof_count_, 0), held(dof_count_, 0), fed(dof_count_, 0);
  for (const FlowFeature* feature : features_) feature->mark_held(held_by_feature);
  for (int d = 0; d < dof_count_; ++d) {
    int root = find_root(parent, d);
    const double poro = split_matrix_storage_.empty() ? 0.0 : split_matrix_storage_[d];
    if (dirichlet_source_[d] != -1 || matrix_storage_[d] + fracture_storage_[d] + poro > 0.0) held[root] = 1;
    if (held_by_feature[d]) held[root] = 1;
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

void FlowSolver::wet_edges(std::vector<char>& wet) const { wet_edges(edge_open_now_, wet); }

void FlowSolver::wet_edges(const std::vector<char>& open, std::vector<char>& wet) const {
  std::vector<int> parent = connected_parts(open);
  std::vector<char> fed(dof_count_, 0);
  for (int d = 0; d < dof_count_; ++d)
    if (dirichlet_source_[d] != -1) fed[find_root(parent, d)] = 1;
  for (const std::vector<int>& dofs : well_dofs_)
    for (int d : dofs) fed[find_root(parent, d)] = 1;
  for (int v : flux_vertex_) fed[find_root(parent, dof_of_vertex_[v])] = 1;
  wet.assign(edges_.count(), 0);
  for (int e = 0; e < edges_.count(); ++e)
    wet[e] = open[e] && fed[find_root(parent, dof_of_vertex_[edges_.vertex0[e]])];
}

}  // namespace hydrofrac
