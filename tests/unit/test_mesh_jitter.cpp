// -mesh_jitter: interior nodes move by at most the stated fraction of their shortest edge, uniformly in a
// disc; boundary and embedded-curve nodes stay; every triangle stays sound; a seed gives one mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "hydrofrac/mesh/mesh.hpp"

using namespace hydrofrac;

namespace {
MeshOptions square_with_notch(double jitter, int seed) {
  const std::string geo = (std::filesystem::temp_directory_path() / "hydrofrac_jitter_square.geo").string();
  std::ofstream(geo) << "Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};\n"
                        "Point(5) = {0.3, 0.5, 0}; Point(6) = {0.7, 0.5, 0};\n"
                        "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1}; Line(5) = {5, 6};\n"
                        "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1}; Line{5} In Surface{1};\n"
                        "Physical Curve(\"outer\") = {1, 2, 3, 4}; Physical Curve(\"notch\") = {5};\n"
                        "Physical Surface(\"rock\") = {1};\n";
  MeshOptions o;
  o.file = geo;
  o.size = 0.05;
  o.algorithm = 6;  // Frontal-Delaunay: the rows that jitter is for
  o.verbosity = 0;
  o.jitter = jitter;
  o.jitter_seed = seed;
  return o;
}

std::vector<bool> on_curves(const ContinuumMesh& m) {
  std::vector<bool> fixed(m.vertex_count(), false);
  for (int e = 0; e < m.edge_count(); ++e)
    if (m.is_boundary_edge(e) || m.edge_curve_group[e] >= 0)
      fixed[m.edge_vertices[2 * e]] = fixed[m.edge_vertices[2 * e + 1]] = true;
  return fixed;
}

std::vector<double> shortest_edges(const ContinuumMesh& m) {
  std::vector<double> shortest(m.vertex_count(), INFINITY);
  for (int e = 0; e < m.edge_count(); ++e) {
    const int a = m.edge_vertices[2 * e], b = m.edge_vertices[2 * e + 1];
    const double l = std::hypot(m.vertex_x[b] - m.vertex_x[a], m.vertex_y[b] - m.vertex_y[a]);
    shortest[a] = std::min(shortest[a], l), shortest[b] = std::min(shortest[b], l);
  }
  return shortest;
}
}  // namespace

TEST(MeshJitter, MovesInteriorNodesWithinTheFractionAndKeepsCurves) {
  const ContinuumMesh plain = load_mesh(square_with_notch(0.0, 1));
  const ContinuumMesh moved = load_mesh(square_with_notch(0.3, 7));
  ASSERT_EQ(plain.vertex_count(), moved.vertex_count());
  ASSERT_EQ(plain.triangle_count(), moved.triangle_count());
  const std::vector<bool> fixed_plain = on_curves(plain), fixed_moved = on_curves(moved);
  const std::vector<double> shortest = shortest_edges(plain);
  // Each moved node's nearest original node is its own: others lie at least 0.7 of an edge away.
  std::set<int> matched;
  double worst_fixed = 0.0, worst_ratio = 0.0, sum_ratio = 0.0;
  int interior = 0;
  for (int v = 0; v < moved.vertex_count(); ++v) {
    int nearest = -1;
    double best = INFINITY;
    for (int u = 0; u < plain.vertex_count(); ++u) {
      const double d = std::hypot(moved.vertex_x[v] - plain.vertex_x[u], moved.vertex_y[v] - plain.vertex_y[u]);
      if (d < best) best = d, nearest = u;
    }
    matched.insert(nearest);
    if (fixed_moved[v]) {
      EXPECT_TRUE(fixed_plain[nearest]);
      worst_fixed = std::max(worst_fixed, best);
      continue;
    }
    const double ratio = best / shortest[nearest];
    worst_ratio = std::max(worst_ratio, ratio);
    sum_ratio += ratio;
    ++interior;
  }
  const double mean_ratio = sum_ratio / interior;
  double smallest_area = INFINITY;
  for (int t = 0; t < moved.triangle_count(); ++t) {
    const int* v = &moved.triangle_vertices[3 * t];
    smallest_area = std::min(smallest_area, 0.5 * ((moved.vertex_x[v[1]] - moved.vertex_x[v[0]]) *
                                                       (moved.vertex_y[v[2]] - moved.vertex_y[v[0]]) -
                                                   (moved.vertex_x[v[2]] - moved.vertex_x[v[0]]) *
                                                       (moved.vertex_y[v[1]] - moved.vertex_y[v[0]])));
  }
  std::printf("%d interior nodes: move / shortest edge mean %.4f (uniform disc of 0.3: 0.2, tol 0.02), worst %.4f "
              "(<= 0.3); curve nodes moved %.3g m (0); one-to-one %zu of %d; smallest area %.3g m2 (> 0)\n",
              interior, mean_ratio, worst_ratio, worst_fixed, matched.size(), moved.vertex_count(), smallest_area);
  EXPECT_EQ(static_cast<int>(matched.size()), moved.vertex_count());
  EXPECT_LE(worst_fixed, 1e-12);
  EXPECT_LE(worst_ratio, 0.3 + 1e-9);
  // Halved moves (a spoilt triangle) only pull the mean below 0.2.
  EXPECT_NEAR(mean_ratio, 0.2, 0.02);
  EXPECT_GT(smallest_area, 0.0);
}

TEST(MeshJitter, ASeedGivesOneMesh) {
  const ContinuumMesh a = load_mesh(square_with_notch(0.3, 7)), b = load_mesh(square_with_notch(0.3, 7));
  const ContinuumMesh c = load_mesh(square_with_notch(0.3, 8));
  double same = 0.0, other = 0.0;
  for (int v = 0; v < a.vertex_count(); ++v) {
    same = std::max(same, std::hypot(a.vertex_x[v] - b.vertex_x[v], a.vertex_y[v] - b.vertex_y[v]));
    other = std::max(other, std::hypot(a.vertex_x[v] - c.vertex_x[v], a.vertex_y[v] - c.vertex_y[v]));
  }
  std::printf("seed 7 twice: largest difference %.3g m (0); seeds 7 and 8: %.3g m (> 0.1 of the 0.05 m size)\n",
              same, other);
  EXPECT_EQ(same, 0.0);
  EXPECT_GT(other, 0.005);
}
