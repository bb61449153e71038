// Sneddon: a pre-existing crack of half-length a held at internal pressure p in a plane-strain body
// 40a wide opens as w(x) = (4 p a / E') sqrt(1 - x^2/a^2), volume 2 pi p a^2 / E'. Solved by the
// quasi-static implicit mode on the FDEM elements, the pressure applied on the crack faces (Eq. 7.24).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kE = 25.008e9, kNu = 0.2504, kA = 1.0, kP = 2e6;
const double kEPrime = kE / (1.0 - kNu * kNu);

ContinuumMesh crack_mesh(double h) {
  char geo[2048];
  std::snprintf(geo, sizeof geo,
                "W = 20; a = 1;\n"
                "Point(1) = {-W, -W, 0}; Point(2) = {W, -W, 0}; Point(3) = {W, W, 0}; Point(4) = {-W, W, 0};\n"
                "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
                "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
                "Point(5) = {-a, 0, 0}; Point(6) = {a, 0, 0}; Line(5) = {5, 6}; Curve{5} In Surface{1};\n"
                "Transfinite Curve{5} = %d Using Bump 0.25;\n"
                "Field[1] = Distance; Field[1].CurvesList = {5}; Field[1].NumPointsPerCurve = 400;\n"
                "Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = %.6g; Field[2].SizeMax = 1.5;\n"
                "Field[2].DistMin = 1.5; Field[2].DistMax = 12;\n"
                "Field[3] = Distance; Field[3].PointsList = {5, 6};\n"
                "Field[4] = Threshold; Field[4].InField = 3; Field[4].SizeMin = %.6g; Field[4].SizeMax = 10;\n"
                "Field[4].DistMin = 0.02; Field[4].DistMax = 0.4;\n"
                "Field[5] = Min; Field[5].FieldsList = {2, 4}; Background Field = 5;\n"
                "Mesh.CharacteristicLengthExtendFromBoundary = 0;\n"
                "Physical Curve(\"crack\") = {5}; Physical Curve(\"outer\") = {1, 2, 3, 4};\n"
                "Physical Surface(\"rock\") = {1};\n",
                static_cast<int>(std::lround(2 * kA / h)) + 1, h, 0.25 * h);
  return test::mesh_from_geo(geo, 3.0, "sneddon");
}

struct SneddonResult {
  double l2, volume_error, max_opening, longest;
  int elements;
};

SneddonResult solve(double h, double penalty_factor) {
  ContinuumMesh mesh = crack_mesh(h);
  FdemTopology topology = build_fdem_topology(mesh);
  MechOptions o = test::elastic_options(kE, kNu, 2700.0);
  test::enable_fracture(o, {1e8, 3e8, 30.0, 30.0, 1e5, 1e6});  // the crack is a joint; nothing else opens
  o.penalty_normal = o.penalty_tangential = penalty_factor * kE;
  test::add_bc(o, mesh, "outer", "fixed");
  resolve_mech_options(o, mesh);
  FdemSolver solver(PETSC_COMM_WORLD, mesh, topology, o);
  const std::vector<int> cracks = test::preexisting_cracks(topology);
  solver.set_crack_pressure(cracks, std::vector<double>(2 * cracks.size(), kP));
  solver.solve_quasistatic();
  const NodeState& nodes = solver.nodes();
  double error2 = 0.0, norm2 = 0.0, volume = 0.0, max_opening = 0.0, longest = 0.0;
  for (int c : cracks) {
    const int a0 = topology.crack_a0[c], a1 = topology.crack_a1[c];
    const double x = 0.5 * (nodes.ref_x[a0] + nodes.ref_x[a1]);
    const double length = std::hypot(nodes.ref_x[a1] - nodes.ref_x[a0], nodes.ref_y[a1] - nodes.ref_y[a0]);
    double opening, slip;
    solver.crack_opening_slip(c, opening, slip);
    const double exact = 4.0 * kP * kA / kEPrime * std::sqrt(std::max(0.0, 1.0 - x * x / (kA * kA)));
    error2 += length * (opening - exact) * (opening - exact);
    norm2 += length * exact * exact;
    volume += length * opening;
    max_opening = std::max(max_opening, opening);
    longest = std::max(longest, length);
  }
  const double exact_volume = 2.0 * M_PI * kP * kA * kA / kEPrime;
  return {std::sqrt(error2 / norm2), volume / exact_volume - 1.0, max_opening, longest, static_cast<int>(cracks.size())};
}
}  // namespace

TEST(Sneddon, PressurisedCrackOpening) {
  std::printf("closed form: w_max = %.4e m, V = %.4e m2 (E' = %.4e Pa)\n", 4 * kP * kA / kEPrime,
              2 * M_PI * kP * kA * kA / kEPrime, kEPrime);
  // Crack elements graded towards the tips (gmsh Bump 0.25); h below is the mean, the longest is printed.
  double previous = 0.0;
  SneddonResult finest{};
  for (double h : {0.1, 0.05, 0.025}) {
    const SneddonResult r = solve(h, 1000.0);
    std::printf("%d crack elements (mean a/%.0f, longest a/%.1f), pn = 1000 E: L2 error of w %.3f %%, volume %+.3f %%, "
                "w_max %.4e m", r.elements, kA / h, kA / r.longest, 100 * r.l2, 100 * r.volume_error, r.max_opening);
    if (previous > 0.0) std::printf(", observed order %.2f", std::log2(previous / r.l2));
    std::printf("\n");
    if (previous > 0.0) {
      EXPECT_LT(r.l2, previous);  // the error falls under refinement
    }
    previous = r.l2;
    finest = r;
  }
  ASSERT_LE(finest.longest, kA / 20 * (1 + 1e-9));
  std::printf("longest element a/%.1f (<= a/20): L2 %.3f %% (tolerance 3 %%), volume %.3f %% (tolerance 2 %%)\n",
              kA / finest.longest, 100 * finest.l2, 100 * std::abs(finest.volume_error));
  EXPECT_LT(finest.l2, 0.03);
  EXPECT_LT(std::abs(finest.volume_error), 0.02);
  // The default penalty 100 E: the crack-element springs add compliance, which opens the crack more.
  const SneddonResult soft = solve(0.025, 100.0);
  std::printf("same mesh, default pn = 100 E: L2 %.3f %%, volume %+.3f %% (tolerances 3 %%, 2 %%)\n", 100 * soft.l2,
              100 * soft.volume_error);
  EXPECT_LT(soft.l2, 0.03);
  EXPECT_LT(std::abs(soft.volume_error), 0.02);
}

// The same load in the explicit dynamic mode: the fluid pressure's work enters the energy balance,
// and with damping the crack settles on the opening of the quasi-static solve.
TEST(Sneddon, ExplicitPressureWorkAndRelaxation) {
  const std::string geo =
      "W = 4; a = 1;\n"
      "Point(1) = {-W, -W, 0}; Point(2) = {W, -W, 0}; Point(3) = {W, W, 0}; Point(4) = {-W, W, 0};\n"
      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
      "Point(5) = {-a, 0, 0}; Point(6) = {a, 0, 0}; Line(5) = {5, 6}; Curve{5} In Surface{1};\n"
      "Physical Curve(\"crack\") = {5}; Physical Curve(\"outer\") = {1, 2, 3, 4}; Physical Surface(\"rock\") = {1};\n";
  ContinuumMesh mesh = test::mesh_from_geo(geo, 0.4, "sneddon_dynamic");
  FdemTopology topology = build_fdem_topology(mesh);
  double quasistatic_volume = 0.0;
  for (bool damped : {false, true}) {
    MechOptions o = test::elastic_options(kE, kNu, 2700.0);
    test::enable_fracture(o, {1e8, 3e8, 30.0, 30.0, 1e5, 1e6});
    test::add_bc(o, mesh, "outer", "fixed");
    if (damped) o.damping_critical = 0.02;
    resolve_mech_options(o, mesh);
    FdemSolver solver(PETSC_COMM_WORLD, mesh, topology, o);
    const std::vector<int> cracks = test::preexisting_cracks(topology);
    solver.set_crack_pressure(cracks, std::vector<double>(2 * cracks.size(), kP));
    if (damped) {
      FdemSolver reference(PETSC_COMM_WORLD, mesh, topology, o);
      reference.set_crack_pressure(cracks, std::vector<double>(2 * cracks.size(), kP));
      reference.solve_quasistatic();
      quasistatic_volume = test::crack_volume(reference, cracks);
    }
    const int steps = damped ? 40000 : 4000;
    for (int s = 0; s < steps; ++s) solver.step();
    solver.request_energy();
    solver.step();
    const EnergyTerms& e = solver.energies();
    std::printf("%s: %d steps, work of the fluid pressure %.4e J/m, elastic %.4e, kinetic %.4e, damping %.4e; "
                "balance error %.2e (tolerance 1e-3)\n", damped ? "damped" : "undamped", steps + 1, e.external_work,
                e.elastic, e.kinetic, e.damping_dissipation, e.balance_error);
    EXPECT_LT(std::abs(e.balance_error), 1e-3);
    EXPECT_GT(e.external_work, 0.0);
    EXPECT_NEAR(e.fluid_work, e.external_work, 1e-12 * e.external_work);  // the fluid is the only load
    if (damped) {
      const double v = test::crack_volume(solver, cracks);
      std::printf("damped crack volume %.5e m2, quasi-static solve %.5e m2: difference %.3f %% (tolerance 1 %%)\n", v,
                  quasistatic_volume, 100 * (v / quasistatic_volume - 1));
      EXPECT_NEAR(v / quasistatic_volume, 1.0, 0.01);
    }
  }
}
