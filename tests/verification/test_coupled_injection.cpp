// The staggered loop on a pre-existing crack fed at its centre with a near-incompressible fluid
// (water, K = 2 GPa) and a low viscosity, so that the pressure is uniform: p(t) follows from the
// injected volume and the crack's compliance, Q t = C p (+ the small fluid compression). The naive
// split (no stabilisation) oscillates with a growing amplitude; the fixed-stress-style one does not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/couple/coupling.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kE = 25.008e9, kNu = 0.2504, kRate = 1e-5, kResidual = 1e-5, kFluidCompressibility = 5e-10;

ContinuumMesh crack_mesh() {
  const std::string geo =
      "W = 20; a = 1;\n"
      "Point(1) = {-W, -W, 0}; Point(2) = {W, -W, 0}; Point(3) = {W, W, 0}; Point(4) = {-W, W, 0};\n"
      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
      "Point(5) = {-a, 0, 0}; Point(6) = {0, 0, 0}; Point(7) = {a, 0, 0}; Line(5) = {5, 6}; Line(6) = {6, 7};\n"
      "Curve{5, 6} In Surface{1}; Point{6} In Surface{1}; Transfinite Curve{5, 6} = 11;\n"
      "Field[1] = Distance; Field[1].CurvesList = {5, 6}; Field[1].NumPointsPerCurve = 200;\n"
      "Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = 0.1; Field[2].SizeMax = 2;\n"
      "Field[2].DistMin = 1; Field[2].DistMax = 12; Background Field = 2;\n"
      "Mesh.CharacteristicLengthExtendFromBoundary = 0;\n"
      "Physical Curve(\"crack\") = {5, 6}; Physical Point(\"well\") = {6}; Physical Curve(\"outer\") = {1, 2, 3, 4};\n"
      "Physical Surface(\"rock\") = {1};\n";
  return test::mesh_from_geo(geo, 2.0, "coupled_crack");
}

MechOptions mechanics_options(const ContinuumMesh& mesh) {
  MechOptions o = test::elastic_options(kE, kNu, 2700.0);
  test::enable_fracture(o, {1e8, 3e8, 30.0, 30.0, 1e5, 1e6});  // the crack is a joint; nothing else opens
  o.residual_aperture = kResidual;
  test::add_bc(o, mesh, "outer", "fixed");
  resolve_mech_options(o, mesh);
  return o;
}

FlowOptions flow_options(const ContinuumMesh& mesh, double dt, double viscosity) {
  FlowOptions o;
  o.viscosity = viscosity;
  o.fluid_compressibility = kFluidCompressibility;
  o.fracture_curves = {"crack"};
  o.aperture = Expression::parse("1e-5", "-flow_aperture");  // until the mechanics supplies it
  FlowWell well;
  well.name = "well";
  well.schedule_time = {0.0};
  well.schedule_rate = {kRate};
  o.wells = {well};
  o.dt = dt;
  resolve_flow_options(o, mesh);
  return o;
}

// Crack volume per unit pressure of the same FDEM model, by one quasi-static solve: m2/Pa.
double crack_compliance(const ContinuumMesh& mesh, const FdemTopology& topology) {
  FdemSolver solver(PETSC_COMM_WORLD, mesh, topology, mechanics_options(mesh));
  const std::vector<int> cracks = test::preexisting_cracks(topology);
  solver.set_crack_pressure(cracks, std::vector<double>(2 * cracks.size(), 1e6));
  solver.solve_quasistatic();
  return test::crack_volume(solver, cracks) / 1e6;
}

struct Injection {
  std::vector<double> pressure;  // at the well, after each coupling step
  std::vector<double> mean;      // the length-weighted mean along the crack
  std::vector<double> times;     // at the end of each coupling step
  double balance = 0.0;
  int passes = 0;  // most fixed-point passes in a step
};

// 1e-8 Pa s: nearly uniform pressure along the crack (the viscous drop is 1e-4 of p).
Injection run(const ContinuumMesh& mesh, const FdemTopology& topology, bool stabilise, int steps, double dt,
              int iterations = 1, bool adapt = false, bool guard = false, double viscosity = 1e-8) {
  FdemSolver mechanics(PETSC_COMM_WORLD, mesh, topology, mechanics_options(mesh));
  FlowSolver flow(PETSC_COMM_WORLD, mesh, flow_options(mesh, dt, viscosity), steps * dt);
  CouplingOptions c;
  c.dt = dt;
  c.stabilise = stabilise;
  c.iterations = iterations;
  c.tolerance = 1e-10;
  c.adapt = adapt;
  c.max_volume_mismatch = guard ? 1.0 : 0.0;  // off: the tests look at the split itself
  CoupledLoop loop(mechanics, flow, mesh, topology, c);
  loop.set_end_time(steps * dt);
  int well = -1;
  for (const PointGroup& g : mesh.point_groups)
    if (g.name == "well") well = g.vertices.front();
  Injection r;
  for (int s = 0; s < steps && loop.time() < steps * dt * (1 - 1e-12); ++s) {
    loop.step();
    r.times.push_back(loop.time());
    r.passes = std::max(r.passes, loop.last_iterations());
    r.pressure.push_back(flow.vertex_pressure(well));
    std::vector<double> edge;
    flow.fracture_pressure(edge);
    double sum = 0.0, length = 0.0;
    for (int e = 0; e < flow.fractures().count(); ++e)
      sum += edge[e] * flow.fractures().length[e], length += flow.fractures().length[e];
    r.mean.push_back(sum / length);
    r.balance = std::max(r.balance, flow.volumes().balance_error);
    if (!std::isfinite(r.pressure.back()) || std::abs(r.pressure.back()) > 1e12) break;
  }
  return r;
}
}  // namespace

namespace {
double expected_pressure(double compliance, double t) {
  // Q dt = dV + V c_f dp with V = C p + 2 a w_r: Q t = C p + c_f (C p^2 / 2 + 2 a w_r p), the opening plus
  // the compression of the fluid the crack holds.
  const double a = 0.5 * kFluidCompressibility * compliance, b = compliance + kFluidCompressibility * 2.0 * kResidual;
  return (-b + std::sqrt(b * b + 4 * a * kRate * t)) / (2 * a);
}
}  // namespace

TEST(CoupledInjection, StabilisedSplitFollowsTheCompliance) {
  ContinuumMesh mesh = crack_mesh();
  FdemTopology topology = build_fdem_topology(mesh);
  const double compliance = crack_compliance(mesh, topology);
  const double t_end = 10.0;
  std::printf("crack compliance of the FDEM model: %.5e m2/Pa (Sneddon 2 pi a^2 / E' = %.5e)\n", compliance,
              2 * M_PI * (1 - kNu * kNu) / kE);
  // The split lags the mechanics' response by one step: an offset of first order in the coupling step.
  double offsets[2];
  for (int level = 0; level < 2; ++level) {
    const double dt = level == 0 ? 1.0 : 0.5;
    const int steps = static_cast<int>(std::lround(t_end / dt));
    const Injection r = run(mesh, topology, true, steps, dt);
    ASSERT_EQ(static_cast<int>(r.pressure.size()), steps);
    for (int s = 0; s < steps; s += steps / 5)
      std::printf("dt = %.1f s, t = %4.1f s: p = %.6e Pa (from the compliance %.6e), error %+.2e\n", dt, (s + 1) * dt,
                  r.pressure[s], expected_pressure(compliance, (s + 1) * dt),
                  r.pressure[s] / expected_pressure(compliance, (s + 1) * dt) - 1);
    const double final_error = r.pressure.back() / expected_pressure(compliance, t_end) - 1;
    const double slope = (r.pressure[steps - 1] - r.pressure[steps - 2]) / dt;
    const double exact_slope = (expected_pressure(compliance, t_end) - expected_pressure(compliance, t_end - dt)) / dt;
    offsets[level] = expected_pressure(compliance, t_end) - r.pressure.back();
    std::printf("dt = %.1f s: at t = %.0f s error %+.3e (tolerance 1e-2), dp/dt %.6e against %.6e (%+.1e, tolerance "
                "2e-3), offset %.4e Pa; worst mass balance %.2e (tolerance 1e-9)\n", dt, t_end, final_error, slope,
                exact_slope, slope / exact_slope - 1, offsets[level], r.balance);
    EXPECT_LT(std::abs(final_error), 1e-2);
    EXPECT_LT(std::abs(slope / exact_slope - 1), 2e-3);
    EXPECT_LT(r.balance, 1e-9);
  }
  const double order = std::log2(offsets[0] / offsets[1]);
  std::printf("lag offset falls with the coupling step: observed order %.2f (expected 1 +- 0.2)\n", order);
  EXPECT_NEAR(order, 1.0, 0.2);
}

TEST(CoupledInjection, FixedPointIterationsRemoveTheLag) {
  ContinuumMesh mesh = crack_mesh();
  FdemTopology topology = build_fdem_topology(mesh);
  const double compliance = crack_compliance(mesh, topology);
  const Injection r = run(mesh, topology, true, 5, 2.0, 30);
  double worst = 0.0;
  for (size_t s = 0; s < r.mean.size(); ++s) {  // the mean: the well also carries the small viscous drop
    const double expected = expected_pressure(compliance, 2.0 * (s + 1));
    worst = std::max(worst, std::abs(r.mean[s] / expected - 1));
    std::printf("iterated, t = %4.1f s: mean crack pressure %.8e Pa (from the compliance %.8e), at the well %.8e\n",
                2.0 * (s + 1), r.mean[s], expected, r.pressure[s]);
  }
  std::printf("fixed-point iterations (tolerance 1e-10, at most %d passes a step): worst pressure error %.2e at every "
              "step, the first included (tolerance 1e-4); mass balance %.1e\n", r.passes, worst, r.balance);
  EXPECT_LT(worst, 1e-4);
  EXPECT_LT(r.passes, 30);
  EXPECT_LT(r.balance, 1e-9);
}

TEST(CoupledInjection, AdaptiveCouplingStep) {
  // From a small first step (0.05 s) the step grows while the pressure changes slowly, to 10 s.
  ContinuumMesh mesh = crack_mesh();
  FdemTopology topology = build_fdem_topology(mesh);
  const double compliance = crack_compliance(mesh, topology);
  const Injection r = run(mesh, topology, true, 200, 0.05, 1, true);
  const double t = r.times.back(), error = r.mean.back() / expected_pressure(compliance, t) - 1;
  std::printf("adaptive coupling step (target 5 %% pressure change): %zu steps to t = %.4g s (fixed 0.05 s steps: 200), "
              "last step %.3g s; mean pressure error %+.3e (tolerance 1e-2); mass balance %.1e\n", r.times.size(), t,
              r.times.back() - r.times[r.times.size() - 2], error, r.balance);
  EXPECT_NEAR(t, 10.0, 1e-9);
  EXPECT_LT(r.times.size(), 200u);                                          // fewer than fixed steps
  EXPECT_GT(r.times.back() - r.times[r.times.size() - 2], 4.0 * 0.05);  // the step grew (dp/p ~ dt/t)
  EXPECT_LT(std::abs(error), 1e-2);
  EXPECT_LT(r.balance, 1e-9);
}

TEST(CoupledInjection, NaiveSplitOscillatesAndDiverges) {
  ContinuumMesh mesh = crack_mesh();
  FdemTopology topology = build_fdem_topology(mesh);
  const double compliance = crack_compliance(mesh, topology);
  // Water's viscosity here: the naive split opens the crack a hundred times too wide in its first
  // step, and at 1e-8 Pa s the fracture conductance (w^3 / 12 mu L, 3e5 m2/(Pa s)) is then 1e17 times
  // the storage, so the flow's own system is singular to rounding (eps c > S / dt) and CG breaks down
  // on it; at 1e-3 Pa s the flow system stays well posed and what diverges is the split.
  const Injection naive = run(mesh, topology, false, 10, 1.0, 1, false, false, 1e-3);
  int sign_changes = 0;
  double worst_ratio = 0.0;
  std::printf("naive split (no stabilisation), well pressure after each step:");
  for (size_t s = 0; s < naive.pressure.size(); ++s) {
    std::printf(" %.3e", naive.pressure[s]);
    if (s > 0) sign_changes += naive.pressure[s] * naive.pressure[s - 1] < 0.0;
    worst_ratio = std::max(worst_ratio, std::abs(naive.pressure[s]) / expected_pressure(compliance, (s + 1) * 1.0));
  }
  std::printf("\nnaive split: %d sign changes, |p| up to %.3g x the answer (the stabilised split: within 1e-2)\n",
              sign_changes, worst_ratio);
  EXPECT_GE(sign_changes, 1);
  EXPECT_GT(worst_ratio, 100.0);
  // With the volume guard on (the default), the run stops at the step where solid and fluid part.
  try {
    run(mesh, topology, false, 10, 1.0, 1, false, true, 1e-3);
    ADD_FAILURE() << "the volume guard let the diverging split run on";
  } catch (const InstabilityError& e) {
    std::printf("with the guard: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("coupling step"), std::string::npos);
  }
}
