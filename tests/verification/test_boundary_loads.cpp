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

// strain_rate moves every side with v = L x; held for the pulse T, the strain is L 2T/pi everywhere (the
// constant-strain triangles reproduce an affine field exactly), and once the waves have died down the
// stress is Hooke's (plane strain): sigma = lambda tr(e) I + 2 G e, in any direction of the load. Under a
// prescribed strain the crack elements' penalty adds a series compliance of about E / p (Munjiza 2004):
// at the default p = 100 E it takes 2 % off the stress, so the test runs at p = 1e4 E (2e-4 expected).
TEST(BoundaryLoads, StrainRateGivesHomogeneousStrain) {
  ContinuumMesh mesh = test::rectangle(0.4, 0.4, 0.04);
  FdemTopology topology = build_fdem_topology(mesh);
  const double rate = 0.05, pulse = 1e-3, strain = rate * 2.0 * pulse / M_PI;  // 1/s, s, -
  const double lambda = kE * kNu / ((1 + kNu) * (1 - 2 * kNu)), shear = kE / (2 * (1 + kNu));
  for (double theta : {0.0, 30.0}) {
    const double c = std::cos(theta * M_PI / 180), s = std::sin(theta * M_PI / 180);
    const double exx = strain * c * c, eyy = strain * s * s, exy = strain * c * s;  // uniaxial strain along theta
    char text[160];
    std::snprintf(text, sizeof text, "strain_rate %.12g %.12g %.12g pulse %g", rate * c * c, rate * s * s,
                  rate * c * s, pulse);
    MechOptions o = test::elastic_options(kE, kNu, kRho);
    o.damping_critical = 0.025;
    o.penalty_normal = o.penalty_tangential = 1e4 * kE;
    for (const char* side : {"left", "right", "bottom", "top"}) test::add_bc(o, mesh, side, text);
    FdemSolver solver(PETSC_COMM_SELF, mesh, topology, o);
    relax(solver, 6e-3);
    double stress[3];
    mean_stress(solver, 0.0, 0.4, stress);
    const double expected[3] = {lambda * strain + 2 * shear * exx, lambda * strain + 2 * shear * eyy, 2 * shear * exy};
    const double scale = lambda * strain + 2 * shear * strain;
    const double error = std::max({std::abs(stress[0] - expected[0]), std::abs(stress[1] - expected[1]),
                                   std::abs(stress[2] - expected[2])}) / scale;
    std::printf("strain_rate along %g deg: mean stress (%.5e, %.5e, %.5e) Pa, Hooke (%.5e, %.5e, %.5e), error %.2e "
                "of the largest (tolerance 1e-3)\n", theta, stress[0], stress[1], stress[2], expected[0], expected[1],
                expected[2], error);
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
