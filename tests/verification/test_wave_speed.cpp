// P-wave speed and impact stress in a laterally confined bar (plane strain, uniaxial strain).
// Closed form (VERIFICATION.md): c_p = sqrt((lambda + 2G)/rho) = 5164.0 m/s for E = 60 GPa,
// nu = 0.25, rho = 2700 kg/m3; an imposed velocity v0 gives the stress rho c_p v0.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kE = 60e9, kNu = 0.25, kRho = 2700.0, kLength = 1.0, kHeight = 0.1, kSize = 0.01;

struct Bar {
  ContinuumMesh mesh = test::rectangle(kLength, kHeight, kSize);
  FdemTopology topology = build_fdem_topology(mesh);
};

const Bar& bar() {
  static const Bar shared;  // meshed once for all cases of this file
  return shared;
}

// Mean sigma_xx over triangles whose centroid lies within one element of x = station.
double station_stress(const FdemSolver& solver, double station) {
  const NodeState& n = solver.nodes();
  double sum = 0;
  int count = 0;
  for (int t = 0; t < solver.topology().triangle_count; ++t) {
    double cx = (n.ref_x[3 * t] + n.ref_x[3 * t + 1] + n.ref_x[3 * t + 2]) / 3.0;
    if (std::abs(cx - station) > kSize) continue;
    double s[4];
    solver.triangle_stress(t, s);
    sum += s[0];
    ++count;
  }
  return sum / count;
}

// Time of the compressive peak at a station, refined by a parabola through the three best samples.
double peak_time(const std::vector<double>& times, const std::vector<double>& stress) {
  size_t k = 1;
  for (size_t i = 1; i + 1 < stress.size(); ++i)
    if (stress[i] < stress[k]) k = i;
  double a = stress[k - 1], b = stress[k], c = stress[k + 1], dt = times[k + 1] - times[k];
  return times[k] + 0.5 * dt * (a - c) / (a - 2 * b + c);
}

double measured_wave_speed(double penalty_factor) {
  MechOptions o = test::elastic_options(kE, kNu, kRho);
  o.penalty_normal = penalty_factor * kE;
  const double pulse = 20 * kSize / std::sqrt((o.materials[0].lame_lambda() + 2 * o.materials[0].shear_modulus()) / kRho);
  test::add_bc(o, bar().mesh, "left", "velocity_x 1.0 pulse " + std::to_string(pulse));
  test::add_bc(o, bar().mesh, "top", "fixed_y");
  test::add_bc(o, bar().mesh, "bottom", "fixed_y");
  FdemSolver solver(PETSC_COMM_SELF, bar().mesh, bar().topology, o);
  const double x1 = 0.3, x2 = 0.7, t_end = (x2 + 0.1) / 5164.0 + pulse;
  std::vector<double> times, s1, s2;
  while (solver.time() < t_end) {
    solver.step();
    times.push_back(solver.time());
    s1.push_back(station_stress(solver, x1));
    s2.push_back(station_stress(solver, x2));
  }
  return (x2 - x1) / (peak_time(times, s2) - peak_time(times, s1));
}
}  // namespace

TEST(WaveSpeed, ClosedFormReference) {
  Material m;
  m.youngs_modulus = kE;
  m.poisson_ratio = kNu;
  m.density = kRho;
  std::printf("c_p = %.2f m/s (VERIFICATION.md: 5164.0)\n", m.p_wave_speed());
  EXPECT_NEAR(m.p_wave_speed(), 5164.0, 0.05);
}

// The intact crack elements add a compliance ~ L0/pn per edge (the Y-Geo penalty law sigma = pn d / h),
// so the wave slows as pn drops. Measured: 10 E -> -10.8 %, 50 E -> -3.1 %, 100 E -> -1.7 %.
// The 2 % bound therefore holds from pn = 100 E (the default) up; below it the softening is asserted
// to be monotone, not bounded.
TEST(WaveSpeed, PulseTravelsAtPWaveSpeed) {
  const double exact = 5164.0;
  std::vector<double> speeds;
  for (double factor : {10.0, 50.0, 100.0, 1000.0}) {
    double c = measured_wave_speed(factor);
    double error = std::abs(c - exact) / exact;
    speeds.push_back(c);
    std::printf("pn = %5.0f E: measured c = %.1f m/s, relative error %.4f%s\n", factor, c, error,
                factor >= 100.0 ? " (tolerance 0.02)" : " (softer than the next, asserted)");
    if (factor >= 100.0) {
      EXPECT_LT(error, 0.02) << "penalty factor " << factor;
    }
  }
  for (size_t i = 0; i + 1 < speeds.size(); ++i) EXPECT_LT(speeds[i], speeds[i + 1]);
}

TEST(WaveSpeed, ImpactStressIsRhoCV) {
  MechOptions o = test::elastic_options(kE, kNu, kRho);
  const double v0 = 0.5, c = o.materials[0].p_wave_speed();
  test::add_bc(o, bar().mesh, "left", "velocity_x " + std::to_string(v0) + " ramp 2e-5");
  test::add_bc(o, bar().mesh, "top", "fixed_y");
  test::add_bc(o, bar().mesh, "bottom", "fixed_y");
  FdemSolver solver(PETSC_COMM_SELF, bar().mesh, bar().topology, o);
  while (solver.time() < 0.8 / c) solver.step();
  double sum = 0;
  for (double x : {0.2, 0.3, 0.4}) sum += station_stress(solver, x);
  const double measured = -sum / 3, expected = kRho * c * v0;
  const double error = std::abs(measured - expected) / expected;
  std::printf("impact stress %.4e Pa, rho c v0 = %.4e Pa, relative error %.4f (tolerance 0.05)\n", measured, expected,
              error);
  EXPECT_LT(error, 0.05);
}
