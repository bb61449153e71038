#include "hydrofrac/mesh/partition.hpp"

#include <petscmat.h>

#include <algorithm>
#include <set>

#include "hydrofrac/core/error.hpp"

#include <cstdlib>

namespace hydrofrac {

namespace {
// The ranks' share of the graph as PETSc's adjacency (it owns the arrays it is given).
Mat adjacency_of(MPI_Comm comm, const std::vector<std::vector<int>>& neighbours) {
  const int nodes = static_cast<int>(neighbours.size());
  PetscInt local = PETSC_DECIDE, global = nodes, start = 0;
  HF_PETSC(PetscSplitOwnership(comm, &local, &global));
  MPI_Scan(&local, &start, 1, MPIU_INT, MPI_SUM, comm);
  start -= local;
  PetscInt *row_start = nullptr, *columns = nullptr, nonzeros = 0;
  for (PetscInt d = start; d < start + local; ++d) nonzeros += neighbours[d].size();
  HF_PETSC(PetscMalloc1(local + 1, &row_start));
  HF_PETSC(PetscMalloc1(std::max<PetscInt>(nonzeros, 1), &columns));
  row_start[0] = 0;
  for (PetscInt d = start, k = 0; d < start + local; ++d) {
    for (int n : neighbours[d]) columns[k++] = n;
    row_start[d - start + 1] = k;
  }
  Mat adjacency;
  HF_PETSC(MatCreateMPIAdj(comm, local, global, row_start, columns, nullptr, &adjacency));
  return adjacency;
}

// An index set gathered onto every rank, as ints.
std::vector<int> gathered(IS set) {
  IS all;
  HF_PETSC(ISAllGather(set, &all));
  PetscInt size = 0;
  const PetscInt* index = nullptr;
  HF_PETSC(ISGetLocalSize(all, &size));
  HF_PETSC(ISGetIndices(all, &index));
  std::vector<int> values(index, index + size);
  HF_PETSC(ISRestoreIndices(all, &index));
  HF_PETSC(ISDestroy(&all));
  return values;
}
}  // namespace

namespace {
GraphPartition split(MPI_Comm comm, const std::vector<std::vector<int>>& neighbours, const char* prefix, int parts) {
  Mat adjacency = adjacency_of(comm, neighbours);
  MatPartitioning partitioning;
  HF_PETSC(MatPartitioningCreate(comm, &partitioning));
  HF_PETSC(MatPartitioningSetAdjacency(partitioning, adjacency));
  HF_PETSC(MatPartitioningSetNParts(partitioning, parts));
#if defined(PETSC_HAVE_PTSCOTCH)
  HF_PETSC(MatPartitioningSetType(partitioning, MATPARTITIONINGPTSCOTCH));
#endif
  HF_PETSC(PetscObjectSetOptionsPrefix(reinterpret_cast<PetscObject>(partitioning), prefix));
  HF_PETSC(MatPartitioningSetFromOptions(partitioning));
  IS owner, numbering;
  HF_PETSC(MatPartitioningApply(partitioning, &owner));
  HF_PETSC(ISPartitioningToNumbering(owner, &numbering));
  GraphPartition result;
  result.counts.resize(parts);
  HF_PETSC(ISPartitioningCount(owner, parts, result.counts.data()));
  result.part = gathered(owner);
  result.new_of_old = gathered(numbering);
  HF_PETSC(ISDestroy(&numbering));
  HF_PETSC(ISDestroy(&owner));
  HF_PETSC(MatPartitioningDestroy(&partitioning));
  HF_PETSC(MatDestroy(&adjacency));
  return result;
}
}  // namespace

// The same split every run: on rank 0 (every rank holds the whole graph anyway), sent to the others, by
// PT-Scotch with one thread of its own. Scotch 7 splits with as many threads as cores unless the
// environment's SCOTCH_PTHREAD_NUMBER says otherwise, and its threads split the same graph differently
// from run to run (the kgd mesh on 2 ranks: imbalance 1.006, 1.003, 1.009, 1.000 in four runs; with one
// thread 1.007 in six), which would give a rerun another flow numbering (its unknowns follow the
// mechanics' split), so other round-off, and a checkpoint of the flow a numbering its restart lacks.
// A user's SCOTCH_PTHREAD_NUMBER is kept.
GraphPartition partition_graph(MPI_Comm comm, const std::vector<std::vector<int>>& neighbours, const char* prefix,
                               int parts) {
  setenv("SCOTCH_PTHREAD_NUMBER", "1", 0);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  GraphPartition result;
  if (rank == 0) result = split(PETSC_COMM_SELF, neighbours, prefix, parts);
  const int nodes = static_cast<int>(neighbours.size());
  result.part.resize(nodes), result.new_of_old.resize(nodes), result.counts.resize(parts);
  MPI_Bcast(result.part.data(), nodes, MPI_INT, 0, comm);
  MPI_Bcast(result.new_of_old.data(), nodes, MPI_INT, 0, comm);
  MPI_Bcast(result.counts.data(), parts, MPIU_INT, 0, comm);
  return result;
}

double TrianglePartition::imbalance() const {
  if (triangles.empty()) return 1.0;
  double total = 0.0;
  for (int n : triangles) total += n;
  return *std::max_element(triangles.begin(), triangles.end()) / (total / triangles.size());
}

TrianglePartition partition_triangles(MPI_Comm comm, const ContinuumMesh& mesh, int parts, TriangleSplit split) {
  if (parts < 1) throw InputError("partition: " + std::to_string(parts) + " parts; give at least 1");
  const int count = mesh.triangle_count();
  TrianglePartition result;
  if (split == TriangleSplit::Hilbert) {
    result.part.resize(count);
    for (int t = 0; t < count; ++t) result.part[t] = static_cast<int>(static_cast<long long>(t) * parts / count);
  } else {
    std::vector<std::vector<int>> neighbours(count);
    for (int e = 0; e < mesh.edge_count(); ++e) {
      const int a = mesh.edge_triangles[2 * e], b = mesh.edge_triangles[2 * e + 1];
      if (b < 0) continue;
      neighbours[a].push_back(b);
      neighbours[b].push_back(a);
    }
    result.part = partition_graph(comm, neighbours, "mesh_", parts).part;
  }
  result.triangles.assign(parts, 0);
  for (int p : result.part) ++result.triangles[p];
  std::vector<std::set<int>> halo(parts);
  for (int e = 0; e < mesh.edge_count(); ++e) {
    const int a = mesh.edge_triangles[2 * e], b = mesh.edge_triangles[2 * e + 1];
    if (b < 0 || result.part[a] == result.part[b]) continue;
    ++result.cut_cracks;
    halo[result.part[a]].insert(b);
    halo[result.part[b]].insert(a);
  }
  for (const std::set<int>& h : halo) result.halo_triangles.push_back(static_cast<int>(h.size()));
  return result;
}

}  // namespace hydrofrac
