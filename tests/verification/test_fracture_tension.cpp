// Uniaxial tension of a bar with the FDEM crack law: the peak stress is ft (within 10 %), the bar
// breaks in tension across its width, and the energy balance closes with the fracture term.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kE = 30e9, kFt = 5e6, kLength = 0.1, kHeight = 0.04, kSize = 0.004;

MechOptions fracture_options() {
  MechOptions o = test::elastic_options(kE, 0.25, 2500.0);
  Material& m = o.materials[0];
  m.tensile_strength = kFt;
  m.cohesion = 10e6;
  m.friction_angle = 30;
  m.residual_friction_angle = 30;
  m.fracture_energy_mode1 = 50.0;
  m.fracture_energy_mode2 = 500.0;
  o.fracturing = true;
  o.softening.prepare();
  o.damping_critical = 0.02;
  return o;
}
}  // namespace

TEST(FractureTension, PeakStressIsTensileStrength) {
  ContinuumMesh mesh = test::rectangle(kLength, kHeight, kSize);
  FdemTopology topology = build_fdem_topology(mesh);
  MechOptions o = fracture_options();
  test::add_bc(o, mesh, "left", "fixed_x");
  test::add_bc(o, mesh, "bottom", "fixed_y");
  test::add_bc(o, mesh, "right", "velocity_x 0.02 ramp 1e-4");
  ExplicitSolver solver(PETSC_COMM_SELF, mesh, topology, o);
  double short_zone, long_zone;
  solver.process_zone(mesh.mean_edge_length(), short_zone, long_zone);
  std::printf("process zone %.4f m (long crack), %.1f elements across it\n", long_zone, long_zone / mesh.mean_edge_length());
  double peak = 0.0, worst_balance = 0.0;
  while (solver.time() < 2e-3) {
    solver.step();
    double rx, ry;
    solver.boundary_reaction(0, rx, ry);
    peak = std::max(peak, -rx / kHeight);
    if (solver.energy_evaluated() && solver.energies().external_work > 1e-3)
      worst_balance = std::max(worst_balance, std::abs(solver.energies().balance_error));
    if (solver.broken_count() > 0 && -rx / kHeight < 0.05 * peak) break;
  }
  const EnergyTerms& e = solver.energies();
  std::printf("uniaxial tension: peak stress %.4e Pa, ft %.4e Pa, error %.3f (tolerance 0.10)\n", peak, kFt,
              std::abs(peak - kFt) / kFt);
  std::printf("broken: %ld elements, length %.4f m tensile, %.4f m shear, %.4f m mixed (bar height %.3f m)\n",
              solver.broken_count(), solver.broken_length(0), solver.broken_length(1), solver.broken_length(2), kHeight);
  std::printf("energy: work %.4e, elastic %.4e, kinetic %.4e, damping %.4e, fracture %.4e J/m; worst balance error %.2e "
              "(tolerance 0.02)\n", e.external_work, e.elastic, e.kinetic, e.damping_dissipation, e.fracture_dissipation,
              worst_balance);
  EXPECT_LT(std::abs(peak - kFt) / kFt, 0.10);
  EXPECT_GT(solver.broken_count(), 0);
  EXPECT_GE(solver.broken_length(0) + solver.broken_length(2), kHeight);
  EXPECT_LT(worst_balance, 0.02);
}
