// Biot poroelasticity through the staggered loop (quasi-static mechanics, fixed-stress split with
// fixed-point passes): Terzaghi's consolidation of a column under a sudden load. Plane strain, lateral
// strain held (rollers), drained at the top. The load raises the pore pressure at once to the undrained
// p0 = alpha s0 / (S K_v + alpha^2), K_v = lambda + 2 mu, which then diffuses with c = (k/mu) / (S + alpha^2/K_v):
// p = p0 sum 4/(M pi) sin(M pi z / 2H) exp(-M^2 pi^2 c t / 4H^2), M = 1, 3, 5 ..., z the depth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hydrofrac/couple/coupling.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kE = 1e9, kNu = 0.25, kBiot = 1.0, kStorage = 1e-10, kMobility = 1e-11, kLoad = 1e6, kHeight = 10.0;

double constrained_modulus() { return kE * (1 - kNu) / ((1 + kNu) * (1 - 2 * kNu)); }
double undrained_pressure() { return kBiot * kLoad / (kStorage * constrained_modulus() + kBiot * kBiot); }
double consolidation_coefficient() { return kMobility / (kStorage + kBiot * kBiot / constrained_modulus()); }

double terzaghi(double depth, double t) {
  double sum = 0.0;
  for (int m = 0; m < 400; ++m) {
    const double M = 2 * m + 1;
    sum += 4.0 / (M * M_PI) * std::sin(M * M_PI * depth / (2 * kHeight)) *
           std::exp(-M * M * M_PI * M_PI * consolidation_coefficient() * t / (4 * kHeight * kHeight));
  }
  return undrained_pressure() * sum;
}

struct Column {
  double max_error = 0.0;  // relative to p0, over the probes and times
  double undrained = 0.0;  // p at the bottom after the first step, relative to p0
  double balance = 0.0;
  int passes = 0;
};

Column consolidate(double size, double dt, const std::vector<double>& times, bool poroelastic = true,
                   double biot = kBiot, std::vector<double>* final_pressure = nullptr, const char* initial = "0") {
  ContinuumMesh mesh = test::rectangle(1.0, kHeight, size);
  FdemTopology topology = build_fdem_topology(mesh);
  MechOptions m = test::elastic_options(kE, kNu, 2000.0);
  m.penalty_normal = 1000.0 * kE;  // the intact crack elements soften the rock by 0.3 % only
  test::add_bc(m, mesh, "bottom", "fixed");
  test::add_bc(m, mesh, "left", "fixed_x");
  test::add_bc(m, mesh, "right", "fixed_x");
  test::add_bc(m, mesh, "top", "traction 0 " + std::to_string(-kLoad));
  resolve_mech_options(m, mesh);
  FlowOptions f;
  f.leakoff = Leakoff::Darcy;
  f.viscosity = 1e-3;
  f.matrix.permeability[0] = f.matrix.permeability[1] = kMobility * f.viscosity;
  f.matrix.storage = kStorage;
  FlowBoundary top;
  top.curve = "top";
  top.kind = FlowBoundary::Kind::Pressure;
  top.value = Expression::parse("0", "-flow_bc_top");
  f.boundaries = {top};
  f.initial_pressure = Expression::parse(initial, "-flow_initial_pressure");
  f.dt = dt;
  resolve_flow_options(f, mesh);
  const double t_end = times.back();
  FdemSolver mechanics(PETSC_COMM_WORLD, mesh, topology, m);
  FlowSolver flow(PETSC_COMM_WORLD, mesh, f, t_end);
  CouplingOptions c;
  c.dt = dt;
  c.poroelastic = poroelastic;
  c.biot = biot;
  c.iterations = 30;
  c.tolerance = 1e-6;
  CoupledLoop loop(mechanics, flow, mesh, topology, c);
  loop.set_end_time(t_end);
  Column r;
  size_t next = 0;
  while (loop.time() < t_end * (1 - 1e-12)) {
    loop.step();
    r.passes = std::max(r.passes, loop.last_iterations());
    r.balance = std::max(r.balance, flow.volumes().balance_error);
    if (loop.step_count() == 1) r.undrained = test::probe_pressure(mesh, flow, 0.5, 0.0) / undrained_pressure();
    if (!poroelastic || biot != kBiot) continue;  // the comparison runs below look at the end state only
    if (next < times.size() && loop.time() >= times[next] * (1 - 1e-12)) {
      for (double depth : {2.0, 5.0, 8.0, 10.0}) {
        const double p = test::probe_pressure(mesh, flow, 0.5, kHeight - depth), exact = terzaghi(depth, loop.time());
        r.max_error = std::max(r.max_error, std::abs(p - exact) / undrained_pressure());
        if (size > 0.3) std::printf("  h = %.3g m, t = %6.0f s, depth %4.1f m: p = %.5e Pa, Terzaghi %.5e Pa\n", size,
                                    loop.time(), depth, p, exact);
      }
      ++next;
    }
  }
  if (final_pressure)
    for (int v = 0; v < mesh.vertex_count(); ++v) final_pressure->push_back(flow.vertex_pressure(v));
  return r;
}
}  // namespace

TEST(Poroelastic, TerzaghiConsolidationOfAColumn) {
  const double t_scale = kHeight * kHeight / consolidation_coefficient();
  const std::vector<double> times{0.05 * t_scale, 0.2 * t_scale, 0.5 * t_scale};
  std::printf("p0 = %.5e Pa (undrained), c = %.5e m2/s, H^2/c = %.1f s\n", undrained_pressure(),
              consolidation_coefficient(), t_scale);
  const double dt = 0.01 * t_scale;
  // beuler is first order in time, P1 second in space: dt falls with h^2.
  Column coarse = consolidate(0.5, dt, times), fine = consolidate(0.25, dt / 4, times);
  std::printf("h = 0.5 m, dt = %.1f s: worst error %.3e p0, undrained jump %.5f p0 after one step, %d passes, "
              "mass balance %.1e\n", dt, coarse.max_error, coarse.undrained, coarse.passes, coarse.balance);
  std::printf("h = 0.25 m, dt = %.1f s: worst error %.3e p0, undrained jump %.5f p0, %d passes, mass balance %.1e; "
              "error ratio %.2f (order in h %.2f)\n", dt / 4, fine.max_error, fine.undrained, fine.passes, fine.balance,
              coarse.max_error / fine.max_error, std::log2(coarse.max_error / fine.max_error));
  EXPECT_LT(fine.max_error, 1e-2);
  EXPECT_NEAR(std::log2(coarse.max_error / fine.max_error), 2.0, 0.25);
  EXPECT_NEAR(fine.undrained, 1.0, 2e-2);
  EXPECT_LT(fine.passes, 30);
  EXPECT_LT(fine.balance, 1e-8);
}

// An effect that is off and the same effect at zero strength give the same answer, to round-off: with
// alpha = 0 the rock does not feel the fluid nor the fluid the rock. Then the load does not reach the
// pore pressure at all, and an initial 0.1 MPa drains out of the top alike; alpha = 1e-9 shows that the
// comparison can fail.
TEST(Poroelastic, OffMatchesZeroStrength) {
  const double t_scale = kHeight * kHeight / consolidation_coefficient();
  const std::vector<double> times{0.1 * t_scale};
  std::vector<double> off, weak;
  consolidate(0.5, 0.01 * t_scale, times, false, kBiot, &off, "1e5");
  consolidate(0.5, 0.01 * t_scale, times, true, 0.0, &weak, "1e5");
  std::vector<double> small;
  consolidate(0.5, 0.01 * t_scale, times, true, 1e-9, &small, "1e5");
  double worst = 0.0, scale = 0.0;
  for (size_t v = 0; v < off.size(); ++v) worst = std::max(worst, std::abs(weak[v] - off[v])), scale = std::max(scale, std::abs(off[v]));
  double small_difference = 0.0;
  for (size_t v = 0; v < off.size(); ++v) small_difference = std::max(small_difference, std::abs(small[v] - off[v]));
  std::printf("poroelastic off against alpha = 0: largest pressure difference %.3e Pa (off: max |p| %.3e Pa); "
              "tolerance 1e-9 of it; alpha = 1e-9 differs by %.3e Pa\n", worst, scale, small_difference);
  ASSERT_EQ(off.size(), weak.size());
  EXPECT_GT(scale, 1e4);
  EXPECT_LT(worst, 1e-9 * scale);
  EXPECT_GT(small_difference, 1e-6);
}
