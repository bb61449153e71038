// The explicit FDEM on several ranks (issue 19): each rank steps its own triangles and a ghost layer
// (the triangles of other ranks across a crack element from its own). FDEM nodes belong to one
// triangle each, so ranks share no node: a crack element between two ranks is evaluated on both, with
// the same positions, so that it breaks, softens and slides alike on both; the forces that reach a
// ghost node are discarded, and after each step every ghost node takes its owner's position and
// velocity (a PetscSF broadcast).
#pragma once
#include <petscsf.h>

#include <memory>
#include <vector>

#include "hydrofrac/mech/solver.hpp"
#include "hydrofrac/mesh/mesh.hpp"
#include "hydrofrac/mesh/partition.hpp"

namespace hydrofrac {

// One rank's piece of the mesh: its triangles and the ghosts, in the global order.
struct FdemPiece {
  ContinuumMesh mesh;
  std::vector<int> global_triangle;  // per local triangle
  std::vector<char> owned;           // per local triangle
  std::vector<int> global_vertex;    // per local vertex
};

// The triangles of `rank` in the partition and their neighbours across an interior edge.
std::vector<int> piece_triangles(const ContinuumMesh& mesh, const TrianglePartition& partition, int rank);

// The piece as a mesh of its own (vertices, regions, named curves and points restricted to it).
FdemPiece fdem_piece(const ContinuumMesh& mesh, const TrianglePartition& partition, int rank);

// Ghost nodes from their owners, every step.
class HaloExchange {
 public:
  HaloExchange(MPI_Comm comm, const ContinuumMesh& mesh, const TrianglePartition& partition, const FdemPiece& piece);
  ~HaloExchange();
  HaloExchange(const HaloExchange&) = delete;
  HaloExchange& operator=(const HaloExchange&) = delete;

  void exchange(NodeState& nodes) const { begin(nodes), end(); }  // x, y, vx, vy of the ghost nodes
  // The same in two halves: between them the nodes' arrays are the messages' (read them, write none).
  void begin(NodeState& nodes) const;
  void end() const;
  long ghost_nodes() const { return ghost_nodes_; }
  double bytes_per_exchange() const { return 4.0 * sizeof(double) * ghost_nodes_; }  // received by this rank

 private:
  PetscSF sf_ = nullptr;
  long ghost_nodes_ = 0;
  mutable double* pending_[4] = {nullptr, nullptr, nullptr, nullptr};  // the arrays of the exchange begun
};

// What the piece's solver books by (its PieceShare): the owned triangles, each crack element booked by
// the rank of its lower-numbered triangle, the piece's crack elements in the whole mesh's numbering
// (`topology` is the whole mesh's, `piece_topology` the piece's), and the whole mesh's edge lengths.
PieceShare piece_share(MPI_Comm comm, const ContinuumMesh& mesh, const FdemTopology& topology, const FdemPiece& piece,
                       const FdemTopology& piece_topology);

// Values of entities spread over the ranks, onto rank 0 in the whole mesh's numbering: `index` holds
// the global numbers of this rank's entities and `values` `components` numbers per entity. Rank 0
// gets `count` x `components` values (each entity given by one rank), the others nothing.
std::vector<double> gather_on_root(MPI_Comm comm, const std::vector<int>& index, const std::vector<double>& values,
                                   int components, int count);

// One rank's part of a decomposed FDEM run: the triangles split through their dual graph (PT-Scotch
// where PETSc has it, or what -mesh_mat_partitioning_type names), the rank's piece with its topology,
// the halo exchange, and the share that a solver on the piece is built with.
class DecomposedFdem {
 public:
  DecomposedFdem(MPI_Comm comm, const ContinuumMesh& mesh, const FdemTopology& topology);
  const TrianglePartition& partition() const { return partition_; }
  const FdemPiece& piece() const { return piece_; }
  const FdemTopology& topology() const { return topology_; }  // the piece's
  const PieceShare& share() const { return share_; }
  const HaloExchange& halo() const { return *halo_; }

 private:
  TrianglePartition partition_;
  FdemPiece piece_;
  FdemTopology topology_;
  std::unique_ptr<HaloExchange> halo_;
  PieceShare share_;
};

}  // namespace hydrofrac
