// Flow cases that must not give a singular matrix, a NaN or a silent wrong answer.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/flow/solver.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
// A 100 m x 40 m block, an embedded 35 m fracture from "well" (10, 20) to (45, 20), and two regions
// split at x = 50 ("near" and "far"); the outer boundary "outer".
ContinuumMesh block() {
  const std::string geo =
      "Point(1) = {0, 0, 0}; Point(2) = {50, 0, 0}; Point(3) = {100, 0, 0}; Point(4) = {100, 40, 0};\n"
      "Point(5) = {50, 40, 0}; Point(6) = {0, 40, 0};\n"
      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6}; Line(6) = {6, 1};\n"
      "Line(7) = {2, 5};\n"
      "Curve Loop(1) = {1, 7, 5, 6}; Plane Surface(1) = {1}; Curve Loop(2) = {2, 3, 4, -7}; Plane Surface(2) = {2};\n"
      "Point(7) = {10, 20, 0}; Point(8) = {45, 20, 0};\n"
      "Line(8) = {7, 8}; Curve{8} In Surface{1};\n"
      "Physical Curve(\"fracture\") = {8}; Physical Point(\"well\") = {7};\n"
      "Physical Curve(\"outer\") = {1, 2, 3, 4, 5, 6}; Physical Surface(\"near\") = {1}; Physical Surface(\"far\") = {2};\n";
  return test::mesh_from_geo(geo, 4.0, "block");
}

FlowOptions base_options(const ContinuumMesh& mesh, double aperture, double permeability, double storage) {
  FlowOptions o;
  o.leakoff = Leakoff::Darcy;
  o.viscosity = 1e-3;
  o.fluid_compressibility = 4.5e-10;
  o.matrix.permeability[0] = o.matrix.permeability[1] = permeability;
  o.matrix.storage = storage;
  o.fracture_curves = {"fracture"};
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", aperture);
  o.aperture = Expression::parse(text, "-flow_aperture");
  FlowWell well;
  well.name = "well";
  well.schedule_time = {0.0};
  well.schedule_rate = {1e-5};
  o.wells = {well};
  FlowBoundary outer;
  outer.curve = "outer";
  outer.kind = FlowBoundary::Kind::Pressure;
  outer.value = Expression::parse("0", "-flow_bc_outer");
  o.boundaries = {outer};
  o.dt = 10.0;
  (void)mesh;
  return o;
}

struct Outcome {
  double max_pressure, balance;
  bool finite;
};

Outcome run(const ContinuumMesh& mesh, FlowOptions o, int steps) {
  resolve_flow_options(o, mesh);
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, steps * o.dt);
  Outcome outcome{0.0, 0.0, true};
  while (!flow.finished()) {
    flow.step();
    outcome.balance = std::max(outcome.balance, flow.volumes().balance_error);
  }
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const double p = flow.vertex_pressure(v);
    outcome.finite = outcome.finite && std::isfinite(p);
    outcome.max_pressure = std::max(outcome.max_pressure, std::abs(p));
  }
  return outcome;
}
}  // namespace

TEST(FlowRobustness, NearZeroApertureAndZeroPermeability) {
  ContinuumMesh mesh = block();
  // A 1 nm fracture in impermeable rock: tiny conductance, storage only from the fluid compressibility.
  Outcome tight = run(mesh, base_options(mesh, 1e-9, 0.0, 1e-10), 5);
  std::printf("aperture 1e-9 m, k = 0: max |p| = %.4e Pa, finite %d, mass balance %.2e (tolerance 1e-8)\n",
              tight.max_pressure, tight.finite, tight.balance);
  EXPECT_TRUE(tight.finite);
  EXPECT_LT(tight.balance, 1e-8);
  EXPECT_GT(tight.max_pressure, 0.0);
  // A fracture that is closed (w = 0) into which fluid is pumped, with no storage anywhere: refused, not NaN.
  FlowOptions closed = base_options(mesh, 0.0, 0.0, 0.0);
  closed.fluid_compressibility = 0.0;
  EXPECT_THROW(run(mesh, closed, 1), InputError);
}

TEST(FlowRobustness, PermeabilityContrastOf1e10) {
  ContinuumMesh mesh = block();
  FlowOptions o = base_options(mesh, 1e-4, 1e-12, 1e-9);
  MatrixProperties tight = o.matrix;
  tight.permeability[0] = tight.permeability[1] = 1e-22;
  o.region_matrix = {{"far", tight}};
  Outcome contrast = run(mesh, o, 5);
  std::printf("k = 1e-12 and 1e-22 m2 in one mesh: max |p| = %.4e Pa, finite %d, mass balance %.2e (tolerance 1e-8)\n",
              contrast.max_pressure, contrast.finite, contrast.balance);
  EXPECT_TRUE(contrast.finite);
  EXPECT_LT(contrast.balance, 1e-8);
}

TEST(FlowRobustness, ConductivityContrastOf1e12) {
  // A 4 mm fracture in k = 1e-21 m2 rock on h = 4 m: the fracture edge conducts w^3 / (12 h) against the
  // matrix's k per triangle, 1.3e12 times more. The solve must converge and hold the balance.
  ContinuumMesh mesh = block();
  const double aperture = 4e-3, permeability = 1e-21, h = 4.0;
  const double contrast_ratio = aperture * aperture * aperture / (12.0 * h) / permeability;
  Outcome contrast = run(mesh, base_options(mesh, aperture, permeability, 1e-9), 5);
  std::printf("conductivity contrast %.2e: max |p| = %.4e Pa, finite %d, mass balance %.2e (tolerance 1e-8)\n",
              contrast_ratio, contrast.max_pressure, contrast.finite, contrast.balance);
  EXPECT_GT(contrast_ratio, 1e12);
  EXPECT_TRUE(contrast.finite);
  EXPECT_GT(contrast.max_pressure, 0.0);
  EXPECT_LT(contrast.balance, 1e-8);
}

TEST(FlowRobustness, UnknownsWithNoStorageAndNoConductivity) {
  // k = 0 and S = 0 in the rock: every matrix vertex has neither; the fracture carries the flow alone.
  ContinuumMesh mesh = block();
  FlowOptions o = base_options(mesh, 1e-4, 0.0, 0.0);
  o.initial_pressure = Expression::parse("1e5", "-flow_initial_pressure");
  resolve_flow_options(o, mesh);
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, 50.0);
  while (!flow.finished()) flow.step();
  double drift = 0.0;
  bool finite = true;
  int isolated = 0;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    finite = finite && std::isfinite(flow.vertex_pressure(v));
    bool on_fracture = false;
    for (int e = 0; e < flow.fractures().count(); ++e)
      on_fracture |= flow.fractures().vertex0[e] == v || flow.fractures().vertex1[e] == v;
    bool on_outer = false;
    for (int e : mesh.curve_groups[mesh.curve_group_index("outer", "test")].edges)
      on_outer |= mesh.edge_vertices[2 * e] == v || mesh.edge_vertices[2 * e + 1] == v;
    if (on_fracture || on_outer) continue;
    ++isolated;
    drift = std::max(drift, std::abs(flow.vertex_pressure(v) - 1e5));
  }
  std::printf("%d isolated vertices keep their pressure: max drift %.3e Pa (tolerance 1e-6); finite %d; mass balance "
              "%.2e\n", isolated, drift, finite, flow.volumes().balance_error);
  EXPECT_TRUE(finite);
  EXPECT_GT(isolated, 10);
  EXPECT_LT(drift, 1e-6);
  EXPECT_LT(flow.volumes().balance_error, 1e-8);
}

TEST(FlowRobustness, CarterLeakoffCannotTakeMoreThanThereIs) {
  // A 35 m fracture of 0.1 mm exposed at t = 0 in impermeable rock, with C_L so large that the Carter
  // sink over the first step (2 faces x 35 m x 2 C_L sqrt(dt)) is ten times the fluid it holds plus
  // what the well pumps in. Its aperture is prescribed (it cannot close onto its fluid), so the sink
  // takes at most what is pumped in, and the pressure stays finite instead of falling without bound.
  ContinuumMesh mesh = block();
  FlowOptions o = base_options(mesh, 1e-4, 0.0, 0.0);
  o.leakoff = Leakoff::Carter;
  o.boundaries.clear();
  const double stored = 35.0 * 1e-4, pumped = 1e-5 * o.dt;
  o.carter_coefficient = 10.0 * (stored + pumped) / (2.0 * 35.0 * 2.0 * std::sqrt(o.dt));
  resolve_flow_options(o, mesh);
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, 5 * o.dt);
  double lowest = INFINITY, balance = 0.0;
  bool finite = true;
  while (!flow.finished()) {
    flow.step();
    const FlowVolumes& v = flow.volumes();
    lowest = std::min(lowest, stored + v.fracture);
    balance = std::max(balance, v.balance_error);
    for (int e = 0; e < flow.fractures().count(); ++e)
      finite = finite && std::isfinite(flow.vertex_pressure(flow.fractures().vertex0[e]));
  }
  const FlowVolumes& v = flow.volumes();
  std::printf("Carter sink 10x the fluid available: fracture holds at least %.3e m2 (started with %.3e); leaked %.4e m2 "
              "of %.4e stored + %.4e pumped (at most the pumped); mass balance %.2e (tolerance 1e-8)\n",
              lowest, stored, v.leaked, stored, v.injected, balance);
  EXPECT_TRUE(finite);
  EXPECT_GE(lowest, -1e-9 * stored);
  EXPECT_LE(v.leaked, v.injected * (1.0 + 1e-9));
  EXPECT_LT(balance, 1e-8);
}

TEST(FlowRobustness, LeakoffNeedsThePressureToPush) {
  // The 35 m fracture, narrow (50 um) and rigid, in rock at a formation pressure of 1 MPa, pumped at
  // one end; Carter leak-off 22 x what the pump can feed. Leak-off is driven by the fracture pressure
  // over the formation's: the fracture leaks what is pumped and no more, and no sink pulls it below the
  // formation pressure (the sinks scaled to the supply alone gave 0.32 MPa of suction at the far end;
  // switching a short sink off instead of cutting it to the supply let the pressure climb 44 MPa).
  ContinuumMesh mesh = block();
  FlowOptions o = base_options(mesh, 5e-5, 0.0, 0.0);
  o.leakoff = Leakoff::Carter;
  o.boundaries.clear();
  o.carter_coefficient = 1e-5;  // the whole sink at t = 10 s is 22 x the pumped 1e-5 m2/s
  const double formation = 1e6;
  o.initial_pressure = Expression::parse("1e6", "-flow_initial_pressure");
  resolve_flow_options(o, mesh);
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, 10 * o.dt);
  double lowest = INFINITY, highest = -INFINITY, balance = 0.0;
  while (!flow.finished()) {
    flow.step();
    balance = std::max(balance, flow.volumes().balance_error);
    for (int e = 0; e < flow.fractures().count(); ++e) {
      const double over = flow.vertex_pressure(flow.fractures().vertex1[e]) - formation;
      lowest = std::min(lowest, over), highest = std::max(highest, over);
    }
  }
  const FlowVolumes& v = flow.volumes();
  std::vector<double> rate;
  flow.leakoff_rate(rate);
  int leaking = 0;
  for (double r : rate) leaking += r > 0.0;
  std::printf("Carter leak-off without the pressure to feed it: p - p_formation from %.3e (>= -1e-6 p) to %.3e Pa "
              "(the flow's drive), leaked %.4e of %.4e m2 pumped (> 0.99, <= 1); %d of %d edges leak at the end; mass "
              "balance %.2e\n", lowest, highest, v.leaked, v.injected, leaking, static_cast<int>(rate.size()), balance);
  EXPECT_GE(lowest, -1e-6 * formation);
  EXPECT_GT(v.leaked, 0.99 * v.injected);
  EXPECT_LE(v.leaked, v.injected * (1.0 + 1e-9));
  EXPECT_GT(leaking, 0);
  EXPECT_LT(balance, 1e-8);
}
