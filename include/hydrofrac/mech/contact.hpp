// Contact between triangles that were never neighbours (fragments, bodies): a cell-grid broad phase
// over the surface edges (boundary edges and broken crack elements), a closest-feature node-to-
// surface penalty narrow phase (inside/outside by the edge normal, or by the pseudo-normal at a
// corner), a contact damper, and Coulomb friction. Built only for `-effects_contact full`; triangles that share
// a vertex interact through their crack elements instead.
#pragma once
#include <cstdint>
#include <vector>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/mesh/topology.hpp"

namespace hydrofrac {

struct ContactTotals {
  double energy = 0.0;    // penalty energy of the current penetrations, J/m
  double friction = 0.0;  // dissipated by sliding in this step, J/m
  int contacts = 0;       // node-in-triangle penetrations
  double max_penetration = 0.0;  // m
};

class Contact {
 public:
  // penalty: Pa (each penetrating node feels penalty/2 x depth); friction: tan(phi);
  // cell: broad-phase cell size, at least the largest triangle's diameter, m.
  Contact(const FdemTopology& topology, double penalty, double friction, double cell);
  // A crack element broke: its edge (local edge k: nodes k, k+1) of `triangle` is now a surface.
  void mark_surface(int triangle, int local_edge);
  ContactTotals add_forces(const double* x, const double* y, const double* vx, const double* vy, const double* inv_m,
                           double dt, double* fx, double* fy);
  int surface_edge_count() const { return static_cast<int>(edges_.size()); }
  void archive(StateArchive& a);  // checkpoints: the surface edges, in the order they were marked

 private:
  struct Candidate {
    int node, edge;
    double depth, xi;  // distance to the closest point of the edge, and where it lies on it
  };
  bool share_vertex(int a, int b) const;
  void pseudo_normal(int node, const double* x, const double* y, double& nx, double& ny) const;

  const FdemTopology& topology_;
  double half_penalty_, friction_, cell_;
  std::vector<std::uint8_t> surface_edges_;  // per triangle: bit k = its edge k faces free space
  std::vector<int> edges_;  // surface edges as 3 t + k (from node 3t+k to the next node of t)
  std::vector<std::vector<int>> vertex_edges_;  // per continuum vertex: the surface edges that meet there
  std::vector<std::pair<std::uint64_t, int>> keyed_;  // (cell key, edge), reused every step
  std::vector<Candidate> candidates_;
};

}  // namespace hydrofrac
