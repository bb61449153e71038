#include "hydrofrac/mesh/partition.hpp"

#include <petscmat.h>

#include <algorithm>
#include <set>

#include "hydrofrac/core/error.hpp"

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

GraphPartition partition_graph(MPI_Comm comm, const std::vector<std::vector<int>>& neighbours, const char* prefix,
                               int parts) {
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
