// The cavity (pump) model on a borehole in elastic rock: the pressure follows p = Kf ln(m / (rho0 V))
// with the borehole's volume V = V0 + C p, C the hole's compliance in the same FDEM model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hydrofrac/couple/cavity.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kE = 30e9, kNu = 0.25, kRadius = 0.1;

MechOptions rock(const ContinuumMesh& mesh, double damping) {
  MechOptions o = test::elastic_options(kE, kNu, 2700.0);
  test::enable_fracture(o, {1e8, 3e8, 30.0, 30.0, 1e5, 1e6});  // strong: nothing breaks here
  test::add_bc(o, mesh, "outer", "fixed");
  o.damping_critical = damping;
  resolve_mech_options(o, mesh);
  return o;
}

double hole_area(const FdemSolver& solver, const ContinuumMesh& mesh, const FdemTopology& topology) {
  const int wall = mesh.curve_group_index("wall", "test");
  double twice = 0.0;
  for (int b = 0; b < topology.boundary_edge_count(); ++b)
    if (topology.boundary_group[b] == wall) {
      const int p = topology.boundary_node0[b], q = topology.boundary_node1[b];
      twice -= solver.nodes().x[p] * solver.nodes().y[q] - solver.nodes().x[q] * solver.nodes().y[p];
    }
  return 0.5 * twice;
}
}  // namespace

TEST(Cavity, BoreholePressureFollowsMassAndCompliance) {
  ContinuumMesh mesh = test::borehole(1.0, kRadius);
  FdemTopology topology = build_fdem_topology(mesh);
  // The hole's compliance in this model: one quasi-static solve at 1 MPa on the wall.
  FdemSolver probe(PETSC_COMM_WORLD, mesh, topology, rock(mesh, -1.0));
  const double v0 = hole_area(probe, mesh, topology);
  std::vector<int> wall;
  for (int b = 0; b < topology.boundary_edge_count(); ++b)
    if (topology.boundary_group[b] == mesh.curve_group_index("wall", "test")) wall.push_back(b);
  probe.set_boundary_pressure(wall, 1e6);
  probe.solve_quasistatic();
  const double compliance = (hole_area(probe, mesh, topology) - v0) / 1e6;
  std::printf("hole area %.6e m2 (pi R^2 = %.6e); compliance %.5e m2/Pa (Lame, infinite plate: 2 pi R^2 (1+nu)/E = "
              "%.5e)\n", v0, M_PI * kRadius * kRadius, compliance, 2 * M_PI * kRadius * kRadius * (1 + kNu) / kE);
  EXPECT_GT(compliance, 0.0);

  FdemSolver solver(PETSC_COMM_WORLD, mesh, topology, rock(mesh, 0.05));
  CavityOptions c;
  c.borehole = "wall";
  c.bulk_modulus = 2.2e9;
  c.density = 1000.0;
  const double t_end = 0.02, target = 10e6;  // inject what a 10 MPa hole holds, over 20 ms
  const double mass_needed = c.density * (v0 + compliance * target) * std::exp(target / c.bulk_modulus) - c.density * v0;
  c.mass_rate = mass_needed / t_end;
  CavityModel cavity(solver, mesh, topology, c);
  while (solver.time() < t_end) {
    cavity.update(solver.dt());
    solver.step();
  }
  // The quasi-static answer for the injected mass: p = Kf ln(m / (rho0 (V0 + C p))), by fixed point.
  double p = 0.0;
  for (int k = 0; k < 100; ++k) p = c.bulk_modulus * std::log(cavity.mass() / (c.density * (v0 + compliance * p)));
  const double error = cavity.pressure() / p - 1;
  std::printf("after %.3g s: cavity pressure %.6e Pa (quasi-static answer %.6e), error %+.3e (tolerance 1e-2); "
              "volume %.6e m2; energy balance %.1e\n", solver.time(), cavity.pressure(), p, error, cavity.volume(),
              solver.energies().balance_error);
  EXPECT_LT(std::abs(error), 1e-2);
  EXPECT_EQ(cavity.wet_cracks(), 0);
}
