#include "hydrofrac/mesh/topology.hpp"

#include "hydrofrac/core/log.hpp"

namespace hydrofrac {

namespace {
template <class T>
std::size_t vector_bytes(const std::vector<T>& v) {
  return v.size() * sizeof(T);
}

int local_index(const ContinuumMesh& mesh, int t, int vertex) {
  for (int k = 0; k < 3; ++k)
    if (mesh.triangle_vertices[3 * t + k] == vertex) return k;
  return -1;
}

void build_vertex_map(const ContinuumMesh& mesh, FdemTopology& topo) {
  topo.node_vertex.assign(mesh.triangle_vertices.begin(), mesh.triangle_vertices.end());
  topo.vertex_node_offset.assign(mesh.vertex_count() + 1, 0);
  for (int v : topo.node_vertex) topo.vertex_node_offset[v + 1]++;
  for (int v = 0; v < mesh.vertex_count(); ++v) topo.vertex_node_offset[v + 1] += topo.vertex_node_offset[v];
  topo.vertex_nodes.resize(topo.node_vertex.size());
  std::vector<int> fill(topo.vertex_node_offset.begin(), topo.vertex_node_offset.end() - 1);
  for (int n = 0; n < topo.node_count(); ++n) topo.vertex_nodes[fill[topo.node_vertex[n]]++] = n;
}
}  // namespace

std::size_t FdemTopology::bytes() const {
  return vector_bytes(node_vertex) + vector_bytes(vertex_node_offset) + vector_bytes(vertex_nodes) +
         vector_bytes(crack_a0) + vector_bytes(crack_a1) + vector_bytes(crack_b0) + vector_bytes(crack_b1) +
         vector_bytes(crack_edge) + vector_bytes(edge_crack) + vector_bytes(crack_preexisting) +
         vector_bytes(boundary_node0) + vector_bytes(boundary_node1) + vector_bytes(boundary_edge) +
         vector_bytes(boundary_group);
}

FdemTopology build_fdem_topology(const ContinuumMesh& mesh) {
  LogEventScope scope(log_events().mesh_topology);
  FdemTopology topo;
  topo.triangle_count = mesh.triangle_count();
  build_vertex_map(mesh, topo);
  topo.edge_crack.assign(mesh.edge_count(), -1);
  int boundary_count = 0;  // so that every array is allocated once, at its size
  for (int e = 0; e < mesh.edge_count(); ++e) boundary_count += mesh.edge_triangles[2 * e + 1] < 0;
  for (auto* v : {&topo.boundary_node0, &topo.boundary_node1, &topo.boundary_edge, &topo.boundary_group})
    v->reserve(boundary_count);
  for (auto* v : {&topo.crack_a0, &topo.crack_a1, &topo.crack_b0, &topo.crack_b1, &topo.crack_edge})
    v->reserve(mesh.edge_count() - boundary_count);
  topo.crack_preexisting.reserve(mesh.edge_count() - boundary_count);
  for (int e = 0; e < mesh.edge_count(); ++e) {
    int ta = mesh.edge_triangles[2 * e], tb = mesh.edge_triangles[2 * e + 1];
    int v0 = mesh.edge_vertices[2 * e], v1 = mesh.edge_vertices[2 * e + 1];
    // The edge was recorded in ta's counter-clockwise order (v0 then v1).
    int ka0 = local_index(mesh, ta, v0), ka1 = local_index(mesh, ta, v1);
    if (tb < 0) {
      topo.boundary_node0.push_back(3 * ta + ka0);
      topo.boundary_node1.push_back(3 * ta + ka1);
      topo.boundary_edge.push_back(e);
      topo.boundary_group.push_back(mesh.edge_curve_group[e]);
      continue;
    }
    topo.edge_crack[e] = topo.crack_count();
    topo.crack_a0.push_back(3 * ta + ka0);
    topo.crack_a1.push_back(3 * ta + ka1);
    topo.crack_b0.push_back(3 * tb + local_index(mesh, tb, v0));
    topo.crack_b1.push_back(3 * tb + local_index(mesh, tb, v1));
    topo.crack_edge.push_back(e);
    topo.crack_preexisting.push_back(mesh.edge_curve_group[e] >= 0 ? 1 : 0);
  }
  return topo;
}

}  // namespace hydrofrac
