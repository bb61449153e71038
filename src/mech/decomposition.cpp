#include "hydrofrac/mech/decomposition.hpp"

#include <algorithm>
#include <set>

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
        piece.global_vertex.push_back(mesh.triangle_vertices[3 * t + k]);
        local.vertex_x.push_back(mesh.vertex_x[mesh.triangle_vertices[3 * t + k]]);
        local.vertex_y.push_back(mesh.vertex_y[mesh.triangle_vertices[3 * t + k]]);
      }
      local.triangle_vertices.push_back(v);
    }
  }
  local.grain_count = mesh.grain_count;
  restrict_groups(mesh, in_piece, local_vertex, local);
  finish_mesh(local, false);  // the global order, already along a Hilbert curve
  return piece;
}

namespace {
// Where each of this rank's ghosts sits in its owner's piece (that piece's triangles in the global
// order: the owner's own and its ghosts), found in one pass over the mesh whatever the number of
// neighbours: the owner's triangles before it, plus the owner's ghosts before it.
std::vector<int> index_in_owner(const ContinuumMesh& mesh, const TrianglePartition& partition, const FdemPiece& piece) {
  const std::vector<int>& part = partition.part;
  std::vector<int> owned_before(mesh.triangle_count());
  std::vector<int> running(partition.triangles.size(), 0);
  for (int t = 0; t < mesh.triangle_count(); ++t) owned_before[t] = running[part[t]]++;
  std::vector<char> neighbour(partition.triangles.size(), 0);
  for (size_t t = 0; t < piece.global_triangle.size(); ++t)
    if (!piece.owned[t]) neighbour[part[piece.global_triangle[t]]] = 1;
  std::vector<std::vector<int>> ghosts_of(partition.triangles.size());  // of the neighbours only
  for (int e = 0; e < mesh.edge_count(); ++e) {
    const int a = mesh.edge_triangles[2 * e], b = mesh.edge_triangles[2 * e + 1];
    if (b < 0 || part[a] == part[b]) continue;
    if (neighbour[part[a]]) ghosts_of[part[a]].push_back(b);
    if (neighbour[part[b]]) ghosts_of[part[b]].push_back(a);
  }
  for (std::vector<int>& ghosts : ghosts_of) {
    std::sort(ghosts.begin(), ghosts.end());
    ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
  }
  std::vector<int> index(piece.global_triangle.size(), -1);
  for (size_t t = 0; t < piece.global_triangle.size(); ++t) {
    if (piece.owned[t]) continue;
    const int global = piece.global_triangle[t];
    const std::vector<int>& ghosts = ghosts_of[part[global]];
    index[t] = owned_before[global] + static_cast<int>(std::lower_bound(ghosts.begin(), ghosts.end(), global) -
                                                       ghosts.begin());
  }
  return index;
}
}  // namespace

// Leaves: this rank's ghost nodes (3 per ghost triangle, FDEM node 3 t + k); roots: the same nodes
// in their owner's piece.
HaloExchange::HaloExchange(MPI_Comm comm, const ContinuumMesh& mesh, const TrianglePartition& partition,
                           const FdemPiece& piece) {
  const std::vector<int> remote_index = index_in_owner(mesh, partition, piece);
  std::vector<PetscInt> leaves;
  std::vector<PetscSFNode> roots;
  for (size_t t = 0; t < piece.global_triangle.size(); ++t) {
    if (piece.owned[t]) continue;
    const int owner = partition.part[piece.global_triangle[t]];
    for (int k = 0; k < 3; ++k) {
      leaves.push_back(static_cast<PetscInt>(3 * t + k));
      roots.push_back({owner, static_cast<PetscInt>(3 * remote_index[t] + k)});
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

void HaloExchange::begin(NodeState& nodes) const {
  if (pending_[0]) throw Error("internal: a halo exchange begun twice");
  // The ghosts' entries are leaves and the owned ones roots of the same arrays: they never overlap.
  double* fields[4] = {nodes.x.data(), nodes.y.data(), nodes.vx.data(), nodes.vy.data()};
  for (int k = 0; k < 4; ++k) {
    pending_[k] = fields[k];
    HF_PETSC(PetscSFBcastBegin(sf_, MPI_DOUBLE, fields[k], fields[k], MPI_REPLACE));
  }
}

void HaloExchange::end() const {
  for (double*& field : pending_) {
    HF_PETSC(PetscSFBcastEnd(sf_, MPI_DOUBLE, field, field, MPI_REPLACE));
    field = nullptr;
  }
}

PieceShare piece_share(MPI_Comm comm, const ContinuumMesh& mesh, const FdemTopology& topology, const FdemPiece& piece,
                       const FdemTopology& piece_topology) {
  PieceShare share;
  share.comm = comm;
  share.owned = piece.owned;
  share.global_triangle = piece.global_triangle;
  share.global_triangle_count = topology.triangle_count;
  share.global_crack_count = topology.crack_count();
  share.whole_mesh = &mesh;
  share.mean_edge_length = mesh.mean_edge_length();
  share.min_edge_length = mesh.min_edge_length();
  // A crack element by the node that starts its edge in either triangle: a0 in A (v0 -> v1 runs
  // counter-clockwise there) and b1 in B.
  std::vector<int> crack_starting_at(topology.node_count(), -1);
  for (int c = 0; c < topology.crack_count(); ++c)
    crack_starting_at[topology.crack_a0[c]] = crack_starting_at[topology.crack_b1[c]] = c;
  const auto global_node = [&](int node) { return 3 * piece.global_triangle[node / 3] + node % 3; };
  const int cracks = piece_topology.crack_count();
  share.global_crack.resize(cracks);
  share.crack_booked.resize(cracks);
  for (int c = 0; c < cracks; ++c) {
    share.global_crack[c] = crack_starting_at[global_node(piece_topology.crack_a0[c])];
    if (share.global_crack[c] < 0) throw Error("internal: a piece's crack element is not in the whole mesh");
    const int a = piece_topology.crack_a0[c] / 3, b = piece_topology.crack_b0[c] / 3;
    share.crack_booked[c] = piece.owned[piece.global_triangle[a] < piece.global_triangle[b] ? a : b];
  }
  return share;
}

std::vector<double> gather_on_root(MPI_Comm comm, const std::vector<int>& index, const std::vector<double>& values,
                                   int components, int count) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int mine = static_cast<int>(index.size());
  std::vector<int> counts(size), offsets(size + 1, 0);
  MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  for (int r = 0; r < size; ++r) offsets[r + 1] = offsets[r] + counts[r];
  std::vector<int> all_index(rank == 0 ? offsets[size] : 0);
  MPI_Gatherv(index.data(), mine, MPI_INT, all_index.data(), counts.data(), offsets.data(), MPI_INT, 0, comm);
  for (int r = 0; r < size; ++r) counts[r] *= components, offsets[r] *= components;
  std::vector<double> all_values(rank == 0 ? static_cast<size_t>(offsets[size - 1] + counts[size - 1]) : 0);
  MPI_Gatherv(values.data(), mine * components, MPI_DOUBLE, all_values.data(), counts.data(), offsets.data(),
              MPI_DOUBLE, 0, comm);
  if (rank != 0) return {};
  std::vector<double> result(static_cast<size_t>(count) * components, 0.0);
  for (size_t k = 0; k < all_index.size(); ++k)
    std::copy_n(&all_values[k * components], components, &result[static_cast<size_t>(all_index[k]) * components]);
  return result;
}

DecomposedFdem::DecomposedFdem(MPI_Comm comm, const ContinuumMesh& mesh, const FdemTopology& topology) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  partition_ = partition_triangles(comm, mesh, size, TriangleSplit::Graph);
  piece_ = fdem_piece(mesh, partition_, rank);
  topology_ = build_fdem_topology(piece_.mesh);
  halo_ = std::make_unique<HaloExchange>(comm, mesh, partition_, piece_);
  share_ = piece_share(comm, mesh, topology, piece_, topology_);
  const HaloExchange* halo = halo_.get();
  share_.begin_exchange = [halo](NodeState& nodes) { halo->begin(nodes); };
  share_.end_exchange = [halo]() { halo->end(); };
}

}  // namespace hydrofrac
