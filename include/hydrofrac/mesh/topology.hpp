// The FDEM topology derived from the continuum mesh.
//
// Every triangle t owns nodes 3t, 3t+1, 3t+2 (its local vertices 0, 1, 2), so the triangle to node
// map is implicit. Every interior edge carries a 4-node crack element; boundary edges keep the name
// of their physical curve. Structure-of-arrays, indices not pointers.
#pragma once
#include <cstdint>
#include <vector>

#include "hydrofrac/mesh/mesh.hpp"

namespace hydrofrac {

struct FdemTopology {
  int triangle_count = 0;
  int node_count() const { return 3 * triangle_count; }

  // FDEM node <-> continuum vertex.
  std::vector<int> node_vertex;         // per FDEM node
  std::vector<int> vertex_node_offset;  // CSR: nodes of vertex v are vertex_nodes[offset[v] .. offset[v+1])
  std::vector<int> vertex_nodes;

  // Crack elements. The edge runs v0 -> v1, counter-clockwise in triangle A; triangle B lies on the
  // other side. a0/a1 are A's nodes at v0/v1, b0/b1 are B's nodes at v0/v1.
  std::vector<int> crack_a0, crack_a1, crack_b0, crack_b1;
  std::vector<int> crack_edge;                // crack element -> mesh edge
  std::vector<int> edge_crack;                // mesh edge -> crack element, or -1 on the boundary
  std::vector<std::uint8_t> crack_preexisting;  // 1 on an embedded physical curve (joint, fracture, notch)

  // Boundary edges: n0 -> n1 counter-clockwise in their triangle, so the outward normal is (dy, -dx).
  std::vector<int> boundary_node0, boundary_node1;
  std::vector<int> boundary_edge;   // -> mesh edge
  std::vector<int> boundary_group;  // -> curve group, or -1 for an unnamed boundary

  int crack_count() const { return static_cast<int>(crack_edge.size()); }
  int boundary_edge_count() const { return static_cast<int>(boundary_edge.size()); }
  std::size_t bytes() const;
};

FdemTopology build_fdem_topology(const ContinuumMesh& mesh);

}  // namespace hydrofrac
