// The explicit FDEM on several ranks (issue 19): each rank steps its own triangles and a ghost layer
// (the triangles of other ranks across a crack element from its own). FDEM nodes belong to one
// triangle each, so ranks share no node: a crack element between two ranks is evaluated on both, with
// the same positions, so that it breaks, softens and slides alike on both; the forces that reach a
// ghost node are discarded, and after each step every ghost node takes its owner's position and
// velocity (a PetscSF broadcast).
#pragma once
#include <petscsf.h>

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

  void exchange(NodeState& nodes) const;  // x, y, vx, vy of the ghost nodes
  long ghost_nodes() const { return ghost_nodes_; }
  double bytes_per_exchange() const { return 4.0 * sizeof(double) * ghost_nodes_; }  // received by this rank

 private:
  PetscSF sf_ = nullptr;
  long ghost_nodes_ = 0;
};

}  // namespace hydrofrac
