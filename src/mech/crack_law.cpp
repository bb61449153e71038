#include "hydrofrac/mech/crack_law.hpp"

namespace hydrofrac {

namespace {
struct Shear {
  double strength, residual;  // fs = c + sigma_c tan(phi_i), fr = sigma_c tan(phi_r), Pa
};

Shear shear_strength(const CrackStrength& s, double compressive) {
  const double fs = s.cohesion + compressive * s.tan_internal;
  return {fs, std::min(fs, compressive * s.tan_residual)};
}

// The pre-peak branch f (2z - z^2) integrated to z (in units of f times the peak gap). Past the peak
// (z > 1, met only within a step that also damages the element) it goes on at the peak force, so the
// energy an element held before a jump past its peak is never below the energy at the peak: the cubic
// itself would fall below zero beyond z = 3 and book the damage as negative dissipation.
double pre_peak_energy(double z) { return z <= 1.0 ? z * z - z * z * z / 3.0 : 2.0 / 3.0 + (z - 1.0); }

// Stored energy of the normal and shear springs at damage D (secant unloading once D > 0).
double stored(const SofteningCurve& curve, const CrackStrength& s, double kn, double kt, double opening, double slip,
              double damage, const Shear& shear) {
  double energy = 0.0;
  const double delta_p = 2.0 * s.tensile / kn, slip_p = 2.0 * shear.strength / kt;
  if (opening < 0.0) {
    energy += 0.5 * kn * opening * opening;
  } else if (damage == 0.0) {
    energy += s.tensile * delta_p * pre_peak_energy(opening / delta_p);
  } else {
    energy += 0.5 * curve(damage) * s.tensile * opening * opening / (delta_p + damage * s.opening_softening);
  }
  const double slip_abs = std::abs(slip);
  if (damage == 0.0) {
    energy += shear.strength * slip_p * pre_peak_energy(slip_abs / slip_p);
  } else {
    const double envelope = shear.residual + curve(damage) * (shear.strength - shear.residual);
    energy += 0.5 * envelope * slip * slip / (slip_p + damage * s.slip_softening);
  }
  return energy;
}

// A broken element is a joint: penalty in compression, no tension, Coulomb friction with a
// tangential penalty and plastic slip.
CohesiveResponse joint(const CrackStrength& s, double kn, double kt, double opening, double slip,
                       CrackPointState& state) {
  CohesiveResponse r;
  r.sigma = opening < 0.0 ? kn * opening : 0.0;
  const double limit = s.residual_cohesion + std::max(0.0, -r.sigma) * s.tan_residual;
  const double trial = kt * (slip - state.plastic_slip);
  if (std::abs(trial) > limit) {
    r.tau = std::copysign(limit, trial);
    const double slipped = (slip - r.tau / kt) - state.plastic_slip;
    r.friction = limit * std::abs(slipped);
    state.plastic_slip += slipped;
  } else {
    r.tau = trial;
  }
  return r;
}
}  // namespace

CohesiveResponse cohesive_point(const SofteningCurve& curve, const CrackStrength& s, double kn, double kt,
                                double opening, double slip, CrackPointState& state) {
  if (state.broken) return joint(s, kn, kt, opening, slip, state);
  const double compressive = opening < 0.0 ? -kn * opening : 0.0;
  const Shear shear = shear_strength(s, compressive);
  const double delta_p = 2.0 * s.tensile / kn, slip_p = 2.0 * shear.strength / kt;
  const double excess_n = std::max(0.0, opening - delta_p) / s.opening_softening;
  const double excess_s = std::max(0.0, std::abs(slip) - slip_p) / s.slip_softening;
  const double trial = std::min(1.0, std::hypot(excess_n, excess_s));
  double released = 0.0;
  if (trial > state.damage) {  // damage grows: release the energy the softer spring cannot hold
    released = stored(curve, s, kn, kt, opening, slip, state.damage, shear);
    state.damage = trial;
    if (trial >= 1.0) {
      state.broken = true;
      const double tensile_share = excess_n * excess_n / (excess_n * excess_n + excess_s * excess_s);
      const double joint_shear = std::min(std::abs(slip) * kt, s.residual_cohesion + compressive * s.tan_residual);
      state.plastic_slip = slip - std::copysign(joint_shear, slip) / kt;
      CohesiveResponse r = joint(s, kn, kt, opening, slip, state);
      r.dissipated += released - cohesive_energy(curve, s, kn, kt, opening, slip, state);
      r.broke = tensile_share > 0.9 ? BreakMode::Tensile : tensile_share < 0.1 ? BreakMode::Shear : BreakMode::Mixed;
      return r;
    }
    released -= stored(curve, s, kn, kt, opening, slip, state.damage, shear);
  }
  CohesiveResponse r;
  r.dissipated = released;
  if (state.damage == 0.0) {
    const double x = opening / delta_p, y = std::abs(slip) / slip_p;
    r.sigma = opening < 0.0 ? kn * opening : s.tensile * (2.0 * x - x * x);
    r.tau = std::copysign(shear.strength * (2.0 * y - y * y), slip);
    return r;
  }
  const double f = curve(state.damage);
  const double delta_d = delta_p + state.damage * s.opening_softening;
  const double slip_d = slip_p + state.damage * s.slip_softening;
  r.sigma = opening < 0.0 ? kn * opening : f * s.tensile * std::min(1.0, opening / delta_d);
  const double envelope = shear.residual + f * (shear.strength - shear.residual);
  r.tau = envelope * std::clamp(slip / slip_d, -1.0, 1.0);
  return r;
}

double cohesive_energy(const SofteningCurve& curve, const CrackStrength& s, double kn, double kt, double opening,
                       double slip, const CrackPointState& state) {
  if (state.broken) {
    const double elastic_slip = slip - state.plastic_slip;
    return (opening < 0.0 ? 0.5 * kn * opening * opening : 0.0) + 0.5 * kt * elastic_slip * elastic_slip;
  }
  const double compressive = opening < 0.0 ? -kn * opening : 0.0;
  return stored(curve, s, kn, kt, opening, slip, state.damage, shear_strength(s, compressive));
}

}  // namespace hydrofrac
