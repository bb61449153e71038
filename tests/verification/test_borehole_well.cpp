// A borehole well: a rate well on the wall of a hole full of fluid, one pressure, joined to every
// fracture that meets the wall. With every fracture shut, the pumped volume goes into the hole alone:
//  - rigid (flow only): Q t = V c_f p, V the hole the mesh walls in;
//  - in elastic rock (coupled): the wall takes the pressure and the hole grows by C p, C its compliance
//    in the same FDEM model, so Q t = C p + c_f (V0 p + C p^2 / 2) (the quasi-static answer, as the
//    cavity model's test has it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hydrofrac/mech/walls.hpp"
#include "hydrofrac/couple/coupling.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kE = 30e9, kNu = 0.25, kRadius = 0.1, kCompressibility = 4.5e-10;

FlowOptions borehole_flow(const ContinuumMesh& mesh, double rate, double dt) {
  FlowOptions o;
  o.viscosity = 1e-3;
  o.fluid_compressibility = kCompressibility;
  o.fracture_curves = {"all"};  // every interior edge; all shut here
  o.aperture = Expression::parse("0", "-flow_aperture");
  FlowWell well;
  well.name = "wall";
  well.schedule_time = {0.0};
  well.schedule_rate = {rate};
  well.shared = well.borehole = true;
  o.wells = {well};
  o.dt = dt;
  resolve_flow_options(o, mesh);
  return o;
}

MechOptions strong_rock(const ContinuumMesh& mesh) {
  MechOptions o = test::elastic_options(kE, kNu, 2700.0);
  test::enable_fracture(o, {1e8, 3e8, 30.0, 30.0, 1e5, 1e6});  // nothing breaks here
  test::add_bc(o, mesh, "outer", "fixed");
  o.damping_critical = 0.05;
  resolve_mech_options(o, mesh);
  return o;
}
}  // namespace

TEST(BoreholeWell, RigidHoleStoresByCompression) {
  const ContinuumMesh mesh = test::borehole(1.0, kRadius);
  constexpr double kRate = 1e-6, kEnd = 1.0;  // m2/s, s
  FlowOptions o = borehole_flow(mesh, kRate, 0.05);
  const double area = o.wells[0].hole_area;
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, kEnd);
  while (!flow.finished()) flow.step();
  const double expected = kRate * kEnd / (area * kCompressibility);
  const double error = std::abs(flow.injection_pressure() / expected - 1.0);
  std::printf("hole %.6e m2 (pi R^2 = %.6e); after %g s: %.6e Pa against Q t / (V c_f) = %.6e, error %.2e; "
              "mass balance %.1e\n", area, M_PI * kRadius * kRadius, flow.time(), flow.injection_pressure(), expected,
              error, flow.volumes().balance_error);
  EXPECT_LT(std::abs(area / (M_PI * kRadius * kRadius) - 1.0), 0.02);  // the polygon inside the circle
  EXPECT_LT(error, 1e-9);
  EXPECT_LT(flow.volumes().balance_error, 1e-9);
}

TEST(BoreholeWell, ElasticHoleTakesThePressure) {
  const ContinuumMesh mesh = test::borehole(1.0, kRadius);
  const FdemTopology topology = build_fdem_topology(mesh);
  const std::vector<int> wall = wall_edges(topology, mesh.curve_group_index("wall", "test"));
  // The hole's compliance in this model: one quasi-static solve at 1 MPa on the wall.
  FdemSolver probe(PETSC_COMM_WORLD, mesh, topology, strong_rock(mesh));
  const double v0 = hole_volume(probe.nodes(), topology, wall);
  probe.set_boundary_pressure(wall, 1e6);
  probe.solve_quasistatic();
  const double compliance = (hole_volume(probe.nodes(), topology, wall) - v0) / 1e6;

  constexpr double kEnd = 0.02, kTarget = 10e6;  // s; pump what a 10 MPa hole holds, over 20 ms
  const double rate = (compliance * kTarget + kCompressibility * (v0 * kTarget + 0.5 * compliance * kTarget * kTarget)) /
                      kEnd;
  FdemSolver mechanics(PETSC_COMM_WORLD, mesh, topology, strong_rock(mesh));
  FlowSolver flow(PETSC_COMM_WORLD, mesh, borehole_flow(mesh, rate, 2e-4), kEnd);
  CouplingOptions c;
  c.dt = 2e-4;
  c.mode = CouplingMode::Dynamic;
  CoupledLoop loop(mechanics, flow, mesh, topology, c);
  loop.set_end_time(kEnd);
  while (loop.time() < kEnd * (1 - 1e-12)) loop.step();
  const double error = flow.injection_pressure() / kTarget - 1.0;
  const double volume = hole_volume(mechanics.nodes(), topology, wall);
  const double grown = (volume - v0) / (compliance * flow.injection_pressure()) - 1.0;
  std::printf("hole compliance %.5e m2/Pa (Lame: %.5e), C / (V c_f) = %.3f; after %.3g s: %.6e Pa against %.6e, "
              "error %+.3e (tolerance 1e-2); the hole grew %+.2e off C p; mass balance %.1e, energy balance %.1e\n",
              compliance, 2 * M_PI * kRadius * kRadius * (1 + kNu) / kE, compliance / (v0 * kCompressibility),
              flow.time(), flow.injection_pressure(), kTarget, error, grown, flow.volumes().balance_error,
              mechanics.energies().balance_error);
  EXPECT_LT(std::abs(error), 1e-2);
  // The wall carries the pressure: the hole grew by C p, less what the dynamic mechanics lags the ramp
  // (about one wave transit, 0.3 ms of the 20 ms ramp: 1.5 %). An unloaded wall would give -100 %.
  EXPECT_LT(std::abs(grown), 5e-2);
  EXPECT_LT(flow.volumes().balance_error, 1e-9);
  EXPECT_LT(std::abs(mechanics.energies().balance_error), 1e-2);
}
