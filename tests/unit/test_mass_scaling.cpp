// Mass scaling (-mech_mass_scaling, -mech_mass_scaling_dt): inertia only. A uniform factor s lengthens
// the stable step by sqrt(s); selective scaling lifts the smallest elements to the target step; the
// weight under gravity and a quasi-static answer stay those of the true mass.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kE = 30e9, kNu = 0.25, kRho = 2500.0;

// A 1 m x 0.2 m bar refined at its left end: a wide spread of element sizes.
ContinuumMesh graded_bar() {
  const std::string geo =
      "Point(1) = {0, 0, 0, 0.005}; Point(2) = {1, 0, 0, 0.05}; Point(3) = {1, 0.2, 0, 0.05}; Point(4) = {0, 0.2, 0, 0.005};\n"
      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
      "Physical Curve(\"bottom\") = {1}; Physical Curve(\"right\") = {2}; Physical Curve(\"top\") = {3};\n"
      "Physical Curve(\"left\") = {4}; Physical Surface(\"rock\") = {1};\n"
      "Mesh.CharacteristicLengthFromPoints = 1;\n";
  return test::mesh_from_geo(geo, 0.05, "graded_bar");
}

MechOptions options(const ContinuumMesh& mesh, double uniform, double target) {
  MechOptions o = test::elastic_options(kE, kNu, kRho);
  o.mass_scaling = uniform;
  o.mass_scaling_dt = target;
  o.gravity_on = true;
  o.gravity[1] = -9.81;
  test::add_bc(o, mesh, "bottom", "fixed");
  resolve_mech_options(o, mesh);
  return o;
}

double settlement(const FdemSolver& solver) {  // largest downward displacement, m
  double most = 0.0;
  const NodeState& nodes = solver.nodes();
  for (size_t i = 0; i < nodes.y.size(); ++i) most = std::max(most, nodes.ref_y[i] - nodes.y[i]);
  return most;
}
}  // namespace

TEST(MassScaling, UniformAndSelective) {
  ContinuumMesh mesh = graded_bar();
  FdemTopology topology = build_fdem_topology(mesh);
  FdemSolver plain(PETSC_COMM_SELF, mesh, topology, options(mesh, 1.0, 0.0));
  FdemSolver uniform(PETSC_COMM_SELF, mesh, topology, options(mesh, 4.0, 0.0));
  const double base = plain.stable_step().lanczos;
  const double ratio = uniform.stable_step().lanczos / base;
  std::printf("uniform x4: stable step %.4e -> %.4e s, ratio %.6f (sqrt(4) = 2), added mass %.3f\n", base,
              uniform.stable_step().lanczos, ratio, uniform.added_mass_fraction());
  EXPECT_NEAR(ratio, 2.0, 1e-6);
  EXPECT_NEAR(uniform.added_mass_fraction(), 3.0, 1e-12);
  const double target = 4.0 * base;
  FdemSolver selective(PETSC_COMM_SELF, mesh, topology, options(mesh, 1.0, target));
  const double reached = selective.stable_step().lanczos / target;
  std::printf("selective to %.4e s: stable step %.4e s (%.3f of the target), added mass %.3f of the true mass\n",
              target, selective.stable_step().lanczos, reached, selective.added_mass_fraction());
  EXPECT_NEAR(reached, 1.0, 0.05);  // element estimates, then one pass on the assembled (Lanczos) step
  EXPECT_GT(selective.added_mass_fraction(), 0.0);
  EXPECT_LT(selective.added_mass_fraction(), 15.0);  // uniform scaling needs x16 for the same step
  // Gravity keeps the true mass: the quasi-static column carries the same load either way.
  FdemSolver scaled(PETSC_COMM_SELF, mesh, topology, options(mesh, 1.0, target));
  plain.solve_quasistatic();
  scaled.solve_quasistatic();
  const double u0 = settlement(plain), u1 = settlement(scaled);
  std::printf("quasi-static settlement under gravity: %.9e m with the true mass, %.9e m mass-scaled\n", u0, u1);
  EXPECT_GT(u0, 0.0);
  EXPECT_NEAR(u1 / u0, 1.0, 1e-9);
}
