// Matrix diffusion: Terzaghi, observed orders in time and space, the Theis line source, and the
// Ghassemi matrix pieces (erfc diffusion from a fracture, lubrication coupled to Darcy leak-off).
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hydrofrac/flow/solver.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
// k = 1e-12 m2, mu = 1e-3 Pa s, S = 1e-9 1/Pa: diffusivity c = k / (mu S) = 1 m2/s.
FlowOptions darcy_options(double permeability = 1e-12, double storage = 1e-9) {
  FlowOptions o;
  o.leakoff = Leakoff::Darcy;
  o.viscosity = 1e-3;
  o.matrix.permeability[0] = o.matrix.permeability[1] = permeability;
  o.matrix.storage = storage;
  return o;
}

void add_pressure_bc(FlowOptions& o, const std::string& curve, const std::string& value) {
  FlowBoundary bc;
  bc.curve = curve;
  bc.kind = FlowBoundary::Kind::Pressure;
  bc.value = Expression::parse(value, "-flow_bc_" + curve);
  o.boundaries.push_back(bc);
}

// The P1 pressure at a point (linear interpolation in the triangle that holds it).

// A structured W x H rectangle of nx x n cells (nx = n unless given), each split into two triangles.
ContinuumMesh unit_square(int n, double width = 1.0, double height = 1.0, int nx = 0) {
  const std::string geo = "W = " + std::to_string(width) + "; H = " + std::to_string(height) + "; n = " +
                          std::to_string(n) + "; nx = " + std::to_string(nx > 0 ? nx : n) + ";\n"
                          "Point(1) = {0, 0, 0}; Point(2) = {W, 0, 0}; Point(3) = {W, H, 0}; Point(4) = {0, H, 0};\n"
                          "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
                          "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
                          "Transfinite Curve{1, 3} = nx + 1; Transfinite Curve{2, 4} = n + 1; Transfinite Surface{1};\n"
                          "Physical Curve(\"bottom\") = {1}; Physical Curve(\"right\") = {2};\n"
                          "Physical Curve(\"top\") = {3}; Physical Curve(\"left\") = {4};\n"
                          "Physical Surface(\"rock\") = {1};\n";
  return test::mesh_from_geo(geo, 1.0, "square");
}

struct ScopedOption {
  ScopedOption(const char* name, const char* value) : name_(name) { PetscOptionsSetValue(nullptr, name, value); }
  ~ScopedOption() { PetscOptionsClearValue(nullptr, name_); }
  const char* name_;
};

void run_to_end(FlowSolver& flow) {
  while (!flow.finished()) flow.step();
}

// Single-mode solution cos(pi y / 2) on the strip, p = 0 at y = 1, no flow at y = 0.
double strip_mode_error(const ContinuumMesh& mesh, double dt, double t_end, const FlowSolver* reference) {
  FlowOptions o = darcy_options();
  add_pressure_bc(o, "top", "0");
  o.initial_pressure = Expression::parse("cos(pi*y/2)", "-flow_initial_pressure");
  o.dt = dt;
  resolve_flow_options(o, mesh);
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, t_end);
  run_to_end(flow);
  // The amplitude of the mode (projection with the lumped mass): the smooth error. Crank-Nicolson leaves
  // undamped stiff components of size O(h^2) from interpolating the initial mode, which a max norm would mix in.
  double amplitude = 0.0, reference_amplitude = 0.0, norm = 0.0;
  std::vector<double> mass(mesh.vertex_count(), 0.0);
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const int* v = &mesh.triangle_vertices[3 * t];
    const double area = 0.5 * std::abs((mesh.vertex_x[v[1]] - mesh.vertex_x[v[0]]) * (mesh.vertex_y[v[2]] - mesh.vertex_y[v[0]]) -
                                       (mesh.vertex_x[v[2]] - mesh.vertex_x[v[0]]) * (mesh.vertex_y[v[1]] - mesh.vertex_y[v[0]]));
    for (int k = 0; k < 3; ++k) mass[v[k]] += area / 3.0;
  }
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const double mode = std::cos(M_PI * mesh.vertex_y[v] / 2);
    amplitude += mass[v] * mode * flow.vertex_pressure(v);
    reference_amplitude += mass[v] * mode * reference->vertex_pressure(v);
    norm += mass[v] * mode * mode;
  }
  return std::abs(amplitude - reference_amplitude) / norm;
}

// Terzaghi's column: drained at the top (y = 1), p0 = 1 at t = 0, 1 ms steps.
FlowOptions terzaghi_options(const ContinuumMesh& mesh) {
  FlowOptions o = darcy_options();
  add_pressure_bc(o, "top", "0");
  o.initial_pressure = Expression::parse("1", "-flow_initial_pressure");
  o.dt = 1e-3;
  resolve_flow_options(o, mesh);
  return o;
}
}  // namespace

TEST(Diffusion, TerzaghiConsolidationSeries) {
  ContinuumMesh mesh = unit_square(40, 0.1, 1.0);
  FlowOptions o = terzaghi_options(mesh);
  ScopedOption ts("-flow_ts_type", "bdf");
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, 1.0);
  const struct {
    double time, base, middle;
  } series[] = {{0.1, 0.949305, 0.735651}, {0.5, 0.370777, 0.262188}, {1.0, 0.107977, 0.076351}};
  for (const auto& s : series) {
    while (flow.time() < s.time - 1e-9) flow.step();
    const double base = test::probe_pressure(mesh, flow, 0.05, 0.0), middle = test::probe_pressure(mesh, flow, 0.05, 0.5);
    const double error = std::max(std::abs(base - s.base), std::abs(middle - s.middle));
    std::printf("Terzaghi T = %.1f: p(0)/p0 = %.6f (series %.6f), p(h/2)/p0 = %.6f (series %.6f); error %.2e of p0 "
                "(tolerance 1e-2); mass balance %.1e\n", s.time, base, s.base, middle, s.middle, error,
                flow.volumes().balance_error);
    EXPECT_LT(error, 1e-2);
  }
}

// No well pumps at a given rate here, so the linear solves stop where they leave less than 1e-12 of what
// the run has moved per second unbalanced (FlowSolver::update_mass_target): the balance must still close
// to the suite's 1e-9 over a run of many steps as the diffusion slows, and the pressure stay accurate.
TEST(Diffusion, BalanceClosesWithoutWells) {
  ContinuumMesh mesh = unit_square(40, 0.1, 1.0);
  FlowOptions o = terzaghi_options(mesh);
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, 1.0);
  double worst = 0.0;
  while (!flow.finished()) {
    flow.step();
    worst = std::max(worst, flow.volumes().balance_error);
  }
  const double base = test::probe_pressure(mesh, flow, 0.05, 0.0);
  std::printf("no well, %ld steps: worst mass balance %.1e (tolerance 1e-9), %.1f CG iterations a step; "
              "p(0)/p0 at T = 1 %.6f (series 0.107977, tolerance 1e-2)\n", flow.step_count(), worst,
              double(flow.linear_iterations()) / flow.step_count(), base);
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(base, 0.107977, 1e-2);
}

TEST(Diffusion, TimeOrderOfBeulerBdf2AndCrankNicolson) {
  // Fine in y: Crank-Nicolson does not damp the stiff modes that interpolating the initial mode leaves.
  ContinuumMesh mesh = unit_square(64, 0.05, 1.0, 2);
  const double t_end = 0.2;
  // The reference is the same semi-discrete problem, integrated with BDF2 at a 64x finer step.
  FlowOptions o = darcy_options();
  add_pressure_bc(o, "top", "0");
  o.initial_pressure = Expression::parse("cos(pi*y/2)", "-flow_initial_pressure");
  o.dt = t_end / 2560;
  resolve_flow_options(o, mesh);
  ScopedOption bdf("-flow_ts_type", "bdf");
  FlowSolver reference(PETSC_COMM_WORLD, mesh, o, t_end);
  run_to_end(reference);
  const struct {
    const char* type;
    double order;
  } schemes[] = {{"beuler", 1.0}, {"bdf", 2.0}, {"cn", 2.0}};
  for (const auto& scheme : schemes) {
    ScopedOption type("-flow_ts_type", scheme.type);
    double previous = 0.0;
    for (int steps : {20, 40, 80}) {
      const double error = strip_mode_error(mesh, t_end / steps, t_end, &reference);
      if (previous > 0.0) {
        const double order = std::log2(previous / error);
        std::printf("%-6s dt = T/%d: mode amplitude error %.3e, observed order %.3f (expected %.1f +- 0.15)\n", scheme.type, steps,
                    error, order, scheme.order);
        EXPECT_NEAR(order, scheme.order, 0.15);
      } else {
        std::printf("%-6s dt = T/%d: mode amplitude error %.3e\n", scheme.type, steps, error);
      }
      previous = error;
    }
  }
}

TEST(Diffusion, SpaceOrderInL2) {
  // p = cos(pi x / 2) cos(pi y / 2) exp(-pi^2 c t / 2): no flow at x = 0 and y = 0, p = 0 at x = 1 and y = 1.
  const double t_end = 0.05;
  ScopedOption bdf("-flow_ts_type", "bdf");
  double previous = 0.0;
  for (int n : {8, 16, 32}) {
    ContinuumMesh mesh = unit_square(n);
    FlowOptions o = darcy_options();
    add_pressure_bc(o, "top", "0");
    add_pressure_bc(o, "right", "0");
    o.initial_pressure = Expression::parse("cos(pi*x/2)*cos(pi*y/2)", "-flow_initial_pressure");
    o.dt = t_end / 500;
    resolve_flow_options(o, mesh);
    FlowSolver flow(PETSC_COMM_WORLD, mesh, o, t_end);
    run_to_end(flow);
    const double decay = std::exp(-M_PI * M_PI * t_end / 2);
    double sum = 0.0;  // L2 error by the 3-point edge-midpoint rule (exact for quadratics)
    for (int t = 0; t < mesh.triangle_count(); ++t) {
      const int* v = &mesh.triangle_vertices[3 * t];
      const double x0 = mesh.vertex_x[v[0]], y0 = mesh.vertex_y[v[0]], x1 = mesh.vertex_x[v[1]], y1 = mesh.vertex_y[v[1]];
      const double x2 = mesh.vertex_x[v[2]], y2 = mesh.vertex_y[v[2]];
      const double area = 0.5 * std::abs((x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0));
      for (int k = 0; k < 3; ++k) {
        const int a = v[k], b = v[(k + 1) % 3];
        const double x = 0.5 * (mesh.vertex_x[a] + mesh.vertex_x[b]), y = 0.5 * (mesh.vertex_y[a] + mesh.vertex_y[b]);
        const double numeric = 0.5 * (flow.vertex_pressure(a) + flow.vertex_pressure(b));
        const double exact = std::cos(M_PI * x / 2) * std::cos(M_PI * y / 2) * decay;
        sum += area / 3.0 * (numeric - exact) * (numeric - exact);
      }
    }
    const double error = std::sqrt(sum);
    if (previous > 0.0) {
      const double order = std::log2(previous / error);
      std::printf("h = 1/%d: L2 error %.4e, observed order %.3f (expected 2 +- 0.15)\n", n, error, order);
      EXPECT_NEAR(order, 2.0, 0.15);
    } else {
      std::printf("h = 1/%d: L2 error %.4e\n", n, error);
    }
    previous = error;
  }
}

namespace {
double exponential_integral(double x) {  // E1(x) by its series (x < 1) or continued fraction
  if (x < 1.0) {
    double sum = -0.5772156649015329 - std::log(x), term = 1.0;
    for (int k = 1; k < 60; ++k) {
      term *= -x / k;
      sum -= term / k;
    }
    return sum;
  }
  double b = x + 1.0, c = 1e300, d = 1.0 / b, h = d;
  for (int i = 1; i < 200; ++i) {
    const double a = -static_cast<double>(i) * i;
    b += 2.0;
    d = 1.0 / (a * d + b);
    c = b + a / c;
    h *= c * d;
  }
  return h * std::exp(-x);
}
}  // namespace

TEST(Diffusion, TheisLineSource) {
  // c = 1 m2/s, Q = 1e-3 m2/s into a disc of radius R = 300 m (R^2 / (4 c t_max) = 22.5 at t = 1000 s).
  const double radius = 300.0, rate = 1e-3;
  const std::string geo =
      "R = 300;\nPoint(1) = {0, 0, 0}; Point(2) = {R, 0, 0}; Point(3) = {0, R, 0}; Point(4) = {-R, 0, 0};\n"
      "Point(5) = {0, -R, 0};\nCircle(1) = {2, 1, 3}; Circle(2) = {3, 1, 4}; Circle(3) = {4, 1, 5}; Circle(4) = {5, 1, 2};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1}; Point{1} In Surface{1};\n"
      "Field[1] = Distance; Field[1].PointsList = {1};\n"
      "Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = 0.25; Field[2].SizeMax = 15;\n"
      "Field[2].DistMin = 1; Field[2].DistMax = 200; Background Field = 2;\n"
      "Physical Point(\"well\") = {1}; Physical Curve(\"rim\") = {1, 2, 3, 4}; Physical Surface(\"rock\") = {1};\n";
  ContinuumMesh mesh = test::mesh_from_geo(geo, 20.0, "theis");
  FlowOptions o = darcy_options();
  FlowWell well;
  well.name = "well";
  well.schedule_time = {0.0};
  well.schedule_rate = {rate};
  o.wells = {well};
  o.dt = 0.01;
  resolve_flow_options(o, mesh);
  ScopedOption bdf("-flow_ts_type", "bdf");  // with the adaptive step: the point source needs small steps first
  ScopedOption adapt("-flow_ts_adapt_type", "basic");
  ScopedOption tolerance("-flow_ts_rtol", "1e-4");
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, 1000.0);
  const double k_over_mu = 1e-12 / 1e-3;
  double worst = 0.0;
  for (double t : {10.0, 100.0, 1000.0}) {
    flow.set_stop_time(t);
    while (flow.time() < t - 1e-9) flow.step();
    for (double r : {5.0, 10.0, 20.0, 50.0, 100.0}) {
      if (r * r / (4.0 * t) > 2.5) continue;  // ahead of the diffusion front the pressure is round-off
      double mean = 0.0;
      for (int k = 0; k < 8; ++k) mean += test::probe_pressure(mesh, flow, r * std::cos(k * M_PI / 4 + 0.1), r * std::sin(k * M_PI / 4 + 0.1)) / 8;
      const double exact = rate / (4.0 * M_PI * k_over_mu) * exponential_integral(r * r / (4.0 * t));
      const double error = std::abs(mean - exact) / exact;
      worst = std::max(worst, error);
      std::printf("Theis t = %6.0f s, r = %5.1f m: dp = %.5e Pa (closed form %.5e), error %.2f %% (tolerance 2 %%)\n",
                  t, r, mean, exact, 100 * error);
    }
  }
  std::printf("Theis: worst error %.2f %%; radius %.0f m; mass balance %.1e\n", 100 * worst, radius,
              flow.volumes().balance_error);
  EXPECT_LT(worst, 0.02);
  EXPECT_NEAR(exponential_integral(0.25) * rate / (4.0 * M_PI * k_over_mu), 8.3101e4, 10.0);  // VERIFICATION.md
}
