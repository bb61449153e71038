// Holes in the rock (a borehole, a cavity): the boundary edges of a hole's wall and the area the
// wall encloses as the rock deforms. The cavity model and the coupled borehole well both use them.
#pragma once
#include <vector>

#include "hydrofrac/mech/solver.hpp"
#include "hydrofrac/mesh/topology.hpp"

namespace hydrofrac {

// The boundary edges of the physical curve `group` (a hole's wall), and the area the wall encloses
// at the current node positions (Green's theorem; the solid's boundary runs counter-clockwise, so a
// hole's wall runs clockwise around it), m2 per unit thickness.
std::vector<int> wall_edges(const FdemTopology& topology, int group);
double hole_volume(const NodeState& nodes, const FdemTopology& topology, const std::vector<int>& wall);
// One wall edge's part of it, m2.
inline double wall_edge_area(const NodeState& nodes, const FdemTopology& topology, int edge) {
  const int p = topology.boundary_node0[edge], q = topology.boundary_node1[edge];
  return -0.5 * (nodes.x[p] * nodes.y[q] - nodes.x[q] * nodes.y[p]);
}

}  // namespace hydrofrac
