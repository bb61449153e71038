// Flow conditions with exact answers: gravity head (matrix and fracture), a flux condition, Carter
// leak-off integrated exactly over a step, a rate well on a borehole wall, and a direct solver (MUMPS).
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hydrofrac/flow/solver.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
FlowBoundary pressure_bc(const std::string& curve, const std::string& value) {
  FlowBoundary bc;
  bc.curve = curve;
  bc.kind = FlowBoundary::Kind::Pressure;
  bc.value = Expression::parse(value, "-flow_bc_" + curve);
  return bc;
}

FlowWell rate_well(const std::string& name, double rate) {
  FlowWell well;
  well.name = name;
  well.schedule_time = {0.0};
  well.schedule_rate = {rate};
  return well;
}

struct ScopedOption {
  ScopedOption(const char* name, const char* value) : name_(name) { PetscOptionsSetValue(nullptr, name, value); }
  ~ScopedOption() { PetscOptionsClearValue(nullptr, name_); }
  const char* name_;
};
}  // namespace

TEST(FlowConditions, HydrostaticMatrixAndFracture) {
  // A 2 m x 10 m column with a vertical fracture; p = 0 on top, gravity down: p = rho g (10 - y) at rest.
  const std::string geo =
      "Point(1) = {0, 0, 0}; Point(2) = {2, 0, 0}; Point(3) = {2, 10, 0}; Point(4) = {0, 10, 0};\n"
      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
      "Point(5) = {1, 1, 0}; Point(6) = {1, 9, 0}; Line(5) = {5, 6}; Curve{5} In Surface{1};\n"
      "Physical Curve(\"bottom\") = {1}; Physical Curve(\"top\") = {3}; Physical Curve(\"sides\") = {2, 4};\n"
      "Physical Curve(\"fracture\") = {5}; Physical Surface(\"rock\") = {1};\n";
  ContinuumMesh mesh = test::mesh_from_geo(geo, 0.5, "column");
  for (bool matrix : {true, false}) {
    FlowOptions o;
    o.leakoff = matrix ? Leakoff::Darcy : Leakoff::None;
    o.matrix.permeability[0] = o.matrix.permeability[1] = 1e-13;
    o.matrix.storage = 1e-9;
    o.fluid_compressibility = 4.5e-10;
    o.fracture_curves = {"fracture"};
    o.aperture = Expression::parse("1e-4", "-flow_aperture");
    o.gravity[1] = -9.81;
    o.gravity_on = true;
    if (matrix) {
      o.boundaries = {pressure_bc("top", "0")};
    } else {  // the fracture alone, held at its top end
      FlowWell top;
      top.name = "top_end";
      top.kind = FlowWell::Kind::Pressure;
      top.pressure = Expression::parse("1000*9.81*(10 - 9)", "-flow_well_top_end");
      top.at_position = true;
      top.position[0] = 1.0, top.position[1] = 9.0;
      o.wells = {top};
    }
    o.dt = 1e9;  // far beyond the diffusion time: one step reaches rest
    resolve_flow_options(o, mesh);
    FlowSolver flow(PETSC_COMM_WORLD, mesh, o, 2e9);
    while (!flow.finished()) flow.step();
    double worst = 0.0;
    for (int v = 0; v < mesh.vertex_count(); ++v)
      if (flow.in_solve(v))
        worst = std::max(worst, std::abs(flow.vertex_pressure(v) - 1000 * 9.81 * (10 - mesh.vertex_y[v])) / 98100.0);
    std::printf("hydrostatic head in the %s: max |p - rho g (H - y)| = %.2e of rho g H (tolerance 1e-8)\n",
                matrix ? "matrix and fracture" : "fracture alone", worst);
    EXPECT_LT(worst, 1e-8);
  }
}

TEST(FlowConditions, FluxConditionGivesTheLinearProfile) {
  ContinuumMesh mesh = test::rectangle(10.0, 2.0, 0.5);
  FlowOptions o;
  o.leakoff = Leakoff::Darcy;
  o.matrix.permeability[0] = o.matrix.permeability[1] = 1e-12;
  o.matrix.storage = 0.0;  // steady at once (with S = 1e-9 one step of 1e9 s is still 1e-7 short of steady)
  FlowBoundary inflow;
  inflow.curve = "left";
  inflow.kind = FlowBoundary::Kind::Flux;
  inflow.value = Expression::parse("1e-6", "-flow_bc_left");  // m2/s per m of curve
  o.boundaries = {inflow, pressure_bc("right", "0")};
  o.dt = 1e9;
  resolve_flow_options(o, mesh);
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, 1e9);
  flow.step();
  const double gradient = 1e-6 * 1e-3 / 1e-12;  // q mu / k, Pa/m
  double worst = 0.0;
  for (int v = 0; v < mesh.vertex_count(); ++v)
    worst = std::max(worst, std::abs(flow.vertex_pressure(v) - gradient * (10.0 - mesh.vertex_x[v])) / (10 * gradient));
  const FlowVolumes& volumes = flow.volumes();
  std::printf("flux condition: max |p - q mu (L - x)/k| = %.2e of p(0) (tolerance 1e-9); injected %.6e m2 "
              "(q H dt = %.6e), outflow %.6e, mass balance %.1e\n", worst, volumes.injected, 1e-6 * 2.0 * 1e9,
              volumes.outflow, volumes.balance_error);
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(volumes.injected, 1e-6 * 2.0 * 1e9, 1e-9 * volumes.injected);
  EXPECT_LT(volumes.balance_error, 1e-9);
}

TEST(FlowConditions, CarterLeakoffIsIntegratedExactly) {
  // A 100 m fracture, all of it open from t = 0; one step of T gives the mean rate 2 C_L / sqrt(T) per face.
  const std::string geo =
      "Point(1) = {-20, -20, 0}; Point(2) = {120, -20, 0}; Point(3) = {120, 20, 0}; Point(4) = {-20, 20, 0};\n"
      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
      "Point(5) = {0, 0, 0}; Point(6) = {100, 0, 0}; Line(5) = {5, 6}; Transfinite Curve{5} = 21;\n"
      "Curve{5} In Surface{1};\n"
      "Physical Curve(\"fracture\") = {5}; Physical Point(\"injection\") = {5}; Physical Point(\"extraction\") = {6};\n"
      "Physical Surface(\"rock\") = {1};\n";
  ContinuumMesh mesh = test::mesh_from_geo(geo, 20.0, "carter");
  const double length = 100.0, q0 = 1e-4, w0 = 1e-3, mu = 1e-3, carter = 1e-6, t = 1e4;
  FlowOptions o;
  o.leakoff = Leakoff::Carter;
  o.carter_coefficient = carter;
  o.viscosity = mu;
  o.fracture_curves = {"fracture"};
  o.aperture = Expression::parse("1e-3", "-flow_aperture");
  FlowWell extraction;
  extraction.name = "extraction";
  extraction.kind = FlowWell::Kind::Pressure;
  extraction.pressure = Expression::parse("0", "-flow_well_extraction");
  o.wells = {rate_well("injection", q0), extraction};
  o.dt = t;
  resolve_flow_options(o, mesh);
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, t);
  flow.step();
  const double leaked = 2.0 * length * 2.0 * carter * std::sqrt(t);  // two faces
  const double m = 2.0 * length * (2.0 * carter / std::sqrt(t)) / q0;  // mean leak-off over q0
  const double p0 = 12.0 * mu * length * q0 / (w0 * w0 * w0);
  double worst = 0.0;
  for (int v = 0; v < mesh.vertex_count(); ++v)
    if (flow.in_solve(v)) {
      const double xi = mesh.vertex_x[v] / length;
      worst = std::max(worst, std::abs(flow.vertex_pressure(v) - p0 * (1 - xi) * (1 - 0.5 * m * (1 + xi))) / p0);
    }
  std::printf("Carter: leaked %.10e m2 (2 faces x L x 2 C_L sqrt(T) = %.10e); m = %.3f; profile error %.2e p0 "
              "(tolerance 1e-8); mass balance %.1e\n", flow.volumes().leaked, leaked, m, worst,
              flow.volumes().balance_error);
  EXPECT_NEAR(flow.volumes().leaked, leaked, 1e-12 * leaked);
  EXPECT_LT(worst, 1e-8);
  EXPECT_LT(flow.volumes().balance_error, 1e-9);
}

TEST(FlowConditions, BoreholeWellAndDirectSolver) {
  // A rate well on the wall of a 0.1 m hole in a 50 m disc, p = 0 at the rim; steady radial flow:
  // p(r) = Q mu / (2 pi k) ln(R / r). Solved with MUMPS (LU) instead of CG + AMG.
  const std::string geo =
      "R = 50; a = 0.1;\nPoint(1) = {0, 0, 0};\n"
      "Point(2) = {R, 0, 0}; Point(3) = {0, R, 0}; Point(4) = {-R, 0, 0}; Point(5) = {0, -R, 0};\n"
      "Point(6) = {a, 0, 0}; Point(7) = {0, a, 0}; Point(8) = {-a, 0, 0}; Point(9) = {0, -a, 0};\n"
      "Circle(1) = {2, 1, 3}; Circle(2) = {3, 1, 4}; Circle(3) = {4, 1, 5}; Circle(4) = {5, 1, 2};\n"
      "Circle(5) = {6, 1, 7}; Circle(6) = {7, 1, 8}; Circle(7) = {8, 1, 9}; Circle(8) = {9, 1, 6};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7, 8}; Plane Surface(1) = {1, 2};\n"
      "Field[1] = Distance; Field[1].CurvesList = {5, 6, 7, 8}; Field[1].NumPointsPerCurve = 50;\n"
      "Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = 0.02; Field[2].SizeMax = 4;\n"
      "Field[2].DistMin = 0; Field[2].DistMax = 40; Background Field = 2;\n"
      "Physical Curve(\"borehole\") = {5, 6, 7, 8}; Physical Curve(\"rim\") = {1, 2, 3, 4};\n"
      "Physical Surface(\"rock\") = {1};\n";
  ContinuumMesh mesh = test::mesh_from_geo(geo, 4.0, "borehole");
  const double rate = 1e-5, k = 1e-13, mu = 1e-3;
  FlowOptions o;
  o.leakoff = Leakoff::Darcy;
  o.viscosity = mu;
  o.matrix.permeability[0] = o.matrix.permeability[1] = k;
  o.matrix.storage = 1e-10;
  o.wells = {rate_well("borehole", rate)};
  o.boundaries = {pressure_bc("rim", "0")};
  o.dt = 1e9;
  resolve_flow_options(o, mesh);
  ScopedOption pc("-flow_pc_type", "lu"), solver("-flow_pc_factor_mat_solver_type", "mumps"), ksp("-flow_ksp_type", "preonly");
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, 1e9);
  flow.step();
  double worst = 0.0;
  for (double r : {0.5, 2.0, 10.0, 30.0}) {
    double mean = 0.0;
    int count = 0;
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      const double radius = std::hypot(mesh.vertex_x[v], mesh.vertex_y[v]);
      if (std::abs(radius - r) > 0.05 * r) continue;
      const double exact = rate * mu / (2 * M_PI * k) * std::log(50.0 / radius);
      worst = std::max(worst, std::abs(flow.vertex_pressure(v) - exact) / (rate * mu / (2 * M_PI * k) * std::log(500.0)));
      mean += flow.vertex_pressure(v), ++count;
    }
    std::printf("borehole, r = %4.1f m: mean p = %.5e Pa over %d vertices (closed form %.5e)\n", r, mean / count, count,
                rate * mu / (2 * M_PI * k) * std::log(50.0 / r));
  }
  std::printf("borehole well, MUMPS: max error %.2e of the wall pressure (tolerance 1e-2); injected %.6e m2 "
              "(Q dt = %.6e); mass balance %.1e\n", worst, flow.volumes().injected, rate * 1e9,
              flow.volumes().balance_error);
  EXPECT_LT(worst, 1e-2);
  EXPECT_NEAR(flow.volumes().injected, rate * 1e9, 1e-12 * rate * 1e9);
  EXPECT_LT(flow.volumes().balance_error, 1e-9);
}
