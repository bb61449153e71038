// DFN generation: length and orientation distributions, seeding, and a conforming gmsh mesh whose
// DFN edges are pre-existing crack elements.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "hydrofrac/mesh/dfn.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
DfnOptions network(int count, long seed) {
  DfnOptions o;
  o.count = count;
  o.length_mean = 2.0;
  o.length_std = 0.5;
  o.orientation_mean = 60.0;
  o.orientation_std = 10.0;
  o.seed = seed;
  o.clearance = 0.125;
  return o;
}

bool in_square(double x, double y) { return x > 0 && x < 10 && y > 0 && y < 10; }
}  // namespace

TEST(Dfn, LengthAndOrientationFollowTheirDistributions) {
  DfnOptions o = network(3000, 3);
  o.clearance = 0.0;  // statistics only: let them cross freely
  auto inside = [](double x, double y) { return std::abs(x) < 1e4 && std::abs(y) < 1e4; };
  std::vector<DfnSegment> s = sample_dfn(o, -1e4, -1e4, 1e4, 1e4, inside);
  double sl = 0, sl2 = 0, sa = 0, sa2 = 0;
  for (const DfnSegment& d : s) {
    // Orientations are axial (a segment at 95 deg is one at -85 deg): measure them from the mean.
    double a = d.angle() * 180 / M_PI - 60.0;
    a -= 180.0 * std::round(a / 180.0);
    const double l = d.length();
    sl += l, sl2 += l * l, sa += a + 60.0, sa2 += a * a;
  }
  const double n = s.size(), ml = sl / n, sdl = std::sqrt(sl2 / n - ml * ml), ma = sa / n;
  const double sda = std::sqrt(sa2 / n - (ma - 60.0) * (ma - 60.0));
  std::printf("%zu segments: length mean %.4f m (2.0, tol 3 %%), std %.4f m (0.5, tol 6 %%); orientation mean %.3f deg "
              "(60, tol 0.5), std %.3f deg (10, tol 5 %%)\n", s.size(), ml, sdl, ma, sda);
  EXPECT_NEAR(ml / 2.0, 1.0, 0.03);
  EXPECT_NEAR(sdl / 0.5, 1.0, 0.06);
  EXPECT_NEAR(ma, 60.0, 0.5);
  EXPECT_NEAR(sda / 10.0, 1.0, 0.05);
}

TEST(Dfn, MeshedConformingAsPreexistingJoints) {
  const std::string geo = (std::filesystem::temp_directory_path() / "hydrofrac_dfn_block.geo").string();
  std::ofstream(geo) << "Point(1) = {0, 0, 0}; Point(2) = {10, 0, 0}; Point(3) = {10, 10, 0}; Point(4) = {0, 10, 0};\n"
                        "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
                        "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
                        "Physical Curve(\"boundary\") = {1, 2, 3, 4}; Physical Surface(\"rock\") = {1};\n";
  MeshOptions o;
  o.file = geo;
  o.size = 0.25;
  o.verbosity = 0;
  o.dfn = network(40, 11);
  ContinuumMesh a = load_mesh(o), b = load_mesh(o);
  FdemTopology topology = build_fdem_topology(a);
  const CurveGroup& dfn = a.curve_groups[a.curve_group_index("dfn", "test")];
  double meshed = 0;
  int preexisting = 0;
  for (int e : dfn.edges) {
    const int p = a.edge_vertices[2 * e], q = a.edge_vertices[2 * e + 1];
    meshed += std::hypot(a.vertex_x[q] - a.vertex_x[p], a.vertex_y[q] - a.vertex_y[p]);
    preexisting += topology.crack_preexisting[topology.edge_crack[e]];
  }
  double sampled = 0;
  const std::vector<DfnSegment> segments = sample_dfn(o.dfn, 0, 0, 10, 10, in_square);
  for (const DfnSegment& s : segments) sampled += s.length();
  const std::vector<double> pieces = split_at_crossings(segments);
  int crossings = 0;  // counted here independently: segment i crosses j where both parameters lie in (0, 1)
  for (size_t i = 0; i < segments.size(); ++i)
    for (size_t j = i + 1; j < segments.size(); ++j) {
      const DfnSegment &p = segments[i], &q = segments[j];
      auto side = [](const DfnSegment& l, double x, double y) {
        return (l.x1 - l.x0) * (y - l.y0) - (l.y1 - l.y0) * (x - l.x0);
      };
      crossings += side(p, q.x0, q.y0) * side(p, q.x1, q.y1) < 0 && side(q, p.x0, p.y0) * side(q, p.x1, p.y1) < 0;
    }
  std::printf("DFN: %zu segments with %d crossings, %zu pieces after splitting at them, %zu mesh edges (all embedded: %d), length "
              "%.10f m meshed vs %.10f m sampled; same seed gives the same mesh: %s\n", segments.size(), crossings,
              pieces.size() / 4, dfn.edges.size(), dfn.embedded_edge_count, meshed, sampled,
              a.vertex_x == b.vertex_x && a.triangle_vertices == b.triangle_vertices ? "yes" : "no");
  EXPECT_EQ(dfn.boundary_edge_count, 0);
  EXPECT_EQ(preexisting, static_cast<int>(dfn.edges.size()));
  EXPECT_NEAR(meshed / sampled, 1.0, 1e-9);
  EXPECT_GT(crossings, 0);
  EXPECT_EQ(pieces.size() / 4, segments.size() + 2 * crossings);  // each crossing splits two segments
  EXPECT_EQ(a.vertex_x, b.vertex_x);
  EXPECT_EQ(a.triangle_vertices, b.triangle_vertices);
}
