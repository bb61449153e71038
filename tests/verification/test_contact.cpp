// Contact between bodies that were never neighbours (-effects_contact full): a block sliding down an
// incline, and two fragments meeting head-on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kE = 1e9, kRho = 2500.0;

std::string box(int first_point, double x0, double y0, double x1, double y1, const std::string& name) {
  auto p = [&](int k) { return std::to_string(first_point + k); };
  char text[1200];
  std::snprintf(text, sizeof text,
                "Point(%s) = {%g, %g, 0}; Point(%s) = {%g, %g, 0}; Point(%s) = {%g, %g, 0}; Point(%s) = {%g, %g, 0};\n"
                "Line(%s) = {%s, %s}; Line(%s) = {%s, %s}; Line(%s) = {%s, %s}; Line(%s) = {%s, %s};\n"
                "Curve Loop(%s) = {%s, %s, %s, %s}; Plane Surface(%s) = {%s};\n"
                "Physical Curve(\"%s_bottom\") = {%s}; Physical Curve(\"%s_sides\") = {%s, %s, %s};\n"
                "Physical Surface(\"%s\") = {%s};\n",
                p(0).c_str(), x0, y0, p(1).c_str(), x1, y0, p(2).c_str(), x1, y1, p(3).c_str(), x0, y1, p(0).c_str(),
                p(0).c_str(), p(1).c_str(), p(1).c_str(), p(1).c_str(), p(2).c_str(), p(2).c_str(), p(2).c_str(),
                p(3).c_str(), p(3).c_str(), p(3).c_str(), p(0).c_str(), p(0).c_str(), p(0).c_str(), p(1).c_str(),
                p(2).c_str(), p(3).c_str(), p(0).c_str(), p(0).c_str(), name.c_str(), p(0).c_str(), name.c_str(),
                p(1).c_str(), p(2).c_str(), p(3).c_str(), name.c_str(), p(0).c_str());
  return text;
}

MechOptions contact_options() {
  MechOptions o = test::elastic_options(kE, 0.25, kRho);
  o.contact_full = true;
  o.contact_friction_angle = 20.0;
  return o;
}

double momentum_x(const FdemSolver& s) {
  double p = 0;
  for (size_t i = 0; i < s.nodes().vx.size(); ++i) p += s.nodes().vx[i] / s.nodes().inv_mass[i];
  return p;
}
}  // namespace

// Gravity tilted by theta on a horizontal ground is an incline of angle theta.
TEST(Contact, BlockOnInclineAcceleratesAtGSinMinusMuCos) {
  const double theta = 30 * M_PI / 180, g = 9.81, mu = std::tan(20 * M_PI / 180);
  ContinuumMesh mesh = test::mesh_from_geo(box(1, 0, -0.1, 1.0, 0, "ground") + box(11, 0.1, 0, 0.3, 0.1, "block"),
                                           0.025, "incline");
  FdemTopology topology = build_fdem_topology(mesh);
  MechOptions o = contact_options();
  o.gravity_on = true;
  o.gravity[0] = g * std::sin(theta);
  o.gravity[1] = -g * std::cos(theta);
  test::add_bc(o, mesh, "ground_bottom", "fixed");
  FdemSolver solver(PETSC_COMM_SELF, mesh, topology, o);
  const int block = mesh.region_index("block", "test");
  std::vector<double> times, positions;
  while (solver.time() < 0.2) {
    solver.step();
    if (solver.step_count() % 50 || solver.time() < 0.05) continue;
    double sum = 0, mass = 0;
    for (int t = 0; t < topology.triangle_count; ++t) {
      if (mesh.triangle_region[t] != block) continue;
      for (int k = 0; k < 3; ++k) {
        const double m = 1.0 / solver.nodes().inv_mass[3 * t + k];
        sum += m * solver.nodes().x[3 * t + k];
        mass += m;
      }
    }
    times.push_back(solver.time());
    positions.push_back(sum / mass);
  }
  // Least squares x = c0 + c1 t + c2 t^2 over the window, by Cramer's rule on the normal equations.
  double s[5] = {0}, r[3] = {0};
  for (size_t i = 0; i < times.size(); ++i) {
    double power = 1;
    for (int k = 0; k < 5; ++k) s[k] += power, power *= times[i];
    r[0] += positions[i], r[1] += positions[i] * times[i], r[2] += positions[i] * times[i] * times[i];
  }
  auto det3 = [](const double a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  const double m[3][3] = {{s[0], s[1], s[2]}, {s[1], s[2], s[3]}, {s[2], s[3], s[4]}};
  const double m2[3][3] = {{s[0], s[1], r[0]}, {s[1], s[2], r[1]}, {s[2], s[3], r[2]}};
  const double acceleration = 2 * det3(m2) / det3(m);
  const double expected = g * (std::sin(theta) - mu * std::cos(theta));
  const double error = std::abs(acceleration - expected) / expected;
  std::printf("block on a 30 deg incline, mu = tan 20 deg: acceleration %.4f m/s2, g(sin - mu cos) = %.4f m/s2, "
              "error %.4f (tolerance 0.02); slid %.4f m; %d contacts at the end\n", acceleration, expected, error,
              positions.back() - positions.front(), solver.contact()->contacts);
  EXPECT_LT(error, 0.02);
}

TEST(Contact, HeadOnCollisionConservesMomentumWithoutInterpenetration) {
  const double size = 0.02;
  ContinuumMesh mesh = test::mesh_from_geo(box(1, 0, 0, 0.1, 0.1, "left") + box(11, 0.11, 0.02, 0.21, 0.08, "right"),
                                           size, "collision");
  FdemTopology topology = build_fdem_topology(mesh);
  FdemSolver solver(PETSC_COMM_SELF, mesh, topology, contact_options());
  const int left = mesh.region_index("left", "test");
  NodeState& n = solver.nodes_mutable();
  const double v0 = 2.0;
  for (int t = 0; t < topology.triangle_count; ++t)
    for (int k = 0; k < 3; ++k) n.vx[3 * t + k] = mesh.triangle_region[t] == left ? v0 : 0.0;
  const double before = momentum_x(solver);
  double deepest = 0.0;
  int contact_steps = 0;
  while (solver.time() < 0.03) {
    solver.step();
    deepest = std::max(deepest, solver.contact()->max_penetration);
    contact_steps += solver.contact()->contacts > 0;
  }
  const double after = momentum_x(solver);
  double right_momentum = 0;
  for (int t = 0; t < topology.triangle_count; ++t)
    if (mesh.triangle_region[t] != left)
      for (int k = 0; k < 3; ++k) right_momentum += n.vx[3 * t + k] / n.inv_mass[3 * t + k];
  const double c = std::sqrt(kE / kRho), estimate = 2 * kRho * c * v0 * size / (10 * kE);
  std::printf("collision: momentum %.6e -> %.6e kg m/s per m (change %.2e, tolerance 1e-2); %.0f %% of it passed to "
              "the struck body; deepest penetration %.3e m = %.2e h (penalty estimate %.1e m, tolerance 1e-3 h); "
              "%d steps in contact\n", before, after, std::abs(after - before) / before, 100 * right_momentum / before,
              deepest, deepest / size, estimate, contact_steps);
  EXPECT_LT(std::abs(after - before) / before, 1e-2);
  EXPECT_GT(right_momentum / before, 0.2);  // they did collide
  EXPECT_LT(deepest, 1e-3 * size);
}
