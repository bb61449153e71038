// Holes in the rock: a wall's edges and the area it encloses (see walls.hpp).
#include "hydrofrac/mech/walls.hpp"

#include "hydrofrac/core/carried_sum.hpp"

namespace hydrofrac {

std::vector<int> wall_edges(const FdemTopology& topology, int group) {
  std::vector<int> wall;
  for (int b = 0; b < topology.boundary_edge_count(); ++b)
    if (topology.boundary_group[b] == group) wall.push_back(b);
  return wall;
}

// Carried (core/carried_sum.hpp), as a decomposed run's sum of the ranks' parts is.
double hole_volume(const NodeState& nodes, const FdemTopology& topology, const std::vector<int>& wall) {
  CarriedSum volume;
  for (int b : wall) volume.add(wall_edge_area(nodes, topology, b));
  return volume.value();
}

}  // namespace hydrofrac
