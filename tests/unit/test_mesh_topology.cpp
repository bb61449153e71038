// Meshes through gmsh and the FDEM topology derived from them; bad meshes are rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "hydrofrac/core/error.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
// A 2 x 1 block with an embedded fracture from (0.5, 0.3) to (1.5, 0.7) and a physical point.
const char* kFracturedBlock = R"(
Point(1) = {0, 0, 0}; Point(2) = {2, 0, 0}; Point(3) = {2, 1, 0}; Point(4) = {0, 1, 0};
Point(5) = {0.5, 0.3, 0}; Point(6) = {1.5, 0.7, 0}; Point(7) = {1.0, 0.2, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1}; Line(5) = {5, 6};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Curve{5} In Surface{1}; Point{7} In Surface{1};
Physical Curve("bottom") = {1}; Physical Curve("right") = {2}; Physical Curve("top") = {3};
Physical Curve("left") = {4}; Physical Curve("fracture") = {5}; Physical Point("well") = {7};
Physical Surface("granite") = {1};
)";

std::string write_temp(const std::string& name, const std::string& text) {
  std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string load_error(const std::string& file, double size = 0.1) {
  MeshOptions o;
  o.file = file;
  o.size = size;
  o.verbosity = 0;
  try {
    load_mesh(o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A .msh 4.1 file with 4 nodes of a unit square and two triangles given as (a b c), (d e f).
std::string square_msh(const char* triangle1, const char* triangle2, const char* node3 = "1 1 0") {
  return std::string("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 1 0\n1 0 0 0 1 1 0 0 0\n$EndEntities\n"
                     "$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n") +
         node3 + "\n0 1 0\n$EndNodes\n$Elements\n1 2 1 2\n2 1 2 2\n1 " + triangle1 + "\n2 " + triangle2 +
         "\n$EndElements\n";
}
}  // namespace

TEST(Mesh, GeoWithEmbeddedFractureAndNamedGroups) {
  ContinuumMesh mesh = test::mesh_from_geo(kFracturedBlock, 0.1, "fractured");
  ASSERT_EQ(mesh.region_names.size(), 1u);
  EXPECT_EQ(mesh.region_names[0], "granite");
  const CurveGroup& fracture = mesh.curve_groups[mesh.curve_group_index("fracture", "test")];
  double fracture_length = 0;
  for (int e : fracture.edges) {
    int a = mesh.edge_vertices[2 * e], b = mesh.edge_vertices[2 * e + 1];
    fracture_length += std::hypot(mesh.vertex_x[b] - mesh.vertex_x[a], mesh.vertex_y[b] - mesh.vertex_y[a]);
  }
  const double exact = std::hypot(1.0, 0.4);
  std::printf("embedded fracture: %zu edges, all interior: %d, length %.12f m (exact %.12f)\n", fracture.edges.size(),
              fracture.embedded_edge_count, fracture_length, exact);
  EXPECT_EQ(fracture.boundary_edge_count, 0);
  EXPECT_GT(fracture.embedded_edge_count, 5);
  EXPECT_NEAR(fracture_length, exact, 1e-12);
  const CurveGroup& left = mesh.curve_groups[mesh.curve_group_index("left", "test")];
  EXPECT_EQ(left.embedded_edge_count, 0);
  EXPECT_GT(left.boundary_edge_count, 5);
  const PointGroup& well = mesh.point_groups[mesh.point_group_index("well", "test")];
  ASSERT_EQ(well.vertices.size(), 1u);
  EXPECT_NEAR(mesh.vertex_x[well.vertices[0]], 1.0, 1e-14);
  EXPECT_NEAR(mesh.vertex_y[well.vertices[0]], 0.2, 1e-14);
}

TEST(Mesh, RefinementNearANamedCurve) {
  MeshOptions o;
  o.file = write_temp("hydrofrac_refine.geo", kFracturedBlock);
  o.size = 0.1;
  o.refine_groups = {"fracture"};
  o.refine_size = 0.02;
  o.refine_distance = 0.2;
  o.verbosity = 0;
  ContinuumMesh refined = load_mesh(o);
  const CurveGroup& fracture = refined.curve_groups[refined.curve_group_index("fracture", "test")];
  double near = 0;
  for (int e : fracture.edges) {
    int a = refined.edge_vertices[2 * e], b = refined.edge_vertices[2 * e + 1];
    near += std::hypot(refined.vertex_x[b] - refined.vertex_x[a], refined.vertex_y[b] - refined.vertex_y[a]);
  }
  near /= fracture.edges.size();
  std::printf("refined mesh: %d triangles, mean fracture edge %.4f m (asked 0.02), mean edge %.4f m\n",
              refined.triangle_count(), near, refined.mean_edge_length());
  EXPECT_LT(near, 0.03);
  EXPECT_GT(refined.mean_edge_length(), 1.5 * near);

  o.refine_groups = {"well"};  // a physical point
  ContinuumMesh around_point = load_mesh(o);
  const PointGroup& well = around_point.point_groups[around_point.point_group_index("well", "test")];
  const int v = well.vertices[0];
  double nearest = INFINITY;
  for (int e = 0; e < around_point.edge_count(); ++e) {
    int a = around_point.edge_vertices[2 * e], b = around_point.edge_vertices[2 * e + 1];
    if (a != v && b != v) continue;
    nearest = std::min(nearest, std::hypot(around_point.vertex_x[b] - around_point.vertex_x[a],
                                           around_point.vertex_y[b] - around_point.vertex_y[a]));
  }
  std::printf("refined at a point: %d triangles, shortest edge at the well %.4f m (asked 0.02)\n",
              around_point.triangle_count(), nearest);
  EXPECT_LT(nearest, 0.03);
}

TEST(Topology, EveryTriangleOwnsItsNodesAndEveryInteriorEdgeACrackElement) {
  ContinuumMesh mesh = test::mesh_from_geo(kFracturedBlock, 0.1, "fractured");
  FdemTopology topo = build_fdem_topology(mesh);
  int interior = 0, boundary = 0;
  for (int e = 0; e < mesh.edge_count(); ++e) (mesh.is_boundary_edge(e) ? boundary : interior)++;
  std::printf("%d triangles, %d FDEM nodes, %d crack elements (%d interior edges), %d boundary edges\n",
              mesh.triangle_count(), topo.node_count(), topo.crack_count(), interior, topo.boundary_edge_count());
  EXPECT_EQ(topo.node_count(), 3 * mesh.triangle_count());
  EXPECT_EQ(topo.crack_count(), interior);
  EXPECT_EQ(topo.boundary_edge_count(), boundary);
  // Euler for a disc: V - E + T = 1.
  EXPECT_EQ(mesh.vertex_count() - mesh.edge_count() + mesh.triangle_count(), 1);
  // Both maps agree: vertex -> nodes -> vertex.
  for (int v = 0; v < mesh.vertex_count(); ++v)
    for (int p = topo.vertex_node_offset[v]; p < topo.vertex_node_offset[v + 1]; ++p)
      ASSERT_EQ(topo.node_vertex[topo.vertex_nodes[p]], v);
  EXPECT_EQ(topo.vertex_node_offset.back(), topo.node_count());
  // Crack elements: edge <-> crack both ways; a and b sides meet at the same vertices, in different triangles.
  int preexisting = 0;
  for (int c = 0; c < topo.crack_count(); ++c) {
    int e = topo.crack_edge[c];
    ASSERT_EQ(topo.edge_crack[e], c);
    EXPECT_EQ(topo.node_vertex[topo.crack_a0[c]], topo.node_vertex[topo.crack_b0[c]]);
    EXPECT_EQ(topo.node_vertex[topo.crack_a1[c]], topo.node_vertex[topo.crack_b1[c]]);
    EXPECT_NE(topo.crack_a0[c] / 3, topo.crack_b0[c] / 3);
    EXPECT_EQ(topo.crack_a0[c] / 3, topo.crack_a1[c] / 3);
    preexisting += topo.crack_preexisting[c];
  }
  const CurveGroup& fracture = mesh.curve_groups[mesh.curve_group_index("fracture", "test")];
  EXPECT_EQ(preexisting, static_cast<int>(fracture.edges.size()));
  for (int e : fracture.edges) EXPECT_TRUE(topo.crack_preexisting[topo.edge_crack[e]]);
  // Boundary edges keep their names; their outward normal points out of the block.
  std::set<std::string> names;
  for (int b = 0; b < topo.boundary_edge_count(); ++b) {
    ASSERT_GE(topo.boundary_group[b], 0);
    names.insert(mesh.curve_groups[topo.boundary_group[b]].name);
    int n0 = topo.boundary_node0[b], n1 = topo.boundary_node1[b];
    double x0 = mesh.vertex_x[topo.node_vertex[n0]], y0 = mesh.vertex_y[topo.node_vertex[n0]];
    double x1 = mesh.vertex_x[topo.node_vertex[n1]], y1 = mesh.vertex_y[topo.node_vertex[n1]];
    double nx = y1 - y0, ny = -(x1 - x0), mx = 0.5 * (x0 + x1) - 1.0, my = 0.5 * (y0 + y1) - 0.5;
    EXPECT_GT(nx * mx + ny * my, 0.0);
  }
  EXPECT_EQ(names, (std::set<std::string>{"bottom", "right", "top", "left"}));
}

TEST(Mesh, ReadsMsh41AndFlipsAClockwiseSurface) {
  std::string ok = load_error(write_temp("hydrofrac_cw.msh", square_msh("1 3 2", "1 4 3")));
  EXPECT_EQ(ok, "") << ok;
}

TEST(Mesh, RejectsBadMeshesWithClearMessages) {
  struct Case {
    const char* what;
    std::string error;
    const char* must_contain;
  };
  std::vector<Case> cases = {
      {"inverted triangle", load_error(write_temp("hydrofrac_inv.msh", square_msh("1 2 3", "1 4 3"))), "inverted"},
      {"degenerate triangle",
       load_error(write_temp("hydrofrac_deg.msh", square_msh("1 2 3", "1 3 4", "2 0 0"))), "degenerate"},
      {"missing file", load_error("/nonexistent/block.geo"), "block.geo"},
  };
  for (const Case& c : cases) {
    std::printf("%s -> %s\n", c.what, c.error.c_str());
    EXPECT_NE(c.error.find(c.must_contain), std::string::npos) << c.what << ": " << c.error;
    EXPECT_EQ(c.error.find('\n'), std::string::npos) << "one line";
  }
  ContinuumMesh mesh = test::rectangle(1, 1, 0.25);
  try {
    mesh.curve_group_index("lft", "mech_bc_lft");
    ADD_FAILURE() << "unknown boundary accepted";
  } catch (const InputError& e) {
    std::printf("unknown boundary -> %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("left"), std::string::npos);
  }
}
