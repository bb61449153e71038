// Conforming grains: seed placement, the Voronoi edges, short-edge collapse and the vertices moved off
// the boundary (the geometry before gmsh; the meshed grains are checked by verification.granite_grains).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/mesh/grains.hpp"

using namespace hydrofrac;

namespace {
// A disc of radius 1 with a hole of radius 0.2, both sampled at 256 segments.
BoundaryPolyline holed_disc() {
  BoundaryPolyline b;
  for (double radius : {1.0, 0.2})
    for (int k = 0; k < 256; ++k) {
      const double a0 = 2 * M_PI * k / 256, a1 = 2 * M_PI * (k + 1) / 256;
      b.segments.insert(b.segments.end(), {radius * std::cos(a0), radius * std::sin(a0), radius * std::cos(a1),
                                           radius * std::sin(a1)});
    }
  return b;
}

double nearest_seed_distance(const std::vector<double>& seeds, double x, double y, int skip_a, int skip_b) {
  double best = INFINITY;
  for (size_t s = 0; s < seeds.size() / 2; ++s)
    if (static_cast<int>(s) != skip_a && static_cast<int>(s) != skip_b)
      best = std::min(best, std::hypot(seeds[2 * s] - x, seeds[2 * s + 1] - y));
  return best;
}
}  // namespace

TEST(Grains, SeedsKeepTheirSpacingAndStayInside) {
  const BoundaryPolyline disc = holed_disc();
  const double area = M_PI * (1.0 - 0.04), spacing = grain_seed_spacing(area, 300);
  const std::vector<double> seeds = sample_grain_seeds(300, 7, spacing, disc);
  ASSERT_EQ(seeds.size(), 600u);
  double closest = INFINITY, nearest_wall = INFINITY;
  for (size_t s = 0; s < 300; ++s) {
    double wall = 0.0;
    disc.nearest_segment(seeds[2 * s], seeds[2 * s + 1], wall);
    nearest_wall = std::min(nearest_wall, wall);
    EXPECT_TRUE(disc.inside(seeds[2 * s], seeds[2 * s + 1]));
    for (size_t o = s + 1; o < 300; ++o)
      closest = std::min(closest, std::hypot(seeds[2 * s] - seeds[2 * o], seeds[2 * s + 1] - seeds[2 * o + 1]));
  }
  std::printf("300 seeds: closest pair %.4f, nearest the boundary %.4f (spacing %.4f)\n", closest, nearest_wall, spacing);
  EXPECT_GE(closest, spacing);
  EXPECT_GE(nearest_wall, 0.5 * spacing);
  // 0.7 of the mean spacing covers 0.38 of the plane; three times the grains cannot fit at the same spacing
  // (1.15 of it, past the jamming limit of random sequential placement, 0.55).
  EXPECT_THROW(sample_grain_seeds(900, 7, spacing, disc), InputError);
}

TEST(Grains, VoronoiEdgesLieOnTheBisectorsAndNoSeedIsNearer) {
  const BoundaryPolyline disc = holed_disc();
  const std::vector<double> seeds = sample_grain_seeds(200, 3, grain_seed_spacing(M_PI * 0.96, 200), disc);
  const VoronoiEdges e = voronoi_edges(seeds, -1.5, -1.5, 1.5, 1.5);
  double off_bisector = 0.0, intruder = INFINITY;
  for (int k = 0; k < e.edge_count(); ++k) {
    const int a = e.edge_seeds[2 * k], b = e.edge_seeds[2 * k + 1];
    for (int end = 0; end < 3; ++end) {  // both ends and the midpoint
      const int v0 = e.edge_vertices[2 * k], v1 = e.edge_vertices[2 * k + 1];
      const double u = 0.5 * end;
      const double x = e.vertex_x[v0] + u * (e.vertex_x[v1] - e.vertex_x[v0]);
      const double y = e.vertex_y[v0] + u * (e.vertex_y[v1] - e.vertex_y[v0]);
      const double da = std::hypot(seeds[2 * a] - x, seeds[2 * a + 1] - y);
      const double db = std::hypot(seeds[2 * b] - x, seeds[2 * b + 1] - y);
      off_bisector = std::max(off_bisector, std::abs(da - db) / da);
      intruder = std::min(intruder, (nearest_seed_distance(seeds, x, y, a, b) - da) / da);
    }
  }
  // A Voronoi vertex is where three cells meet: each is shared by its edges, about 3 edges per seed.
  std::printf("%d edges, %zu vertices for 200 seeds; off the bisector %.2e, other seeds at least %.2e farther\n",
              e.edge_count(), e.vertex_x.size(), off_bisector, intruder);
  EXPECT_LT(off_bisector, 1e-12);
  EXPECT_GT(intruder, -1e-12);  // a vertex is equidistant from three seeds: 0 there, positive elsewhere
  EXPECT_NEAR(static_cast<double>(e.edge_count()) / 200, 3.0, 0.25);
  EXPECT_NEAR(2.0 * e.edge_count() / static_cast<double>(e.vertex_x.size()), 3.0, 0.25);
}

TEST(Grains, ShortEdgesCollapseAndVerticesLeaveTheBoundary) {
  const BoundaryPolyline disc = holed_disc();
  const double spacing = grain_seed_spacing(M_PI * 0.96, 200), element = spacing / 5;
  const std::vector<double> seeds = sample_grain_seeds(200, 5, spacing, disc);
  VoronoiEdges e = voronoi_edges(seeds, -1.5, -1.5, 1.5, 1.5);
  const int before = e.edge_count();
  collapse_short_edges(e, element);
  double shortest = INFINITY;
  for (int k = 0; k < e.edge_count(); ++k) {
    const int v0 = e.edge_vertices[2 * k], v1 = e.edge_vertices[2 * k + 1];
    shortest = std::min(shortest, std::hypot(e.vertex_x[v1] - e.vertex_x[v0], e.vertex_y[v1] - e.vertex_y[v0]));
  }
  push_vertices_off_boundary(e, element, disc);
  double closest = INFINITY;
  for (size_t v = 0; v < e.vertex_x.size(); ++v) {
    double d = 0.0;
    disc.nearest_segment(e.vertex_x[v], e.vertex_y[v], d);
    closest = std::min(closest, d);
  }
  std::printf("%d edges, %d after the collapse; shortest %.4f (element %.4f); nearest vertex to the boundary %.4f\n",
              before, e.edge_count(), shortest, element, closest);
  EXPECT_GE(shortest, element);
  EXPECT_LT(e.edge_count(), before);
  EXPECT_GE(closest, element * (1 - 1e-9));
}

TEST(Grains, CrossingsNearACornerPassThroughIt) {
  BoundaryPolyline square;  // the unit square, its corners the geometry's points
  square.segments = {0, 0, 1, 0, 1, 0, 1, 1, 1, 1, 0, 1, 0, 1, 0, 0};
  square.corners = {0, 0, 1, 0, 1, 1, 0, 1};
  VoronoiEdges e;
  e.vertex_x = {0.5, 1.2, 0.5, 1.3};
  e.vertex_y = {0.5, -0.19, 0.5, 0.6};  // the first edge crosses x = 1 at y = 0.007, the second far from a corner
  e.edge_vertices = {0, 1, 2, 3};
  e.edge_seeds = {0, 1, 2, 3};
  snap_crossings_to_corners(e, 0.05, square);
  const double dx = e.vertex_x[1] - 0.5, dy = e.vertex_y[1] - 0.5;
  const double miss = std::abs((1.0 - 0.5) * dy - (0.0 - 0.5) * dx) / std::hypot(dx, dy);
  std::printf("the snapped edge misses the corner by %.2e; its length %.6f (was %.6f)\n", miss, std::hypot(dx, dy),
              std::hypot(0.7, -0.69));
  EXPECT_LT(miss, 1e-12);
  EXPECT_NEAR(std::hypot(dx, dy), std::hypot(0.7, -0.69), 1e-12);
  EXPECT_EQ(e.vertex_x[3], 1.3);  // untouched
  EXPECT_EQ(e.vertex_y[3], 0.6);
}
