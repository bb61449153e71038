// A pre-existing joint open by a gap g (-mech_joint_aperture), its faces pulled together by a suction p.
// While the gap is wider than the closure the suction causes, the faces carry nothing, and by linearity
// the aperture is exactly g minus the opening the same mesh gives under a pressure +p without a gap.
// Where the gap is narrower they touch: the implicit solve (the gap in its right-hand side) and explicit
// dynamic relaxation (the kernels, the gap an offset of the opening) must then agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kE = 25e9, kNu = 0.25, kA = 1.0, kP = 2e6;

ContinuumMesh joint_mesh() {
  const std::string geo =
      "W = 4; a = 1;\n"
      "Point(1) = {-W, -W, 0}; Point(2) = {W, -W, 0}; Point(3) = {W, W, 0}; Point(4) = {-W, W, 0};\n"
      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
      "Point(5) = {-a, 0, 0}; Point(6) = {a, 0, 0}; Line(5) = {5, 6}; Curve{5} In Surface{1};\n"
      "Transfinite Curve{5} = 21;\n"
      "Physical Curve(\"joint\") = {5}; Physical Curve(\"outer\") = {1, 2, 3, 4}; Physical Surface(\"rock\") = {1};\n";
  return test::mesh_from_geo(geo, 0.4, "joint_gap");
}

struct JointSetup {
  ContinuumMesh mesh = joint_mesh();
  FdemTopology topology = build_fdem_topology(mesh);
  std::vector<int> joint = test::preexisting_cracks(topology);
};

// Apertures along the joint after the quasi-static solve (steps = 0) or damped explicit steps.
std::vector<double> apertures(const JointSetup& s, double gap, double pressure, int steps) {
  MechOptions o = test::elastic_options(kE, kNu, 2700.0);
  test::enable_fracture(o, {1e8, 3e8, 30.0, 30.0, 1e5, 1e6});
  o.joint_aperture = gap;
  o.damping_critical = 0.02;
  test::add_bc(o, s.mesh, "outer", "fixed");
  resolve_mech_options(o, s.mesh);
  FdemSolver solver(PETSC_COMM_WORLD, s.mesh, s.topology, o);
  solver.set_crack_pressure(s.joint, std::vector<double>(2 * s.joint.size(), pressure));
  if (steps == 0) solver.solve_quasistatic();
  for (int k = 0; k < steps; ++k) solver.step();
  std::vector<double> w;
  for (int c : s.joint) w.push_back(solver.crack_aperture(c));
  return w;
}
}  // namespace

TEST(JointGap, OpenGapClosesElastically) {
  JointSetup s;
  const std::vector<double> opened = apertures(s, 0.0, kP, 0);
  const double w_max = *std::max_element(opened.begin(), opened.end()), gap = 2.0 * w_max;
  const std::vector<double> closed = apertures(s, gap, -kP, 0);
  double worst = 0.0;
  for (size_t k = 0; k < opened.size(); ++k) worst = std::max(worst, std::abs(closed[k] - (gap - opened[k])) / gap);
  std::printf("gap %.3e m (twice the largest opening under +p): aperture under -p against g - w(+p): worst %.1e of g "
              "(tolerance 1e-6: the round-off of the penalty-stiff solve)\n", gap, worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(JointGap, NarrowGapTouchesInTheMiddle) {
  JointSetup s;
  const std::vector<double> opened = apertures(s, 0.0, kP, 0);
  const double gap = 0.5 * *std::max_element(opened.begin(), opened.end());
  const std::vector<double> implicit = apertures(s, gap, -kP, 0), relaxed = apertures(s, gap, -kP, 40000);
  double error2 = 0.0, norm2 = 0.0;
  int touching = 0;
  for (size_t k = 0; k < implicit.size(); ++k) {
    error2 += (relaxed[k] - implicit[k]) * (relaxed[k] - implicit[k]);
    norm2 += gap * gap;
    touching += implicit[k] == 0.0;
  }
  std::printf("gap %.3e m: %d of %zu elements touch; dynamic relaxation against the implicit solve: %.2e of g "
              "(tolerance 1e-2)\n", gap, touching, implicit.size(), std::sqrt(error2 / norm2));
  EXPECT_GT(touching, 0);
  EXPECT_LT(touching, static_cast<int>(implicit.size()));
  EXPECT_LT(std::sqrt(error2 / norm2), 1e-2);
}

// A joint held shut by the in-situ stress (sigma_yy = -10 MPa across it): the gap that carries the
// traction is part of its opening, so under a fluid pressure below the stress it stays shut (aperture
// = the residual one, exactly), and above it opens as a joint free of stress would under the net
// pressure p - |sigma_yy| (superposition, joint fully open).
TEST(JointGap, InsituStressHoldsTheJointShut) {
  JointSetup s;
  const double stress = -10e6, residual = 1e-6;
  auto relaxed = [&](double pressure, bool insitu) {
    MechOptions o = test::elastic_options(kE, kNu, 2700.0);
    test::enable_fracture(o, {1e8, 3e8, 30.0, 30.0, 1e5, 1e6});
    o.residual_aperture = residual;
    o.damping_critical = 0.02;
    if (insitu) o.insitu_stress[1] = stress, o.insitu_on = true;
    test::add_bc(o, s.mesh, "outer", "fixed");
    resolve_mech_options(o, s.mesh);
    FdemSolver solver(PETSC_COMM_WORLD, s.mesh, s.topology, o);
    solver.set_crack_pressure(s.joint, std::vector<double>(2 * s.joint.size(), pressure));
    for (int k = 0; k < 40000; ++k) solver.step();
    std::vector<double> w;
    for (int c : s.joint) w.push_back(solver.crack_aperture(c) - residual);
    return w;
  };
  const std::vector<double> shut = relaxed(0.5 * -stress, true);
  const double widest_shut = *std::max_element(shut.begin(), shut.end());
  const std::vector<double> open = relaxed(2.0 * -stress, true), net = relaxed(-stress, false);
  double error2 = 0.0, norm2 = 0.0;
  for (size_t k = 0; k < open.size(); ++k) error2 += (open[k] - net[k]) * (open[k] - net[k]), norm2 += net[k] * net[k];
  std::printf("joint under sigma_yy = %.0f MPa: at p = 5 MPa the widest aperture over the residual is %.1e m (shut); "
              "at p = 20 MPa against no stress and p = 10 MPa: %.2e relative (tolerance 1e-2), largest %.3e m\n",
              stress / 1e6, widest_shut, std::sqrt(error2 / norm2), *std::max_element(open.begin(), open.end()));
  EXPECT_EQ(widest_shut, 0.0);
  EXPECT_LT(std::sqrt(error2 / norm2), 1e-2);
}
