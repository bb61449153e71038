// Holes in the rock: a wall's edges and the area it encloses (see walls.hpp).
#include "hydrofrac/mech/walls.hpp"

namespace hydrofrac {

std::vector<int> wall_edges(const FdemTopology& topology, int group) {
  std::vector<int> wall;
  for (int b = 0; b < topology.boundary_edge_count(); ++b)
    if (topology.boundary_group[b] == group) wall.push_back(b);
  return wall;
}

double hole_volume(const NodeState& nodes, const FdemTopology& topology, const std::vector<int>& wall) {
  double twice = 0.0;
  for (int b : wall) {
    const int p = topology.boundary_node0[b], q = topology.boundary_node1[b];
    twice -= nodes.x[p] * nodes.y[q] - nodes.x[q] * nodes.y[p];
  }
  return 0.5 * twice;
}

}  // namespace hydrofrac
