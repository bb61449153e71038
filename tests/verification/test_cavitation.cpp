// Cavitation in the flow: a 16 m fracture whose walls are driven apart (the aperture grows by 1e-4 m/s
// for 1 s, then holds) while a well at one end pumps less than the opening takes. The fluid cannot
// pull below the cavitation pressure p_c, so the rest is vapour: after 1 s it holds
// (L dw/dt - Q) x 1 s; then the pump fills it, at Q, and once it is gone the pressure rises as the
// fluid is compressed, p = p_c + Q (t - t_filled) / (c_f V). Without the limit the same fracture pulls
// hundreds of MPa of suction.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <cmath>
#include <cstdio>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/flow/solver.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kLength = 16.0, kRate = 1e-3, kOpening = 1e-4, kCompressibility = 4.5e-10, kCavitation = -1e5;

ContinuumMesh one_fracture() {
  const std::string geo =
      "Point(1) = {0, 0, 0}; Point(2) = {20, 0, 0}; Point(3) = {20, 6, 0}; Point(4) = {0, 6, 0};\n"
      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
      "Point(5) = {2, 3, 0}; Point(6) = {18, 3, 0}; Line(5) = {5, 6}; Curve{5} In Surface{1};\n"
      "Physical Curve(\"fracture\") = {5}; Physical Point(\"well\") = {5}; Physical Point(\"tip\") = {6};\n"
      "Physical Curve(\"outer\") = {1, 2, 3, 4}; Physical Surface(\"rock\") = {1};\n";
  return test::mesh_from_geo(geo, 1.0, "one_fracture");
}

struct Outcome {
  double vapour_at_1, vapour_at_2, tip_pressure_at_2, lowest_pressure, balance;
};

Outcome run(const ContinuumMesh& mesh, bool cavitation) {
  FlowOptions o;
  o.viscosity = 1e-6;  // a nearly uniform pressure along the fracture
  o.fluid_compressibility = kCompressibility;
  o.fracture_curves = {"fracture"};
  o.aperture = Expression::parse("1e-4 + 1e-4 * min(t, 1)", "-flow_aperture");
  o.cavitation_pressure = cavitation ? kCavitation : -INFINITY;
  FlowWell well;
  well.name = "well";
  well.schedule_time = {0.0};
  well.schedule_rate = {kRate};
  o.wells = {well};
  o.dt = 0.01;
  resolve_flow_options(o, mesh);
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, 2.0);
  int tip = -1;
  for (const PointGroup& g : mesh.point_groups)
    if (g.name == "tip") tip = g.vertices.front();
  Outcome r{0.0, 0.0, 0.0, INFINITY, 0.0};
  while (!flow.finished()) {
    flow.step();
    if (std::abs(flow.time() - 1.0) < 1e-9) r.vapour_at_1 = flow.volumes().vapour;
    for (int v = 0; v < mesh.vertex_count(); ++v)
      if (flow.in_solve(v)) r.lowest_pressure = std::min(r.lowest_pressure, flow.vertex_pressure(v));
    r.balance = std::max(r.balance, flow.volumes().balance_error);
  }
  r.vapour_at_2 = flow.volumes().vapour;
  r.tip_pressure_at_2 = flow.vertex_pressure(tip);
  return r;
}
}  // namespace

TEST(Cavitation, TheVoidHoldsVapourUntilTheFluidFillsIt) {
  const ContinuumMesh mesh = one_fracture();
  const Outcome held = run(mesh, true);
  const double vapour = kLength * kOpening - kRate;  // m2 after 1 s
  const double filled = 1.0 + vapour / kRate;       // s
  const double pressure = kCavitation + kRate * (2.0 - filled) / (kCompressibility * kLength * 2.0 * kOpening);
  const double vapour_error = std::abs(held.vapour_at_1 / vapour - 1.0);
  const double pressure_error = std::abs((held.tip_pressure_at_2 - kCavitation) / (pressure - kCavitation) - 1.0);
  std::printf("vapour after 1 s %.6e m2 (exact %.6e, error %.2e); after 2 s %.2e m2; tip pressure at 2 s %.6e Pa "
              "(exact %.6e, error %.2e); lowest pressure %.6e Pa (p_c %.0e); mass balance %.1e\n",
              held.vapour_at_1, vapour, vapour_error, held.vapour_at_2, held.tip_pressure_at_2, pressure,
              pressure_error, held.lowest_pressure, kCavitation, held.balance);
  EXPECT_LT(vapour_error, 1e-3);
  EXPECT_LT(std::abs(held.vapour_at_2), 1e-6 * vapour);
  EXPECT_LT(pressure_error, 2e-2);  // the filling ends within a step of 0.01 s (of 0.4 s of compression)
  EXPECT_GT(held.lowest_pressure, kCavitation - 1e-2 * std::abs(kCavitation));
  EXPECT_LT(held.balance, 1e-9);

  const Outcome free = run(mesh, false);
  std::printf("without the limit: lowest pressure %.4e Pa, no vapour (%.1e m2)\n", free.lowest_pressure,
              free.vapour_at_1);
  EXPECT_LT(free.lowest_pressure, -1e8);
  EXPECT_EQ(free.vapour_at_1, 0.0);
}
