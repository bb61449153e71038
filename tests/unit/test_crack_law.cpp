// One crack element point driven through mode I, mode II and mixed-mode paths (Abuaisha et al. 2015, Eqs. 7.1-7.10;
// the shear branch elastic-plastic, crack_law.hpp), and round a closed cycle of slip and compression.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hydrofrac/mech/crack_law.hpp"

using namespace hydrofrac;

namespace {
constexpr double kLength = 0.01, kPenalty = 100 * 30e9;  // pn = pt = 100 E on a 1 cm element
constexpr double kStiffness = kPenalty / kLength;           // Pa/m
constexpr double kFt = 5e6, kCohesion = 12e6, kGI = 50.0, kGII = 200.0;

struct LawSetup {
  SofteningCurve curve;
  CrackStrength strength;
  explicit LawSetup(bool plastic_shear = false) {
    curve.plastic_shear = plastic_shear;
    curve.prepare();
    strength.tensile = kFt;
    strength.cohesion = kCohesion;
    strength.tan_internal = std::tan(30 * M_PI / 180);
    strength.tan_residual = std::tan(25 * M_PI / 180);
    strength.opening_softening = softening_length(curve, kGI, kFt, 2 * kFt / kStiffness);
    strength.slip_softening = plastic_shear ? plastic_slip_softening(curve, kGII, kCohesion)
                                            : softening_length(curve, kGII, kCohesion, 2 * kCohesion / kStiffness);
  }
};

struct PathResult {
  double peak = 0.0, work = 0.0, dissipated = 0.0, final_energy = 0.0;
  bool broken = false;
  double break_opening = 0.0, break_slip = 0.0, break_plastic_slip = 0.0;  // plastic: before the breaking step
};

// Drives opening = lambda cos(angle), slip = lambda sin(angle) up to lambda_max in small steps.
PathResult drive(const LawSetup& s, double angle, double lambda_max, int steps = 200000) {
  PathResult r;
  CrackPointState state;
  double previous_sigma = 0, previous_tau = 0, previous_open = 0, previous_slip = 0;
  for (int i = 1; i <= steps; ++i) {
    const double lambda = lambda_max * i / steps, open = lambda * std::cos(angle), slip = lambda * std::sin(angle);
    const double plastic_before = state.plastic_slip;
    CohesiveResponse c = cohesive_point(s.curve, s.strength, kStiffness, kStiffness, open, slip, state);
    if (state.broken && !r.broken) r.break_plastic_slip = plastic_before;
    r.work += 0.5 * (c.sigma + previous_sigma) * (open - previous_open) + 0.5 * (c.tau + previous_tau) * (slip - previous_slip);
    r.dissipated += c.dissipated + c.friction;
    r.peak = std::max(r.peak, std::hypot(c.sigma, c.tau));
    if (state.broken && !r.broken) r.broken = true, r.break_opening = open, r.break_slip = slip;
    previous_sigma = c.sigma, previous_tau = c.tau, previous_open = open, previous_slip = slip;
  }
  r.final_energy = cohesive_energy(s.curve, s.strength, kStiffness, kStiffness, previous_open, previous_slip, state);
  return r;
}
}  // namespace

TEST(CrackLaw, SofteningCurveEndpoints) {
  SofteningCurve f;
  f.prepare();
  std::printf("f(0) = %.15f, f(1) = %.3e, integral of f = %.6f\n", f(0.0), f(1.0), f.integral);
  EXPECT_NEAR(f(0.0), 1.0, 1e-14);
  EXPECT_NEAR(f(1.0), 0.0, 1e-14);
  for (double d = 0.0; d < 1.0; d += 0.01) EXPECT_GE(f(d), f(d + 0.01));  // monotone softening
}

TEST(CrackLaw, ModeIPeakCurveAndEnergy) {
  LawSetup s;
  const double delta_p = 2 * kFt / kStiffness, delta_c = delta_p + s.strength.opening_softening;
  PathResult r = drive(s, 0.0, 1.2 * delta_c);
  // On the softening branch sigma = f(D) ft with D = (delta - delta_p)/(delta_c - delta_p).
  double worst = 0.0;
  for (double d : {0.1, 0.3, 0.5, 0.8}) {
    CrackPointState state;
    const double open = delta_p + d * s.strength.opening_softening;
    CohesiveResponse c = cohesive_point(s.curve, s.strength, kStiffness, kStiffness, open, 0.0, state);
    worst = std::max(worst, std::abs(c.sigma - s.curve(d) * kFt) / kFt);
  }
  const double energy_error = std::abs(r.dissipated - kGI) / kGI, work_error = std::abs(r.work - kGI) / kGI;
  std::printf("mode I: peak %.6e Pa (ft %.1e, error %.2e, tol 1e-2); softening curve error %.2e (tol 1e-12)\n", r.peak,
              kFt, std::abs(r.peak - kFt) / kFt, worst);
  std::printf("mode I: dissipated %.4f J/m2, work %.4f J/m2, GIc %.1f (errors %.2e, %.2e, tol 2e-2); broken at %.4e m "
              "(delta_c %.4e)\n", r.dissipated, r.work, kGI, energy_error, work_error, r.break_opening, delta_c);
  EXPECT_LT(std::abs(r.peak - kFt) / kFt, 0.01);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(energy_error, 0.02);
  EXPECT_LT(work_error, 0.02);
  EXPECT_TRUE(r.broken);
  EXPECT_NEAR(r.break_opening / delta_c, 1.0, 1e-4);
}

TEST(CrackLaw, ModeIIPeakAndEnergy) {
  for (bool plastic : {false, true}) {
    LawSetup s(plastic);
    const double slip_e = (plastic ? 1 : 2) * kCohesion / kStiffness, slip_c = slip_e + s.strength.slip_softening;
    PathResult r = drive(s, M_PI / 2, 1.2 * slip_c);
    const double energy_error = std::abs(r.dissipated - kGII) / kGII, work_error = std::abs(r.work - kGII) / kGII;
    std::printf("mode II (%s): peak %.6e Pa (c %.1e, error %.2e, tol 1e-2); dissipated %.3f, work %.3f J/m2, GIIc "
                "%.1f (errors %.2e, %.2e, tol 2e-2)\n", plastic ? "plastic" : "Y-Geo", r.peak, kCohesion,
                std::abs(r.peak - kCohesion) / kCohesion, r.dissipated, r.work, kGII, energy_error, work_error);
    EXPECT_LT(std::abs(r.peak - kCohesion) / kCohesion, 0.01);
    EXPECT_LT(energy_error, 0.02);
    EXPECT_LT(work_error, 0.02);
    EXPECT_TRUE(r.broken);
  }
}

// The ellipse of Eq. 7.7 in the opening and the slip past their peaks, each over its softening length;
// with plastic shear the slip past the elastic limit is the plastic slip.
TEST(CrackLaw, MixedModeBreaksOnTheEllipse) {
  double worst = 0.0;
  for (bool plastic : {false, true}) {
    LawSetup s(plastic);
    const double delta_p = 2 * kFt / kStiffness, slip_p = 2 * kCohesion / kStiffness;
    for (double degrees : {20.0, 45.0, 70.0}) {
      const double angle = degrees * M_PI / 180;
      PathResult r = drive(s, angle, 3 * (delta_p + s.strength.opening_softening + slip_p + s.strength.slip_softening));
      const double en = (r.break_opening - delta_p) / s.strength.opening_softening;
      const double es = (plastic ? std::abs(r.break_plastic_slip) : r.break_slip - slip_p) / s.strength.slip_softening;
      const double ellipse = std::hypot(std::max(en, 0.0), std::max(es, 0.0));
      const double balance = std::abs(r.work - r.dissipated - r.final_energy) / r.work;
      std::printf("mixed %2.0f deg (%s): broke at (%.3e, %.3e) m, ellipse value %.5f (tol 1e-3), work %.2f = "
                  "dissipated %.2f + stored %.2f J/m2 (balance %.1e, tol 2e-2)\n", degrees, plastic ? "plastic" : "Y-Geo",
                  r.break_opening, r.break_slip, ellipse, r.work, r.dissipated, r.final_energy, balance);
      ASSERT_TRUE(r.broken);
      worst = std::max(worst, std::abs(ellipse - 1.0));
      EXPECT_LT(balance, 0.02);
    }
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(CrackLaw, DamageNeverHealsAndJointHasNoTension) {
  LawSetup s;
  const double delta_p = 2 * kFt / kStiffness;
  CrackPointState state;
  const double half_way = delta_p + 0.5 * s.strength.opening_softening;
  cohesive_point(s.curve, s.strength, kStiffness, kStiffness, half_way, 0.0, state);
  const double damage = state.damage;
  CohesiveResponse unload = cohesive_point(s.curve, s.strength, kStiffness, kStiffness, 0.5 * half_way, 0.0, state);
  std::printf("damage %.4f after unloading to half the opening (was %.4f); secant stress %.4e Pa\n", state.damage,
              damage, unload.sigma);
  EXPECT_EQ(state.damage, damage);
  EXPECT_NEAR(unload.sigma, 0.5 * s.curve(damage) * kFt, 1e-6 * kFt);
  cohesive_point(s.curve, s.strength, kStiffness, kStiffness, 10 * half_way, 0.0, state);
  ASSERT_TRUE(state.broken);
  CohesiveResponse open = cohesive_point(s.curve, s.strength, kStiffness, kStiffness, delta_p, 0.0, state);
  CohesiveResponse closed = cohesive_point(s.curve, s.strength, kStiffness, kStiffness, -1e-6, 0.0, state);
  std::printf("joint: tension %.3e Pa at opening, compression %.4e Pa at -1 um\n", open.sigma, closed.sigma);
  EXPECT_EQ(open.sigma, 0.0);
  EXPECT_NEAR(closed.sigma, -kStiffness * 1e-6, 1e-9 * kStiffness);
}

TEST(CrackLaw, JointSlidesAtCoulombLimit) {
  LawSetup s;
  CrackPointState state;
  state.broken = true;
  const double closure = -1e-6, normal = kStiffness * 1e-6;  // compressive stress, Pa
  double tau_max = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    CohesiveResponse c = cohesive_point(s.curve, s.strength, kStiffness, kStiffness, closure, 1e-5 * i / 1000, state);
    tau_max = std::max(tau_max, c.tau);
  }
  const double expected = normal * s.strength.tan_residual;
  std::printf("joint under %.3e Pa: sliding shear %.5e Pa, sigma_n tan(phi_r) = %.5e Pa (error %.2e, tol 2e-2)\n", normal,
              tau_max, expected, std::abs(tau_max - expected) / expected);
  EXPECT_LT(std::abs(tau_max - expected) / expected, 0.02);
}

// A closed cycle inside the elastic limits: slip out under light compression, compress, slip back under
// heavy compression, release. With plastic shear the work done on the point is zero (nothing dissipated,
// nothing stored at the end). Y-Geo's pre-peak curve tau = fs (2y - y^2), y = s kt / (2 fs), with fs
// following the compression, is not the derivative of an energy: it hands back
// kt^2 s1^3 / 12 (1/fs_light - 1/fs_heavy) per cycle, energy from nothing, and the test holds it to that.
double cycle_work(bool plastic, double light, double heavy, double slip_out, int cycles, double& dissipated,
                  double& damage) {
  LawSetup s(plastic);
  CrackPointState state;
  double work = 0.0, sigma_prev = 0.0, tau_prev = 0.0, open_prev = 0.0, slip_prev = 0.0;
  dissipated = 0.0;
  auto go = [&](double open_to, double slip_to) {
    const int steps = 2000;
    const double open_from = open_prev, slip_from = slip_prev;
    for (int i = 1; i <= steps; ++i) {
      const double open = open_from + (open_to - open_from) * i / steps, slip = slip_from + (slip_to - slip_from) * i / steps;
      CohesiveResponse c = cohesive_point(s.curve, s.strength, kStiffness, kStiffness, open, slip, state);
      work += 0.5 * (c.sigma + sigma_prev) * (open - open_prev) + 0.5 * (c.tau + tau_prev) * (slip - slip_prev);
      dissipated += c.dissipated + c.friction;
      sigma_prev = c.sigma, tau_prev = c.tau, open_prev = open, slip_prev = slip;
    }
  };
  go(-light / kStiffness, 0.0);
  const double start = work;
  for (int k = 0; k < cycles; ++k) {
    go(-light / kStiffness, slip_out);
    go(-heavy / kStiffness, slip_out);
    go(-heavy / kStiffness, 0.0);
    go(-light / kStiffness, 0.0);
  }
  damage = state.damage;
  return (work - start) / cycles;
}

TEST(CrackLaw, NoEnergyFromASlipCompressionCycle) {
  const double light = 1e6, heavy = 50e6, tan_phi = std::tan(30 * M_PI / 180);  // Pa of compression
  const double fs_light = kCohesion + light * tan_phi, fs_heavy = kCohesion + heavy * tan_phi;
  const double slip_out = 0.5 * kCohesion / kStiffness;  // within the elastic limit of either branch
  const double scale = 0.5 * kStiffness * slip_out * slip_out;
  const double ygeo_returns = kStiffness * kStiffness * std::pow(slip_out, 3) / 12 * (1 / fs_light - 1 / fs_heavy);
  double dissipated = 0.0, damage = 0.0;
  const double plastic = cycle_work(true, light, heavy, slip_out, 20, dissipated, damage);
  std::printf("slip-compression cycle, plastic shear: work on the point %.3e J/m2 a cycle (%.1e of the stored %.3e; "
              "tol 1e-9), dissipated %.1e, damage %.1e\n", plastic, std::abs(plastic) / scale, scale, dissipated, damage);
  EXPECT_LT(std::abs(plastic) / scale, 1e-9);
  EXPECT_EQ(dissipated, 0.0);
  EXPECT_EQ(damage, 0.0);
  const double ygeo = cycle_work(false, light, heavy, slip_out, 20, dissipated, damage);
  std::printf("slip-compression cycle, Y-Geo: work on the point %.4e J/m2 a cycle (%.1e of the stored), closed form "
              "-%.4e (error %.1e, tol 1e-3), dissipated %.1e\n", ygeo, std::abs(ygeo) / scale, ygeo_returns,
              std::abs(-ygeo / ygeo_returns - 1), dissipated);
  EXPECT_LT(std::abs(-ygeo / ygeo_returns - 1), 1e-3);
  EXPECT_EQ(dissipated, 0.0);
}
