#include "hydrofrac/mech/decomposition.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>

#include "hydrofrac/core/error.hpp"

namespace hydrofrac {

std::vector<int> piece_triangles(const ContinuumMesh& mesh, const TrianglePartition& partition, int rank) {
  std::set<int> triangles;
  for (int t = 0; t < mesh.triangle_count(); ++t)
    if (partition.part[t] == rank) triangles.insert(t);
  for (int e = 0; e < mesh.edge_count(); ++e) {
    const int a = mesh.edge_triangles[2 * e], b = mesh.edge_triangles[2 * e + 1];
    if (b < 0 || (partition.part[a] == rank) == (partition.part[b] == rank)) continue;
    triangles.insert(a), triangles.insert(b);
  }
  return {triangles.begin(), triangles.end()};
}

namespace {
// The named curves and points of the mesh that the piece holds: a segment where its edge has a
// triangle in the piece, a point where it is one of the piece's vertices.
void restrict_groups(const ContinuumMesh& mesh, const std::vector<char>& in_piece, const std::vector<int>& local_vertex,
                     ContinuumMesh& piece) {
  for (const CurveGroup& group : mesh.curve_groups) {
    CurveGroup local{group.name, {}, {}, 0, 0};
    for (int e : group.edges) {  // one per segment
      const int a = mesh.edge_triangles[2 * e], b = mesh.edge_triangles[2 * e + 1];
      if (!in_piece[a] && !(b >= 0 && in_piece[b])) continue;
      local.segment_vertices.insert(local.segment_vertices.end(), {local_vertex[mesh.edge_vertices[2 * e]],
                                                                   local_vertex[mesh.edge_vertices[2 * e + 1]]});
    }
    piece.curve_groups.push_back(local);
  }
  for (const PointGroup& group : mesh.point_groups) {
    PointGroup local{group.name, {}};
    for (int v : group.vertices)
      if (local_vertex[v] >= 0) local.vertices.push_back(local_vertex[v]);
    piece.point_groups.push_back(local);
  }
}
}  // namespace

FdemPiece fdem_piece(const ContinuumMesh& mesh, const TrianglePartition& partition, int rank) {
  FdemPiece piece;
  piece.global_triangle = piece_triangles(mesh, partition, rank);
  ContinuumMesh& local = piece.mesh;
  local.source = mesh.source + " (rank " + std::to_string(rank) + "'s piece)";
  local.region_names = mesh.region_names;
  std::vector<int> local_vertex(mesh.vertex_count(), -1);
  std::vector<char> in_piece(mesh.triangle_count(), 0);
  for (int t : piece.global_triangle) {
    in_piece[t] = 1;
    piece.owned.push_back(partition.part[t] == rank);
    local.triangle_region.push_back(mesh.triangle_region[t]);
    if (!mesh.triangle_grain.empty()) local.triangle_grain.push_back(mesh.triangle_grain[t]);
    for (int k = 0; k < 3; ++k) {
      int& v = local_vertex[mesh.triangle_vertices[3 * t + k]];
      if (v < 0) {
        v = local.vertex_count();
        local.vertex_x.push_back(mesh.vertex_x[mesh.triangle_vertices[3 * t + k]]);
        local.vertex_y.push_back(mesh.vertex_y[mesh.triangle_vertices[3 * t + k]]);
      }
      local.triangle_vertices.push_back(v);
    }
  }
  restrict_groups(mesh, in_piece, local_vertex, local);
  finish_mesh(local, false);  // the global order, already along a Hilbert curve
  return piece;
}

// Leaves: this rank's ghost nodes (3 per ghost triangle, FDEM node 3 t + k); roots: the same nodes
// in their owner's piece, whose triangle list every rank can rebuild from the partition.
HaloExchange::HaloExchange(MPI_Comm comm, const ContinuumMesh& mesh, const TrianglePartition& partition,
                           const FdemPiece& piece) {
  const int parts = static_cast<int>(partition.triangles.size());
  std::vector<std::unordered_map<int, int>> index_in(parts);  // per rank: global triangle -> its local index
  std::set<int> needed;
  for (size_t t = 0; t < piece.global_triangle.size(); ++t)
    if (!piece.owned[t]) needed.insert(partition.part[piece.global_triangle[t]]);
  for (int r : needed) {
    const std::vector<int> theirs = piece_triangles(mesh, partition, r);
    for (size_t t = 0; t < theirs.size(); ++t) index_in[r][theirs[t]] = static_cast<int>(t);
  }
  std::vector<PetscInt> leaves;
  std::vector<PetscSFNode> roots;
  for (size_t t = 0; t < piece.global_triangle.size(); ++t) {
    if (piece.owned[t]) continue;
    const int global = piece.global_triangle[t], owner = partition.part[global];
    const int remote = index_in[owner].at(global);
    for (int k = 0; k < 3; ++k) {
      leaves.push_back(static_cast<PetscInt>(3 * t + k));
      roots.push_back({owner, static_cast<PetscInt>(3 * remote + k)});
    }
  }
  ghost_nodes_ = static_cast<long>(leaves.size());
  HF_PETSC(PetscSFCreate(comm, &sf_));
  HF_PETSC(PetscSFSetGraph(sf_, static_cast<PetscInt>(3 * piece.global_triangle.size()),
                           static_cast<PetscInt>(leaves.size()), leaves.data(), PETSC_COPY_VALUES, roots.data(),
                           PETSC_COPY_VALUES));
  HF_PETSC(PetscSFSetUp(sf_));
}

HaloExchange::~HaloExchange() { (void)PetscSFDestroy(&sf_); }

void HaloExchange::exchange(NodeState& nodes) const {
  // The ghosts' entries are leaves and the owned ones roots of the same arrays: they never overlap.
  std::vector<double>* fields[4] = {&nodes.x, &nodes.y, &nodes.vx, &nodes.vy};
  for (std::vector<double>* field : fields)
    HF_PETSC(PetscSFBcastBegin(sf_, MPI_DOUBLE, field->data(), field->data(), MPI_REPLACE));
  for (std::vector<double>* field : fields)
    HF_PETSC(PetscSFBcastEnd(sf_, MPI_DOUBLE, field->data(), field->data(), MPI_REPLACE));
}

}  // namespace hydrofrac
