// The triangles' split among parts (issue 19, domain decomposition): balance and the crack elements cut,
// against what a grid of square blocks would cut.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hydrofrac/mesh/partition.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
// A square split into P blocks of equal area (a sqrt(P) x sqrt(P) grid, or strips of it) cuts about
// (number of interior block sides) x (side / h) edges: the lower bound a partitioner aims at.
double block_cut(int parts, double side, double h) {
  int across = static_cast<int>(std::lround(std::sqrt(parts)));
  while (parts % across != 0) --across;
  const int along = parts / across;
  return ((across - 1) + (along - 1)) * side / h;
}

// tolerance: the cut over the block grid's that the split must stay under.
void check_split(const ContinuumMesh& mesh, int parts, TriangleSplit split, const char* name, double tolerance) {
  const TrianglePartition p = partition_triangles(PETSC_COMM_WORLD, mesh, parts, split);
  int smallest_halo = mesh.triangle_count(), largest_halo = 0;
  for (int h : p.halo_triangles) smallest_halo = std::min(smallest_halo, h), largest_halo = std::max(largest_halo, h);
  const double ideal = block_cut(parts, 1.0, 0.01);
  std::printf("%s, %d parts of %d triangles: imbalance %.4f (tolerance 1.05), cut crack elements %d = %.2f x the "
              "block grid's %.0f (tolerance %.1f), halo %d-%d triangles a part\n",
              name, parts, mesh.triangle_count(), p.imbalance(), p.cut_cracks, p.cut_cracks / ideal, ideal, tolerance,
              smallest_halo, largest_halo);
  int total = 0;
  for (int n : p.triangles) total += n;
  EXPECT_EQ(total, mesh.triangle_count());
  // The stable step is global and every step waits for the slowest rank: 5 % of imbalance leaves the
  // halo the rest of the 10 % that 1.8 x on two ranks allows (issue 19 item 6).
  EXPECT_LT(p.imbalance(), 1.05);
  EXPECT_LT(p.cut_cracks, tolerance * ideal);
}
}  // namespace

TEST(Partition, DualGraphSplitIsBalancedAndCutsLittle) {
  const ContinuumMesh mesh = test::rectangle(1.0, 1.0, 0.01);
  // Multilevel partitioners cut within some tens of per cent of the optimum on regular meshes
  // (Karypis and Kumar 1998).
  for (int parts : {2, 4, 8}) check_split(mesh, parts, TriangleSplit::Graph, "dual graph", 1.5);
}

TEST(Partition, HilbertRangesAreBalancedAndCutsLittle) {
  const ContinuumMesh mesh = test::rectangle(1.0, 1.0, 0.01);
  // A range of a space-filling curve is a compact piece whose boundary stays within a small constant
  // of the best one of its area (Hilbert curves: pieces of bounded aspect ratio); 2 x here.
  for (int parts : {2, 4, 8}) check_split(mesh, parts, TriangleSplit::Hilbert, "Hilbert ranges", 2.0);
}
