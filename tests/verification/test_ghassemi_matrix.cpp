// Ghassemi et al. (2008), matrix pieces: (C) diffusion into the rock from a fracture held at p_f(x),
// p = p_f(x) erfc(y / (2 sqrt(cD t))); (D) lubrication flow with the leak-off computed by the matrix solve.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hydrofrac/flow/solver.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kLength = 1000.0, kRate = 1e-4, kAperture = 1e-3, kViscosity = 1e-3, kDiffusivity = 2.2e-5;
constexpr double kPermeability = 1e-15;  // m2; the storage follows from cD
const double kStorage = kPermeability / (kViscosity * kDiffusivity);
const double kP0 = 12.0 * kViscosity * kLength * kRate / std::pow(kAperture, 3);
const double kDay = 86400.0;

double fracture_pressure(double x, double m) { return kP0 * (1 - x / kLength) * (1 - 0.5 * m * (1 + x / kLength)); }

// Half space above the fracture (y = 0), graded in y from 0.1 m to 120 m (> 6 sqrt(cD t) at six months).
ContinuumMesh half_space() {
  const std::string geo =
      "L = 1000; H = 120;\n"
      "Point(1) = {0, 0, 0}; Point(2) = {L, 0, 0}; Point(3) = {L, H, 0}; Point(4) = {0, H, 0};\n"
      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
      "Transfinite Curve{1, 3} = 41; Transfinite Curve{2} = 61 Using Progression 1.08;\n"
      "Transfinite Curve{4} = 61 Using Progression 1 / 1.08; Transfinite Surface{1};\n"
      "Physical Curve(\"fracture\") = {1}; Physical Curve(\"right\") = {2}; Physical Curve(\"top\") = {3};\n"
      "Physical Curve(\"left\") = {4}; Physical Surface(\"rock\") = {1};\n";
  return test::mesh_from_geo(geo, 100.0, "half_space");
}

}  // namespace

TEST(GhassemiMatrix, DiffusionFromAFractureHeldAtItsPressure) {
  const double m = 0.5;
  ContinuumMesh mesh = half_space();
  for (double t : {1.0 * kDay, 30.4375 * kDay, 182.625 * kDay}) {
    FlowOptions o;
    o.leakoff = Leakoff::Darcy;
    o.viscosity = kViscosity;
    o.matrix.permeability[0] = o.matrix.permeability[1] = kPermeability;
    o.matrix.storage = kStorage;
    FlowBoundary fracture;
    fracture.curve = "fracture";
    fracture.kind = FlowBoundary::Kind::Pressure;
    char text[256];
    std::snprintf(text, sizeof text, "%.17g*(1 - x/%.17g)*(1 - 0.5*%.17g*(1 + x/%.17g))", kP0, kLength, m, kLength);
    fracture.value = Expression::parse(text, "-flow_bc_fracture");
    o.boundaries = {fracture};
    o.dt = t / 400;
    resolve_flow_options(o, mesh);
    FlowSolver flow(PETSC_COMM_WORLD, mesh, o, t);
    while (!flow.finished()) flow.step();
    const double front = std::sqrt(kDiffusivity * t), p_max = fracture_pressure(0.0, m);
    double worst_pressure = 0.0, worst_flux = 0.0;
    for (double x : {250.0, 500.0, 750.0})
      for (double y : {0.5 * front, front, 2.0 * front, 4.0 * front}) {
        const double exact = fracture_pressure(x, m) * std::erfc(y / (2.0 * front));
        worst_pressure = std::max(worst_pressure, std::abs(test::probe_pressure(mesh, flow, x, y) - exact) / p_max);
      }
    std::vector<double> inflow;
    flow.vertex_inflow(inflow);
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      const double x = mesh.vertex_x[v];
      if (mesh.vertex_y[v] != 0.0 || x < 100.0 || x > 900.0) continue;
      const double leakoff = inflow[v] / (kLength / 40);  // per m of fracture
      const double exact = kPermeability / kViscosity * fracture_pressure(x, m) / std::sqrt(M_PI * kDiffusivity * t);
      worst_flux = std::max(worst_flux, std::abs(leakoff - exact) / exact);
    }
    std::printf("t = %7.2f days (sqrt(cD t) = %.2f m, first cell 0.096 m): pressure error %.3f %% of max p_f "
                "(tolerance 1 %%), leak-off flux error %.3f %% (tolerance 2 %%), mass balance %.1e\n",
                t / kDay, front, 100 * worst_pressure, 100 * worst_flux, flow.volumes().balance_error);
    EXPECT_LT(worst_pressure, 0.01);
    EXPECT_LT(worst_flux, 0.02);
    EXPECT_LT(flow.volumes().balance_error, 1e-9);
  }
}

// (D) The fracture of (A) with the leak-off computed by the matrix solve. Checked: the fracture pressure
// solves the lubrication equation with the leak-off the matrix took (1e-3 p0), and the mass balance.
TEST(GhassemiMatrix, LubricationWithDarcyLeakoff) {
  const std::string geo =
      "L = 1000; W = 150;\n"
      "Point(1) = {-W, -W, 0}; Point(2) = {L + W, -W, 0}; Point(3) = {L + W, W, 0}; Point(4) = {-W, W, 0};\n"
      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
      "Point(5) = {0, 0, 0}; Point(6) = {L, 0, 0}; Line(5) = {5, 6}; Transfinite Curve{5} = 101;\n"
      "Curve{5} In Surface{1};\n"
      "Field[1] = Distance; Field[1].CurvesList = {5}; Field[1].NumPointsPerCurve = 200;\n"
      "Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = 3; Field[2].SizeMax = 50;\n"
      "Field[2].DistMin = 10; Field[2].DistMax = 120; Background Field = 2;\n"
      "Physical Curve(\"fracture\") = {5}; Physical Point(\"injection\") = {5}; Physical Point(\"extraction\") = {6};\n"
      "Physical Curve(\"outer\") = {1, 2, 3, 4}; Physical Surface(\"rock\") = {1};\n";
  ContinuumMesh mesh = test::mesh_from_geo(geo, 50.0, "ghassemi_darcy");
  FlowOptions o;
  o.leakoff = Leakoff::Darcy;
  o.viscosity = kViscosity;
  o.matrix.permeability[0] = o.matrix.permeability[1] = 2.5e-16;  // a leak-off of m ~ 0.1 at six months
  o.matrix.storage = 2.5e-16 / (kViscosity * kDiffusivity);
  o.fracture_curves = {"fracture"};
  o.aperture = Expression::parse("1e-3", "-flow_aperture");
  FlowWell injection, extraction;
  injection.name = "injection";
  injection.schedule_time = {0.0};
  injection.schedule_rate = {kRate};
  extraction.name = "extraction";
  extraction.kind = FlowWell::Kind::Pressure;
  extraction.pressure = Expression::parse("0", "-flow_well_extraction");
  o.wells = {injection, extraction};
  const double t_end = 182.625 * kDay;
  o.dt = t_end / 200;
  resolve_flow_options(o, mesh);
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, t_end);
  double worst_balance = 0.0;
  while (!flow.finished()) {
    flow.step();
    worst_balance = std::max(worst_balance, flow.volumes().balance_error);
  }
  // March the lubrication equation from the extraction well with the leak-off per edge: q(x) = q0 - int leak.
  const FractureEdges& edges = flow.fractures();
  std::vector<double> leak, p_edge;
  flow.leakoff_rate(leak);
  std::vector<int> order(edges.count());
  for (int e = 0; e < edges.count(); ++e) order[e] = e;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return edges.mid_x[a] < edges.mid_x[b]; });
  std::vector<double> q_in(edges.count());  // flux entering each edge from the well side
  double q = kRate, total_leak = 0.0;
  for (int e : order) {
    q_in[e] = q;
    q -= leak[e] * edges.length[e];
    total_leak += leak[e] * edges.length[e];
  }
  double p = 0.0, worst = 0.0;
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int e = *it;
    const double q_mid = q_in[e] - 0.5 * leak[e] * edges.length[e];
    p += 12.0 * kViscosity * q_mid / std::pow(kAperture, 3) * edges.length[e];
    const int left = std::min(edges.vertex0[e], edges.vertex1[e], [&](int a, int b) {
      return mesh.vertex_x[a] < mesh.vertex_x[b];
    });
    worst = std::max(worst, std::abs(flow.vertex_pressure(left) - p) / kP0);
  }
  const double m_effective = total_leak / kRate;
  double versus_uniform = 0.0;
  for (int e : order) {
    const int v = edges.vertex0[e];
    versus_uniform = std::max(versus_uniform,
                              std::abs(flow.vertex_pressure(v) - fracture_pressure(mesh.vertex_x[v], m_effective)) / kP0);
  }
  int well = edges.vertex0[order.front()];
  if (mesh.vertex_x[edges.vertex1[order.front()]] < mesh.vertex_x[well]) well = edges.vertex1[order.front()];
  std::printf("Darcy leak-off after six months: m = %.4f (total leak-off / q0); p(0)/p0 = %.5f (uniform leak-off at "
              "that m: %.5f; largest difference along the fracture %.3e p0)\n", m_effective,
              flow.vertex_pressure(well) / kP0, fracture_pressure(0.0, m_effective) / kP0, versus_uniform);
  std::printf("lubrication with the matrix's leak-off: max error %.3e p0 (tolerance 1e-3); worst mass balance %.2e "
              "(tolerance 1e-9)\n", worst, worst_balance);
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(worst_balance, 1e-9);
  EXPECT_GT(m_effective, 0.01);
}
