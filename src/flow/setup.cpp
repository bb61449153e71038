// Set-up of the flow solve: fracture edges, unknowns, partition, features and element lists.
#include <petscmat.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/flow/boreholes.hpp"
#include "hydrofrac/flow/cavitation.hpp"
#include "hydrofrac/flow/leakoff.hpp"
#include "hydrofrac/flow/perforations.hpp"
#include "hydrofrac/flow/solver.hpp"
#include "hydrofrac/mesh/partition.hpp"

namespace hydrofrac {


void ExpressionAperture::apertures(double t, const FractureEdges& edges, double* w) const {
  for (int e = 0; e < edges.count(); ++e) w[e] = w_(edges.mid_x[e], edges.mid_y[e], t);
}

FlowSolver::FlowSolver(MPI_Comm comm, const ContinuumMesh& mesh, FlowOptions options, double t_end,
                       std::vector<int> vertex_part)
    : comm_(comm),
      mesh_(mesh),
      options_(std::move(options)),
      t_end_(t_end),
      view_{mesh_,           options_,          edges_,           dof_count_,         first_,
            last_,           dof_of_vertex_,    vertex_of_dof_,   dirichlet_source_,  well_dofs_,
            well_shares_,    pressure_,         pressure_old_,    edge_open_,         matrix_storage_,
            fracture_storage_, split_matrix_storage_, regularised_,     sources_,           time_,
            step_start_,     dirichlet_scale_,  theta_,           one_step_,          deformable_fractures_,
            fracture_fluid_start_, volumes_} {
  LogEventScope scope(log_events().flow_setup);
  MPI_Comm_rank(comm_, &rank_);
  vertex_part_ = std::move(vertex_part);
  scene_aperture_ = std::make_unique<ExpressionAperture>(options_.aperture);
  aperture_source_ = scene_aperture_.get();
  build_fractures();
  build_dofs();
  partition_dofs();
  create_features();
  build_element_lists();
  create_petsc_objects();
}

void FlowSolver::build_fractures() {
  std::vector<char> taken(mesh_.edge_count(), 0);
  // "all": every interior edge is a potential fracture (a crack element joins the flow when it opens).
  std::vector<int> all_interior;
  const bool all = options_.fracture_curves.size() == 1 && options_.fracture_curves[0] == "all";
  for (int e = 0; e < mesh_.edge_count() && all; ++e)
    if (!mesh_.is_boundary_edge(e)) all_interior.push_back(e);
  for (const std::string& curve : options_.fracture_curves) {
    const std::vector<int>& group_edges =
        all ? all_interior : mesh_.curve_groups[mesh_.curve_group_index(curve, "flow_fractures")].edges;
    for (int e : group_edges) {
      if (taken[e]) continue;
      taken[e] = 1;
      int a = mesh_.edge_vertices[2 * e], b = mesh_.edge_vertices[2 * e + 1];
      double dx = mesh_.vertex_x[b] - mesh_.vertex_x[a], dy = mesh_.vertex_y[b] - mesh_.vertex_y[a];
      double length = std::hypot(dx, dy);
      edges_.mesh_edge.push_back(e);
      edges_.vertex0.push_back(a);
      edges_.vertex1.push_back(b);
      edges_.length.push_back(length);
      edges_.mid_x.push_back(0.5 * (mesh_.vertex_x[a] + mesh_.vertex_x[b]));
      edges_.mid_y.push_back(0.5 * (mesh_.vertex_y[a] + mesh_.vertex_y[b]));
      edges_.tangent_x.push_back(dx / length);
      edges_.tangent_y.push_back(dy / length);
      edges_.faces.push_back(mesh_.is_boundary_edge(e) ? 1.0 : 2.0);
    }
  }
  const size_t n = edges_.mesh_edge.size();
  for (auto* v : {&aperture_, &aperture_old_, &aperture_rate_, &anticipated_, &edge_sink0_, &edge_sink1_})
    v->assign(n, 0.0);
  cubic_pc_.assign(n, -1.0);
}

// Which vertices carry an unknown, and which of those a pressure condition or well holds.
void FlowSolver::build_dofs() {
  const int nv = mesh_.vertex_count();
  std::vector<char> active(nv, options_.leakoff == Leakoff::Darcy ? 1 : 0);
  for (int e = 0; e < edges_.count(); ++e) active[edges_.vertex0[e]] = active[edges_.vertex1[e]] = 1;
  std::vector<int> vertex_dirichlet = hold_pressure_conditions(active);
  std::vector<std::vector<int>> well_vertex_lists(options_.wells.size());
  place_wells(active, vertex_dirichlet, well_vertex_lists);
  const std::vector<int> same_as = merge_shared_wells(well_vertex_lists);
  dof_of_vertex_.assign(nv, -1);
  for (int v = 0; v < nv; ++v)
    if (active[v] && (same_as[v] == -1 || same_as[v] == v)) {
      dof_of_vertex_[v] = static_cast<int>(vertex_of_dof_.size());
      vertex_of_dof_.push_back(v);
    }
  for (int v = 0; v < nv; ++v)
    if (same_as[v] != -1) dof_of_vertex_[v] = dof_of_vertex_[same_as[v]];
  dof_count_ = static_cast<int>(vertex_of_dof_.size());
  dirichlet_source_.assign(dof_count_, -1);
  for (int d = 0; d < dof_count_; ++d) dirichlet_source_[d] = vertex_dirichlet[vertex_of_dof_[d]];
  for (const std::vector<int>& vertices : well_vertex_lists)
    well_dofs_.push_back(vertices);  // vertices for now; numbered after the partition
  lump_flux_conditions(active);
}

std::vector<int> FlowSolver::hold_pressure_conditions(const std::vector<char>& active) {
  std::vector<int> vertex_dirichlet(mesh_.vertex_count(), -1);
  for (size_t b = 0; b < options_.boundaries.size(); ++b) {
    const FlowBoundary& bc = options_.boundaries[b];
    if (bc.kind != FlowBoundary::Kind::Pressure) continue;
    int touched = 0;
    for (int e : mesh_.curve_groups[bc.curve_group].edges)
      for (int k = 0; k < 2; ++k) {
        int v = mesh_.edge_vertices[2 * e + k];
        if (!active[v]) continue;
        vertex_dirichlet[v] = static_cast<int>(b);
        ++touched;
      }
    if (!touched)
      throw InputError("option -flow_bc_" + bc.curve + ": the curve touches no unknown of the flow (with leakoff " +
                       leakoff_name(options_.leakoff) + " only fracture vertices carry pressure)");
  }
  return vertex_dirichlet;
}

void FlowSolver::place_wells(const std::vector<char>& active, std::vector<int>& vertex_dirichlet,
                             std::vector<std::vector<int>>& well_vertex_lists) {
  const std::string no_flow = " the matrix carries no flow";
  for (size_t w = 0; w < options_.wells.size(); ++w) {
    const FlowWell& well = options_.wells[w];
    const std::string leakoff = std::string(", and with leakoff ") + leakoff_name(options_.leakoff);
    std::vector<double> shares;
    well_vertices(well, mesh_, well_vertex_lists[w], shares);
    if (well.borehole) {  // the wall's vertices that meet a fracture (or the matrix) hold the hole's one pressure
      std::vector<int>& wall = well_vertex_lists[w];
      wall.erase(std::remove_if(wall.begin(), wall.end(), [&](int v) { return !active[v]; }), wall.end());
      if (wall.empty())
        throw InputError("option -flow_well_" + well.name + ": no fracture meets the hole's wall" + leakoff + no_flow);
      shares.assign(wall.size(), 1.0 / wall.size());
    }
    well_shares_.push_back(shares);
    for (int v : well_vertex_lists[w]) {
      if (!active[v])
        throw InputError("option -flow_well_" + well.name + ": the well is not on a fracture" + leakoff + no_flow);
      const int held = vertex_dirichlet[v];
      if (held != -1)
        throw InputError("option -flow_well_" + well.name + ": the well sits on a vertex whose pressure " +
                         (held >= 0 ? "-flow_bc_" + options_.boundaries[held].curve
                                    : "-flow_well_" + options_.wells[-2 - held].name) + " already prescribes");
      if (well.kind == FlowWell::Kind::Pressure) vertex_dirichlet[v] = -2 - static_cast<int>(w);
    }
  }
}

// The perforations of a shared well are one unknown, numbered at its first vertex; with friction,
// each keeps its own (PerforatedWells). Per vertex: the vertex whose unknown it takes, or -1.
std::vector<int> FlowSolver::merge_shared_wells(std::vector<std::vector<int>>& well_vertex_lists) {
  std::vector<int> same_as(mesh_.vertex_count(), -1);
  for (size_t w = 0; w < options_.wells.size(); ++w) {
    if (!options_.wells[w].shared || options_.wells[w].perforation_friction > 0.0) continue;
    const std::vector<int>& points = well_vertex_lists[w];
    for (int v : points) {
      if (same_as[v] != -1)
        throw InputError("option -flow_well_" + options_.wells[w].name + ": a perforation is in two shared wells");
      same_as[v] = points.front();
    }
    well_vertex_lists[w] = {points.front()};
    well_shares_[w] = {1.0};
  }
  return same_as;
}

void FlowSolver::lump_flux_conditions(const std::vector<char>& active) {
  const int nv = mesh_.vertex_count();
  for (size_t b = 0; b < options_.boundaries.size(); ++b) {
    const FlowBoundary& bc = options_.boundaries[b];
    if (bc.kind != FlowBoundary::Kind::Flux) continue;
    std::vector<double> weight(nv, 0.0);
    for (int e : mesh_.curve_groups[bc.curve_group].edges) {
      int a = mesh_.edge_vertices[2 * e], c = mesh_.edge_vertices[2 * e + 1];
      double length = std::hypot(mesh_.vertex_x[c] - mesh_.vertex_x[a], mesh_.vertex_y[c] - mesh_.vertex_y[a]);
      weight[a] += 0.5 * length;
      weight[c] += 0.5 * length;
    }
    for (int v = 0; v < nv; ++v)
      if (weight[v] > 0.0 && active[v]) {
        flux_vertex_.push_back(v);
        flux_weight_.push_back(weight[v]);
        flux_condition_.push_back(static_cast<int>(b));
      }
  }
}

// The unknowns' owners by a graph partition of the mesh edges between them (one rank: as numbered).
void FlowSolver::partition_dofs() {
  int size = 1;
  MPI_Comm_size(comm_, &size);
  std::vector<int> new_of_old(dof_count_);
  std::iota(new_of_old.begin(), new_of_old.end(), 0);
  first_ = 0;
  last_ = dof_count_;
  if (size > 1 && !vertex_part_.empty()) {  // each rank's unknowns in one range, in their order
    std::vector<int> next(size + 1, 0);
    for (int d = 0; d < dof_count_; ++d) ++next[vertex_part_[vertex_of_dof_[d]] + 1];
    first_ = std::accumulate(next.begin(), next.begin() + rank_ + 1, 0);
    last_ = first_ + next[rank_ + 1];
    for (int r = 1; r <= size; ++r) next[r] += next[r - 1];
    for (int d = 0; d < dof_count_; ++d) new_of_old[d] = next[vertex_part_[vertex_of_dof_[d]]]++;
  } else if (size > 1) {
    std::vector<std::vector<int>> neighbours(dof_count_);
    for (int e = 0; e < mesh_.edge_count(); ++e) {
      int a = dof_of_vertex_[mesh_.edge_vertices[2 * e]], b = dof_of_vertex_[mesh_.edge_vertices[2 * e + 1]];
      if (a < 0 || b < 0) continue;
      neighbours[a].push_back(b);
      neighbours[b].push_back(a);
    }
    GraphPartition partition = partition_graph(comm_, neighbours, "flow_", size);
    new_of_old = std::move(partition.new_of_old);
    first_ = 0;
    for (int r = 0; r < rank_; ++r) first_ += static_cast<int>(partition.counts[r]);
    last_ = first_ + static_cast<int>(partition.counts[rank_]);
  }
  renumber_dofs(new_of_old);
}

void FlowSolver::renumber_dofs(const std::vector<int>& new_of_old) {
  std::vector<int> vertex_of_dof(dof_count_), dirichlet(dof_count_);
  for (int d = 0; d < dof_count_; ++d) {
    vertex_of_dof[new_of_old[d]] = vertex_of_dof_[d];
    dirichlet[new_of_old[d]] = dirichlet_source_[d];
  }
  vertex_of_dof_ = std::move(vertex_of_dof);
  dirichlet_source_ = std::move(dirichlet);
  for (int& d : dof_of_vertex_)  // every vertex, the perforations of a shared well with their one unknown
    if (d >= 0) d = new_of_old[d];
  for (auto& dofs : well_dofs_)
    for (int& v : dofs) v = dof_of_vertex_[v];
}

// In the order their terms are added to the operator and the sources.
void FlowSolver::create_features() {
  if (LeakoffSinks::wanted(options_)) sinks_ = std::make_unique<LeakoffSinks>(view_), features_.push_back(sinks_.get());
  if (PerforatedWells::wanted(options_))
    perforations_ = std::make_unique<PerforatedWells>(view_), features_.push_back(perforations_.get());
  if (Cavitation::wanted(options_))
    cavitation_ = std::make_unique<Cavitation>(view_), features_.push_back(cavitation_.get());
  if (BoreholeWells::wanted(options_))
    boreholes_ = std::make_unique<BoreholeWells>(view_), features_.push_back(boreholes_.get());
}

void FlowSolver::build_element_lists() {
  auto owned = [&](int vertex) {
    int d = dof_of_vertex_[vertex];
    return d >= first_ && d < last_;
  };
  auto dirichlet = [&](int vertex) { return dof_of_vertex_[vertex] >= 0 && dirichlet_source_[dof_of_vertex_[vertex]] != -1; };
  std::vector<char> fracture_vertex(mesh_.vertex_count(), 0);
  for (int e = 0; e < edges_.count(); ++e) {
    fracture_vertex[edges_.vertex0[e]] = fracture_vertex[edges_.vertex1[e]] = 1;
    if (owned(edges_.vertex0[e]) || owned(edges_.vertex1[e])) local_edges_.push_back(e);
  }
  if (options_.leakoff == Leakoff::Darcy)
    for (int t = 0; t < mesh_.triangle_count(); ++t) {
      const int* v = &mesh_.triangle_vertices[3 * t];
      if (owned(v[0]) || owned(v[1]) || owned(v[2])) local_triangles_.push_back(t);
      if (dirichlet(v[0]) || dirichlet(v[1]) || dirichlet(v[2])) dirichlet_triangles_.push_back(t);
      if (fracture_vertex[v[0]] || fracture_vertex[v[1]] || fracture_vertex[v[2]]) fracture_triangles_.push_back(t);
    }
}

}  // namespace hydrofrac
