// Boundary loads and gravity against their static closed forms, reached by damped relaxation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kE = 20e9, kNu = 0.25, kRho = 2500.0;

void relax(FdemSolver& solver, double duration) {
  while (solver.time() < duration) solver.step();
}

// Mean stress components over triangles whose centroid height lies in [y0, y1].
void mean_stress(const FdemSolver& solver, double y0, double y1, double out[3]) {
  const NodeState& n = solver.nodes();
  int count = 0;
  out[0] = out[1] = out[2] = 0;
  for (int t = 0; t < solver.topology().triangle_count; ++t) {
    double cy = (n.ref_y[3 * t] + n.ref_y[3 * t + 1] + n.ref_y[3 * t + 2]) / 3;
    if (cy < y0 || cy > y1) continue;
    double s[4];
    solver.triangle_stress(t, s);
    for (int k = 0; k < 3; ++k) out[k] += s[k];
    ++count;
  }
  for (int k = 0; k < 3; ++k) out[k] /= count;
}
}  // namespace

TEST(BoundaryLoads, PressureOnTopGivesUniformStress) {
  ContinuumMesh mesh = test::rectangle(0.4, 0.4, 0.04);
  FdemTopology topology = build_fdem_topology(mesh);
  const double p = 5e6;
  for (const char* kind : {"pressure", "traction"}) {
    MechOptions o = test::elastic_options(kE, kNu, kRho);
    o.damping_critical = 0.025;  // of 2 h sqrt(rho E): about critical for the lowest mode here
    test::add_bc(o, mesh, "bottom", "fixed_y");
    test::add_bc(o, mesh, "left", "fixed_x");
    test::add_bc(o, mesh, "top", std::string(kind) + (kind[0] == 'p' ? " 5e6" : " 0 -5e6") + " ramp 1e-4");
    FdemSolver solver(PETSC_COMM_SELF, mesh, topology, o);
    relax(solver, 5e-3);
    double s[3];
    mean_stress(solver, 0.0, 0.4, s);
    const double error = std::max({std::abs(s[1] + p), std::abs(s[0]), std::abs(s[2])}) / p;
    std::printf("%s p = 5 MPa on top: mean stress (%.4e, %.4e, %.4e) Pa, error %.2e of p (tolerance 1e-3)\n", kind,
                s[0], s[1], s[2], error);
    EXPECT_LT(error, 1e-3);
  }
}

TEST(BoundaryLoads, GravityColumnIsLithostatic) {
  const double height = 1.0, g = 9.81;
  ContinuumMesh mesh = test::rectangle(0.2, height, 0.05);
  FdemTopology topology = build_fdem_topology(mesh);
  MechOptions o = test::elastic_options(kE, kNu, kRho);
  o.damping_critical = 0.025;  // of 2 h sqrt(rho E): about critical for the lowest mode here
  o.gravity_on = true;
  o.gravity[1] = -g;
  test::add_bc(o, mesh, "bottom", "fixed_y");
  test::add_bc(o, mesh, "left", "fixed_x");
  test::add_bc(o, mesh, "right", "fixed_x");
  FdemSolver solver(PETSC_COMM_SELF, mesh, topology, o);
  relax(solver, 8e-3);
  double worst = 0.0;
  for (double y : {0.25, 0.5, 0.75}) {
    double s[3];
    mean_stress(solver, y - 0.05, y + 0.05, s);
    const double expected_yy = -kRho * g * (height - y), expected_xx = expected_yy * kNu / (1 - kNu);
    const double error = std::max(std::abs(s[1] - expected_yy), std::abs(s[0] - expected_xx)) / (kRho * g * height);
    std::printf("gravity column at y = %.2f m: syy %.1f Pa (exact %.1f), sxx %.1f Pa (exact %.1f), error %.2e of rho g H\n",
                y, s[1], expected_yy, s[0], expected_xx, error);
    worst = std::max(worst, error);
  }
  std::printf("gravity column: worst error %.2e of rho g H (tolerance 0.02)\n", worst);
  EXPECT_LT(worst, 0.02);
}
