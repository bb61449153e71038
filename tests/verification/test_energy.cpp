// Energy of the explicit scheme: undamped free vibration conserves it, damping only removes it,
// and a block under in-situ stress with no other load stays still.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kE = 30e9, kNu = 0.25, kRho = 2500.0, kLength = 1.0, kHeight = 0.2;

struct Beam {
  ContinuumMesh mesh = test::rectangle(kLength, kHeight, 0.04);
  FdemTopology topology = build_fdem_topology(mesh);
};

const Beam& beam() {
  static const Beam shared;
  return shared;
}

// Cantilever fixed on the left, started with a bending velocity field v_y = v0 (x/L)^2.
FdemSolver cantilever(double damping_critical) {
  MechOptions o = test::elastic_options(kE, kNu, kRho);
  test::add_bc(o, beam().mesh, "left", "fixed");
  o.damping_critical = damping_critical;
  FdemSolver solver(PETSC_COMM_SELF, beam().mesh, beam().topology, o);
  NodeState& n = solver.nodes_mutable();
  for (size_t i = 0; i < n.x.size(); ++i) n.vy[i] = 0.5 * std::pow(n.ref_x[i] / kLength, 2);
  return solver;
}
}  // namespace

TEST(Energy, UndampedFreeVibrationConservesEnergy) {
  FdemSolver solver = cantilever(-1.0);
  double initial = -1, worst = 0.0, peak_elastic = 0.0;
  for (int step = 0; step < 10000; ++step) {
    solver.step();
    if (!solver.energy_evaluated()) continue;
    const EnergyTerms& e = solver.energies();
    const double total = e.kinetic + e.elastic - e.external_work;
    if (initial < 0) initial = total;
    worst = std::max(worst, std::abs(total - initial) / initial);
    peak_elastic = std::max(peak_elastic, e.elastic);
  }
  std::printf("10^4 undamped steps (dt %.3e s): worst |E - E0|/E0 = %.3e (tolerance 0.01); peak elastic/E0 = %.3f\n",
              solver.dt(), worst, peak_elastic / initial);
  EXPECT_LT(worst, 0.01);
  EXPECT_GT(peak_elastic / initial, 0.3);  // the energy did go back and forth between K and U
}

TEST(Energy, DampedRunLosesEnergyMonotonically) {
  FdemSolver solver = cantilever(0.05);
  double previous = INFINITY, first = 0.0, last = 0.0;
  int increases = 0;
  double worst_balance = 0.0;
  for (int step = 0; step < 10000; ++step) {
    solver.step();
    if (!solver.energy_evaluated()) continue;
    const EnergyTerms& e = solver.energies();
    const double total = e.kinetic + e.elastic;
    if (first == 0.0) first = total;
    if (total > previous * (1 + 1e-12)) ++increases;
    previous = last = total;
    worst_balance = std::max(worst_balance, std::abs(e.balance_error));
  }
  std::printf("damped run: worst |energy balance error| %.3e (tolerance 1e-3)\n", worst_balance);
  EXPECT_LT(worst_balance, 1e-3);
  std::printf("damped run: energy %.4e -> %.4e J/m, %d increases between samples (tolerance 0)\n", first, last,
              increases);
  EXPECT_EQ(increases, 0);
  EXPECT_LT(last, 0.5 * first);
}

TEST(Energy, InSituStressedBlockStaysInEquilibrium) {
  const Beam& b = beam();
  MechOptions o = test::elastic_options(kE, kNu, kRho);
  o.insitu_on = true;
  o.insitu_stress[0] = -20e6, o.insitu_stress[1] = -8e6, o.insitu_stress[2] = 3e6;
  test::add_bc(o, b.mesh, "bottom", "fixed_y");
  FdemSolver solver(PETSC_COMM_SELF, b.mesh, b.topology, o);
  double vmax = 0.0;
  for (int step = 0; step < 1000; ++step) {
    solver.step();
    for (size_t i = 0; i < solver.nodes().vx.size(); ++i)
      vmax = std::max(vmax, std::hypot(solver.nodes().vx[i], solver.nodes().vy[i]));
  }
  const double release_velocity = 20e6 / (kRho * solver.options().materials[0].p_wave_speed());
  // The floor is round-off in F = dx/dX from absolute coordinates (~ eps E): a stress-free block
  // shows the same 3e-9 m/s. An unbalanced in-situ stress would give ~ release_velocity.
  std::printf("in-situ block, 1000 steps: max velocity %.3e m/s; releasing the stress would give %.3e m/s "
              "(tolerance 1e-8 m/s)\n", vmax, release_velocity);
  EXPECT_LT(vmax, 1e-8);
}
