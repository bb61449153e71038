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

// Y-Geo: stored energy of the normal and shear springs at damage D (secant unloading once D > 0).
double stored_ygeo(const SofteningCurve& curve, const CrackStrength& s, double kn, double kt, double opening,
                   double slip, double damage, const Shear& shear) {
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

// Stored energy of the normal spring at damage D (secant unloading once D > 0).
double normal_stored(const SofteningCurve& curve, const CrackStrength& s, double kn, double opening, double damage) {
  const double delta_p = 2.0 * s.tensile / kn;
  if (opening < 0.0) return 0.5 * kn * opening * opening;
  if (damage == 0.0) return s.tensile * delta_p * pre_peak_energy(opening / delta_p);
  return 0.5 * curve(damage) * s.tensile * opening * opening / (delta_p + damage * s.opening_softening);
}

// With the shear spring kt (s - s_pl), which holds no normal stress: the compression enters only the
// yield limit.
double stored_plastic(const SofteningCurve& curve, const CrackStrength& s, double kn, double kt, double opening,
                      double slip, double damage, double plastic_slip) {
  const double elastic_slip = slip - plastic_slip;
  return normal_stored(curve, s, kn, opening, damage) + 0.5 * kt * elastic_slip * elastic_slip;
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

double joint_energy(double kn, double kt, double opening, double slip, const CrackPointState& state) {
  const double elastic_slip = slip - state.plastic_slip;
  return (opening < 0.0 ? 0.5 * kn * opening * opening : 0.0) + 0.5 * kt * elastic_slip * elastic_slip;
}

// Y-Geo (Abuaisha et al. 2015, Eqs. 7.1-7.10): Munjiza's pre-peak curves in opening and in slip.
CohesiveResponse ygeo_point(const SofteningCurve& curve, const CrackStrength& s, double kn, double kt, double opening,
                            double slip, CrackPointState& state) {
  const double compressive = opening < 0.0 ? -kn * opening : 0.0;
  const Shear shear = shear_strength(s, compressive);
  const double delta_p = 2.0 * s.tensile / kn, slip_p = 2.0 * shear.strength / kt;
  const double excess_n = std::max(0.0, opening - delta_p) / s.opening_softening;
  const double excess_s = std::max(0.0, std::abs(slip) - slip_p) / s.slip_softening;
  const double trial = std::min(1.0, std::hypot(excess_n, excess_s));
  double released = 0.0;
  if (trial > state.damage) {  // damage grows: release the energy the softer spring cannot hold
    released = stored_ygeo(curve, s, kn, kt, opening, slip, state.damage, shear);
    state.damage = trial;
    if (trial >= 1.0) {
      state.broken = true;
      const double tensile_share = excess_n * excess_n / (excess_n * excess_n + excess_s * excess_s);
      const double joint_shear = std::min(std::abs(slip) * kt, s.residual_cohesion + compressive * s.tan_residual);
      state.plastic_slip = slip - std::copysign(joint_shear, slip) / kt;
      CohesiveResponse r = joint(s, kn, kt, opening, slip, state);
      r.dissipated += released - joint_energy(kn, kt, opening, slip, state);
      r.broke = tensile_share > 0.9 ? BreakMode::Tensile : tensile_share < 0.1 ? BreakMode::Shear : BreakMode::Mixed;
      return r;
    }
    released -= stored_ygeo(curve, s, kn, kt, opening, slip, state.damage, shear);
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

// Shear is elastic-plastic with softening: tau = kt (s - s_pl), |tau| <= the Mohr-Coulomb envelope
// fr + f(D) (fs - fr) of the compression now; plastic slip drives the damage with the opening excess.
// Munjiza's pre-peak curve fs (2y - y^2), y = s kt / 2 fs, is not the derivative of any energy once fs
// moves with the compression: a cycle of slip and compression could return more work than it took,
// and on a zig-zag free path under confinement that pumped the mesh's modes (docs/architecture.md).
// -mech_shear_plastic; the default is Y-Geo's law as published.
CohesiveResponse plastic_point(const SofteningCurve& curve, const CrackStrength& s, double kn, double kt,
                               double opening, double slip, CrackPointState& state) {
  const double compressive = opening < 0.0 ? -kn * opening : 0.0;
  const Shear shear = shear_strength(s, compressive);
  const double delta_p = 2.0 * s.tensile / kn;
  const double excess_n = std::max(0.0, opening - delta_p) / s.opening_softening;
  auto envelope = [&](double f) { return shear.residual + f * (shear.strength - shear.residual); };
  auto mixed = [&](double plastic) {
    return std::min(1.0, std::hypot(excess_n, std::abs(plastic) / s.slip_softening));
  };
  const double damage_before = state.damage, plastic_before = state.plastic_slip;
  const double f_before = curve(damage_before);  // the one evaluation of f an elastic step needs
  double damage = std::max(damage_before, mixed(plastic_before));
  double f_now = damage > damage_before ? curve(damage) : f_before;
  const double trial = kt * (slip - plastic_before);
  if (std::abs(trial) > envelope(f_now)) {  // return to the envelope; the plastic slip softens it
    const double plastic = slip - std::copysign(envelope(f_now), trial) / kt;
    if (mixed(plastic) > damage) damage = mixed(plastic), f_now = curve(damage);
    state.plastic_slip = slip - std::copysign(std::min(std::abs(trial), envelope(f_now)), trial) / kt;
  }
  CohesiveResponse r;
  if (damage >= 1.0) {
    state.damage = 1.0;
    state.broken = true;
    const double plastic = std::abs(state.plastic_slip) / s.slip_softening;
    const double tensile_share = excess_n * excess_n / std::max(excess_n * excess_n + plastic * plastic, 1e-300);
    r = joint(s, kn, kt, opening, slip, state);
    r.dissipated += stored_plastic(curve, s, kn, kt, opening, slip, damage_before, plastic_before) -
                    joint_energy(kn, kt, opening, slip, state);
    r.broke = tensile_share > 0.9 ? BreakMode::Tensile : tensile_share < 0.1 ? BreakMode::Shear : BreakMode::Mixed;
    return r;
  }
  state.damage = damage;
  // Released: the normal spring's loss at this opening, and the plastic slip at the envelope's mean over
  // the step (the trapezoid, as the work is integrated; the stored drop at fixed slip would overcount by
  // kt ds / 2 per unit of plastic slip). An elastic step releases nothing.
  if (damage > damage_before)
    r.dissipated = normal_stored(curve, s, kn, opening, damage_before) - normal_stored(curve, s, kn, opening, damage);
  if (state.plastic_slip != plastic_before)
    r.dissipated += 0.5 * (envelope(f_before) + envelope(f_now)) * std::abs(state.plastic_slip - plastic_before);
  const double elastic_slip = slip - state.plastic_slip;
  r.tau = kt * elastic_slip;
  if (state.damage == 0.0) {
    const double x = opening / delta_p;
    r.sigma = opening < 0.0 ? kn * opening : s.tensile * (2.0 * x - x * x);
    return r;
  }
  const double delta_d = delta_p + state.damage * s.opening_softening;
  r.sigma = opening < 0.0 ? kn * opening : f_now * s.tensile * std::min(1.0, opening / delta_d);
  return r;
}

}  // namespace

CohesiveResponse cohesive_point(const SofteningCurve& curve, const CrackStrength& s, double kn, double kt,
                                double opening, double slip, CrackPointState& state) {
  if (state.broken) return joint(s, kn, kt, opening, slip, state);
  return curve.plastic_shear ? plastic_point(curve, s, kn, kt, opening, slip, state)
                             : ygeo_point(curve, s, kn, kt, opening, slip, state);
}

namespace {
// The normal spring's energy at a point, broken or not.
double normal_energy(const SofteningCurve& curve, const CrackStrength& s, double kn, double opening,
                     const CrackPointState& state) {
  if (state.broken) return opening < 0.0 ? 0.5 * kn * opening * opening : 0.0;
  return normal_stored(curve, s, kn, opening, state.damage);
}
}  // namespace

double step_dissipation(const SofteningCurve& curve, const CrackStrength& s, double kn, double kt,
                        const PointStep& step, const CrackPointState& before, const CrackPointState& after,
                        double friction) {
  // Y-Geo's shear energy is a state function while the point is not compressed (fs = c).
  if (curve.plastic_shear || (step.opening_old >= 0.0 && step.opening_new >= 0.0)) {
    const double stored_old = cohesive_energy(curve, s, kn, kt, step.opening_old, step.slip_old, before);
    const double stored_new = cohesive_energy(curve, s, kn, kt, step.opening_new, step.slip_new, after);
    return step.traction_work - (stored_new - stored_old) - friction;
  }
  const double normal = step.normal_work - (normal_energy(curve, s, kn, step.opening_new, after) -
                                            normal_energy(curve, s, kn, step.opening_old, before));
  auto shear_energy = [&](const CrackPointState& state) {
    return cohesive_energy(curve, s, kn, kt, step.opening_new, step.slip_new, state) -
           normal_energy(curve, s, kn, step.opening_new, state);
  };
  return normal + shear_energy(before) - shear_energy(after);
}

double cohesive_energy(const SofteningCurve& curve, const CrackStrength& s, double kn, double kt, double opening,
                       double slip, const CrackPointState& state) {
  if (state.broken) return joint_energy(kn, kt, opening, slip, state);
  if (curve.plastic_shear) return stored_plastic(curve, s, kn, kt, opening, slip, state.damage, state.plastic_slip);
  const double compressive = opening < 0.0 ? -kn * opening : 0.0;
  return stored_ygeo(curve, s, kn, kt, opening, slip, state.damage, shear_strength(s, compressive));
}

}  // namespace hydrofrac
