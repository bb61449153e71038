// The crack-element law of Y-Geo (Munjiza 2004; Abuaisha et al. 2015, Eqs. 7.1-7.10): a pre-peak penalty branch,
// Evans-Marthe softening f(D), elliptical mixed-mode damage, and a broken element that stays as a frictional
// joint. With plastic_shear (-mech_shear_plastic) the shear spring is instead linear, kt (s - s_pl), up to the
// Mohr-Coulomb envelope and plastic on it, the plastic slip driving the damage (crack_law.cpp says why).
// Evaluated at one point (an end of a crack element) per call; tension and opening are positive.
#pragma once
#include <algorithm>
#include <cmath>

namespace hydrofrac {

struct SofteningCurve {
  double a = 0.63, b = 1.8, c = 6.0;  // Evans-Marthe parameters (Fig. 3)
  double integral = 0.0;              // int_0^1 f(D) dD, set by prepare()
  bool plastic_shear = false;         // the shear branch: Y-Geo's curve, or elastic-plastic (crack_law.cpp)

  double operator()(double damage) const {
    const double ab = a + b;
    const double exponent = damage * (a + c * b) / (ab * (1.0 - a - b));
    const double one_minus = 1.0 - damage;
    return (1.0 - (ab - 1.0) / ab * std::exp(exponent)) * (a * one_minus + b * std::pow(one_minus, c));
  }
  void prepare() {  // Simpson's rule on 2000 intervals: f is smooth
    const int n = 2000;
    double sum = (*this)(0.0) + (*this)(1.0);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * (*this)(static_cast<double>(i) / n);
    integral = sum / (3.0 * n);
  }
};

// Strength of one crack element (SI): the law's inputs.
struct CrackStrength {
  double tensile = 0.0;          // ft, Pa
  double cohesion = 0.0;         // c, Pa
  double tan_internal = 0.0;     // tan(phi_i)
  double tan_residual = 0.0;     // tan(phi_r), joint friction
  double residual_cohesion = 0.0;  // Pa, joint
  double opening_softening = 0.0;  // delta_c - delta_p, m
  double slip_softening = 0.0;     // s_c - s_p at zero normal stress; plastic shear: the plastic slip that
                                   // breaks in pure shear, GII / (c int f), m
};

// History of one point: damage never heals; plastic slip of the joint once broken (and of the shear spring
// before, with plastic_shear).
struct CrackPointState {
  double damage = 0.0;
  double plastic_slip = 0.0;
  bool broken = false;
};

enum class BreakMode : unsigned char { None = 0, Tensile = 1, Shear = 2, Mixed = 3 };

struct CohesiveResponse {
  double sigma = 0.0, tau = 0.0;  // tractions, Pa (sigma > 0 in tension)
  double dissipated = 0.0;        // fracture energy per unit length released in this call, J/m2
  double friction = 0.0;          // energy per unit length dissipated by joint sliding, J/m2
  BreakMode broke = BreakMode::None;  // set on the call that breaks the point
};

// kn = pn / L, kt = pt / L: the penalty stiffness per unit length of this element (Pa/m).
CohesiveResponse cohesive_point(const SofteningCurve& curve, const CrackStrength& s, double kn, double kt,
                                double opening, double slip, CrackPointState& state);

// One explicit step of a point whose state moved (damage, plastic slip or breakage) from `before` to
// `after`: the energy it took, J/m2, as the central-difference integration books the work of its
// tractions: the trapezoid 1/2 (T_old + T_new) . (g_new - g_old) of the traction vectors T = sigma n + tau t
// over the gap vector g, less the change of what it stores and the joint's friction. Booked as the drop
// of the stored energy at the new opening, an element that snaps from its peak past the softening curve
// within one step counts as if it had held the peak force over the whole jump: twice the work it took.
// With Y-Geo's shear law the shear energy is no state function (fs moves with the compression: a step's
// change of it is not the work the shear traction did), so in a step that is compressed at either end
// only the normal part is the trapezoid, 1/2 (sigma_old + sigma_new) (opening_new - opening_old), and the
// shear part the drop at the new slip.
struct PointStep {
  double opening_old, slip_old, opening_new, slip_new;  // the law's arguments at the two ends of the step
  double traction_work;                                 // 1/2 (T_old + T_new) . (g_new - g_old), J/m2
  double normal_work;                                   // 1/2 (sigma_old + sigma_new) (opening change), J/m2
};
double step_dissipation(const SofteningCurve& curve, const CrackStrength& s, double kn, double kt,
                        const PointStep& step, const CrackPointState& before, const CrackPointState& after,
                        double friction);

// Recoverable energy per unit length stored at the point (for the energy balance), J/m2.
double cohesive_energy(const SofteningCurve& curve, const CrackStrength& s, double kn, double kt, double opening,
                       double slip, const CrackPointState& state);

// delta_c - delta_p from G (J/m2) so that the whole area under the curve equals G.
// Returns a negative value when G is too small for the pre-peak branch of this penalty.
inline double softening_length(const SofteningCurve& curve, double fracture_energy, double strength,
                               double peak_displacement) {
  return (fracture_energy / strength - 2.0 / 3.0 * peak_displacement) / curve.integral;
}

// The plastic shear branch's s_soft: the plastic slip over which its envelope softens, so that the plastic
// work to break in pure shear is G.
inline double plastic_slip_softening(const SofteningCurve& curve, double fracture_energy, double cohesion) {
  return fracture_energy / (cohesion * curve.integral);
}

}  // namespace hydrofrac
