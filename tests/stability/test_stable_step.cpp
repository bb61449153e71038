// The computed stable step: 0.9 x stays bounded, 1.1 x (with the override) blows up and is caught.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "hydrofrac/core/error.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
struct Plate {
  ContinuumMesh mesh = test::rectangle(0.5, 0.3, 0.03);
  FdemTopology topology = build_fdem_topology(mesh);
};

const Plate& plate() {
  static const Plate shared;
  return shared;
}

FdemSolver make_solver(double safety) {
  MechOptions o = test::elastic_options(40e9, 0.2, 2600.0);
  o.dt_safety = safety;
  o.dt_allow_unstable = safety > 1.0;
  test::add_bc(o, plate().mesh, "left", "fixed");
  FdemSolver solver(PETSC_COMM_SELF, plate().mesh, plate().topology, o);
  NodeState& n = solver.nodes_mutable();
  unsigned seed = 12345;  // rough initial velocities excite the highest modes
  for (size_t i = 0; i < n.vx.size(); ++i) {
    seed = seed * 1103515245u + 12345u;
    n.vx[i] = 1e-3 * ((seed >> 8) % 2001 - 1000.0) / 1000.0;
    seed = seed * 1103515245u + 12345u;
    n.vy[i] = 1e-3 * ((seed >> 8) % 2001 - 1000.0) / 1000.0;
  }
  return solver;
}
}  // namespace

TEST(StableStep, LanczosLimitIsBelowTheClassicalEstimates) {
  FdemSolver solver = make_solver(0.9);
  const StableStep& s = solver.stable_step();
  std::printf("stable step: Lanczos %.4e s, CST h/c_p %.4e s, penalty spring %.4e s, used %.4e s\n", s.lanczos,
              s.triangle_cfl, s.penalty_limit, s.used);
  EXPECT_NEAR(s.used / s.lanczos, 0.9, 1e-12);
  EXPECT_LE(s.lanczos, s.triangle_cfl);
}

TEST(StableStep, NinetyPercentStaysBounded) {
  FdemSolver solver = make_solver(0.9);
  double first = 0, worst = 0;
  for (int step = 0; step < 5000; ++step) {
    solver.step();
    if (!solver.energy_evaluated()) continue;
    const double total = solver.energies().kinetic + solver.energies().elastic;
    if (first == 0) first = total;
    worst = std::max(worst, total / first);
  }
  std::printf("0.9 x limit, 5000 steps: max energy / initial = %.6f (tolerance 1.01)\n", worst);
  EXPECT_LT(worst, 1.01);
}

TEST(StableStep, HundredTenPercentBlowsUpAndIsReported) {
  FdemSolver solver = make_solver(1.1);
  long failed_at = -1;
  std::string message;
  try {
    for (int step = 0; step < 5000; ++step) solver.step();
  } catch (const InstabilityError& e) {
    failed_at = solver.step_count();
    message = e.what();
  }
  std::printf("1.1 x limit: stopped at step %ld: %s\n", failed_at, message.c_str());
  ASSERT_GT(failed_at, 0) << "the unstable run was not stopped";
  EXPECT_LT(failed_at, 1000);
  EXPECT_NE(message.find("step " + std::to_string(failed_at)), std::string::npos);
  EXPECT_NE(message.find("-mech_dt_safety"), std::string::npos);
  for (size_t i = 0; i < solver.nodes().x.size(); ++i) ASSERT_TRUE(std::isfinite(solver.nodes().x[i]));
}
