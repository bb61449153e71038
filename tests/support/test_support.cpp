#include "test_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>

#include <filesystem>
#include <fstream>

namespace hydrofrac::test {

ContinuumMesh mesh_from_geo(const std::string& geo, double size, const std::string& name) {
  const std::string dir = std::filesystem::temp_directory_path() / ("hydrofrac_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name + ".geo";
  std::ofstream(path) << geo;
  MeshOptions options;
  options.file = path;
  options.size = size;
  options.verbosity = 0;
  ContinuumMesh mesh = load_mesh(options);
  std::filesystem::remove_all(dir);
  return mesh;
}

ContinuumMesh borehole(double half_width, double radius) {
  const std::string geo =
      "W = " + std::to_string(half_width) + "; R = " + std::to_string(radius) + ";\n"
      "Point(1) = {-W, -W, 0}; Point(2) = {W, -W, 0}; Point(3) = {W, W, 0}; Point(4) = {-W, W, 0};\n"
      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
      "Point(5) = {0, 0, 0}; Point(6) = {R, 0, 0}; Point(7) = {0, R, 0}; Point(8) = {-R, 0, 0}; Point(9) = {0, -R, 0};\n"
      "Circle(5) = {6, 5, 7}; Circle(6) = {7, 5, 8}; Circle(7) = {8, 5, 9}; Circle(8) = {9, 5, 6};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7, 8}; Plane Surface(1) = {1, 2};\n"
      "Field[1] = Distance; Field[1].CurvesList = {5, 6, 7, 8}; Field[1].NumPointsPerCurve = 100;\n"
      "Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = 0.15 * R; Field[2].SizeMax = 0.15 * W;\n"
      "Field[2].DistMin = 0.2 * R; Field[2].DistMax = 0.8 * W; Background Field = 2;\n"
      "Mesh.CharacteristicLengthExtendFromBoundary = 0;\n"
      "Physical Curve(\"wall\") = {5, 6, 7, 8}; Physical Curve(\"outer\") = {1, 2, 3, 4};\n"
      "Physical Surface(\"rock\") = {1};\n";
  return mesh_from_geo(geo, 0.15 * half_width, "borehole");
}

ContinuumMesh rectangle(double width, double height, double size) {
  std::string geo = "Point(1) = {0, 0, 0};\nPoint(2) = {" + std::to_string(width) + ", 0, 0};\nPoint(3) = {" +
                    std::to_string(width) + ", " + std::to_string(height) + ", 0};\nPoint(4) = {0, " +
                    std::to_string(height) +
                    ", 0};\n"
                    "Line(1) = {1, 2};\nLine(2) = {2, 3};\nLine(3) = {3, 4};\nLine(4) = {4, 1};\n"
                    "Curve Loop(1) = {1, 2, 3, 4};\nPlane Surface(1) = {1};\n"
                    "Physical Curve(\"bottom\") = {1};\nPhysical Curve(\"right\") = {2};\n"
                    "Physical Curve(\"top\") = {3};\nPhysical Curve(\"left\") = {4};\n"
                    "Physical Surface(\"rock\") = {1};\n";
  return mesh_from_geo(geo, size, "rectangle");
}

MechOptions elastic_options(double youngs_modulus, double poisson_ratio, double density) {
  MechOptions o;
  Material m;
  m.youngs_modulus = youngs_modulus;
  m.poisson_ratio = poisson_ratio;
  m.density = density;
  o.materials = {m};
  return o;
}

void enable_fracture(MechOptions& options, const Strength& s) {
  Material& m = options.materials[0];
  m.tensile_strength = s.tensile;
  m.cohesion = s.cohesion;
  m.friction_angle = s.friction_angle;
  m.residual_friction_angle = s.residual_friction_angle;
  m.fracture_energy_mode1 = s.mode1;
  m.fracture_energy_mode2 = s.mode2;
  options.fracturing = true;
  options.softening.prepare();
}

double probe_pressure(const ContinuumMesh& mesh, const FlowSolver& flow, double x, double y) {
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const int* v = &mesh.triangle_vertices[3 * t];
    const double x0 = mesh.vertex_x[v[0]], y0 = mesh.vertex_y[v[0]], x1 = mesh.vertex_x[v[1]], y1 = mesh.vertex_y[v[1]];
    const double x2 = mesh.vertex_x[v[2]], y2 = mesh.vertex_y[v[2]];
    const double area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    const double l1 = ((x - x0) * (y2 - y0) - (x2 - x0) * (y - y0)) / area;
    const double l2 = ((x1 - x0) * (y - y0) - (x - x0) * (y1 - y0)) / area;
    const double l0 = 1.0 - l1 - l2;
    if (l0 >= -1e-12 && l1 >= -1e-12 && l2 >= -1e-12)
      return l0 * flow.vertex_pressure(v[0]) + l1 * flow.vertex_pressure(v[1]) + l2 * flow.vertex_pressure(v[2]);
  }
  ADD_FAILURE() << "probe (" << x << ", " << y << ") lies outside the mesh";
  return 0.0;
}

std::vector<int> preexisting_cracks(const FdemTopology& topology) {
  std::vector<int> cracks;
  for (int c = 0; c < topology.crack_count(); ++c)
    if (topology.crack_preexisting[c]) cracks.push_back(c);
  return cracks;
}

double crack_volume(const FdemSolver& solver, const std::vector<int>& cracks) {
  const FdemTopology& topology = solver.topology();
  const NodeState& nodes = solver.nodes();
  double volume = 0.0;
  for (int c : cracks) {
    double opening, slip;
    solver.crack_opening_slip(c, opening, slip);
    const int a0 = topology.crack_a0[c], a1 = topology.crack_a1[c];
    volume += opening * std::hypot(nodes.ref_x[a1] - nodes.ref_x[a0], nodes.ref_y[a1] - nodes.ref_y[a0]);
  }
  return volume;
}

void add_bc(MechOptions& options, const ContinuumMesh& mesh, const std::string& boundary, const std::string& text) {
  options.boundary_conditions.push_back(parse_boundary_condition(boundary, text, mesh));
}

}  // namespace hydrofrac::test
