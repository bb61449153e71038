// Splitting a graph, or the mesh's triangles, among parts (MPI ranks): the first step of the
// domain decomposition (issue 19). The flow's unknowns and, next, the FDEM's triangles use it.
#pragma once
#include <mpi.h>
#include <petscsys.h>

#include <vector>

#include "hydrofrac/mesh/mesh.hpp"

namespace hydrofrac {

// Per node of a graph its part, and new numbers that give each part a contiguous range.
struct GraphPartition {
  std::vector<int> part;        // per node
  std::vector<int> new_of_old;  // per node
  std::vector<PetscInt> counts;  // nodes per part
};

// The whole graph on every rank (neighbours per node). PETSc's MatPartitioning into `parts` (at least
// the communicator's size on several ranks): PT-Scotch where PETSc has it, or what
// -<prefix>mat_partitioning_type names.
GraphPartition partition_graph(MPI_Comm comm, const std::vector<std::vector<int>>& neighbours, const char* prefix,
                               int parts);

// The triangles' split and what it costs the explicit step: the crack elements whose two triangles
// lie in different parts (evaluated on both sides, or exchanged), and the triangles beside them.
struct TrianglePartition {
  std::vector<int> part;            // per triangle
  std::vector<int> triangles;       // per part
  int cut_cracks = 0;               // interior edges between two parts
  std::vector<int> halo_triangles;  // per part: triangles of other parts across a cut edge

  double imbalance() const;  // largest part over the mean
};

enum class TriangleSplit { Graph, Hilbert };  // the dual graph, or ranges of the mesh's Hilbert order

// The triangles split through their shared edges (the dual graph), or, as a fallback that needs no
// partitioner, into equal ranges of the mesh's order (a Hilbert curve: reorder_for_locality).
TrianglePartition partition_triangles(MPI_Comm comm, const ContinuumMesh& mesh, int parts, TriangleSplit split);

}  // namespace hydrofrac
