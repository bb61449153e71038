// Hot loops of the explicit step: triangle and crack-element forces.
#include <algorithm>
#include <cmath>

#include "hydrofrac/mech/crack_law.hpp"

#include "hydrofrac/mech/solver.hpp"

namespace hydrofrac {

namespace {
// F = dx/dX of triangle t from its current corners, split as F = R U (2D polar decomposition):
// c, s of R and the co-rotated small strain U - I.
struct CorotatedStrain {
  double c, s, exx, eyy, exy;
};

__attribute__((always_inline)) inline CorotatedStrain corotated_strain(const double* x, const double* y, int t,
                                                                        double d00, double d01, double d10,
                                                                        double d11) {
  const int i = 3 * t;
  const double e1x = x[i + 1] - x[i], e1y = y[i + 1] - y[i], e2x = x[i + 2] - x[i], e2y = y[i + 2] - y[i];
  const double F00 = e1x * d00 + e2x * d10, F01 = e1x * d01 + e2x * d11;
  const double F10 = e1y * d00 + e2y * d10, F11 = e1y * d01 + e2y * d11;
  const double a = F00 + F11, b = F10 - F01, inv_r = 1.0 / std::sqrt(a * a + b * b);
  const double c = a * inv_r, s = b * inv_r;
  return {c, s, c * F00 + s * F10 - 1.0, -s * F01 + c * F11 - 1.0,
          0.5 * ((c * F01 + s * F11) + (-s * F00 + c * F10))};
}
}  // namespace

namespace {
// Frame of a crack element (its midline, which follows both faces) and the gap at its two ends.
struct CrackKinematics {
  double nx, ny, tx, ty;
  double opening[2], slip[2];
  double gap_x[2], gap_y[2];  // x_b - x_a at each end
};

__attribute__((always_inline)) inline CrackKinematics crack_kinematics(const double* __restrict x,
                                                                        const double* __restrict y,
                                                                        const int a[2], const int b[2]) {
  CrackKinematics k;
  double tx = 0.5 * ((x[a[1]] + x[b[1]]) - (x[a[0]] + x[b[0]])), ty = 0.5 * ((y[a[1]] + y[b[1]]) - (y[a[0]] + y[b[0]]));
  const double inv_len = 1.0 / std::sqrt(tx * tx + ty * ty);
  k.tx = tx * inv_len, k.ty = ty * inv_len, k.nx = k.ty, k.ny = -k.tx;
  for (int end = 0; end < 2; ++end) {
    const double gx = x[b[end]] - x[a[end]], gy = y[b[end]] - y[a[end]];
    k.gap_x[end] = gx, k.gap_y[end] = gy;
    k.opening[end] = gx * k.nx + gy * k.ny;
    k.slip[end] = gx * k.tx + gy * k.ty;
  }
  return k;
}

__attribute__((always_inline)) inline void apply_crack_forces(const CrackKinematics& k, double half_length,
                                                              const double sigma[2], const double tau[2],
                                                              const int a[2], const int b[2], double* __restrict fx,
                                                              double* __restrict fy) {
  for (int end = 0; end < 2; ++end) {
    const double fn = half_length * sigma[end], ft = half_length * tau[end];
    const double force_x = fn * k.nx + ft * k.tx, force_y = fn * k.ny + ft * k.ty;
    fx[a[end]] += force_x;
    fy[a[end]] += force_y;
    fx[b[end]] -= force_x;
    fy[b[end]] -= force_y;
  }
}
}  // namespace


// Co-rotational CST: F = R U by 2D polar decomposition, Biot stress T = C:(U - I) + sigma0,
// first Piola P = R T (exact for an isotropic law), nodal force f_a = -A0 P grad N_a.
// A rigid rotation gives U = I and no stress.
template <bool Energy>
double FdemSolver::triangle_forces(const double* x, const double* y, double* fx, double* fy,
                                       bool initial_stress) const {
  const double *d00 = tri_.dinv00.data(), *d01 = tri_.dinv01.data(), *d10 = tri_.dinv10.data(),
               *d11 = tri_.dinv11.data(), *area = tri_.area.data();
  const int* material = tri_.material.data();
  const double *lambda = constants_.lambda.data(), *shear = constants_.shear.data();
  const bool prestress = initial_stress && options_.insitu_on;
  double energy = 0.0;
  for (const auto& [first, last] : triangle_runs_)
  for (int t = first; t < last; ++t) {
    const int i = 3 * t;
    const auto [c, s, exx, eyy, exy] = corotated_strain(x, y, t, d00[t], d01[t], d10[t], d11[t]);
    const double lam = lambda[material[t]], mu2 = 2.0 * shear[material[t]];
    const double trace = exx + eyy;
    double txx = lam * trace + mu2 * exx, tyy = lam * trace + mu2 * eyy, txy = mu2 * exy;
    if (Energy) energy += area[t] * 0.5 * (txx * exx + tyy * eyy + 2.0 * txy * exy);
    if (prestress) {
      txx += tri_.s0xx[t];
      tyy += tri_.s0yy[t];
      txy += tri_.s0xy[t];
      if (Energy) energy += area[t] * (tri_.s0xx[t] * exx + tri_.s0yy[t] * eyy + 2.0 * tri_.s0xy[t] * exy);
    }
    const double A = area[t];
    const double P00 = A * (c * txx - s * txy), P01 = A * (c * txy - s * tyy);
    const double P10 = A * (s * txx + c * txy), P11 = A * (s * txy + c * tyy);
    const double f1x = -(P00 * d00[t] + P01 * d01[t]), f1y = -(P10 * d00[t] + P11 * d01[t]);
    const double f2x = -(P00 * d10[t] + P01 * d11[t]), f2y = -(P10 * d10[t] + P11 * d11[t]);
    fx[i] -= f1x + f2x;
    fy[i] -= f1y + f2y;
    fx[i + 1] += f1x;
    fy[i + 1] += f1y;
    fx[i + 2] += f2x;
    fy[i + 2] += f2y;
  }
  return energy;
}

// The thermal strain's stress -s I (s = K alpha_s theta) in the co-rotated frame, as the triangles take
// their Biot stress: P = -s A R, f_a = s A R grad N_a. A fragment that turns feels no torque from it (taken
// on the reference frame, the forces spun fragments up until the guard stopped the run), and a uniform
// contraction is exact. The forces are kept for the power of the step.
void FdemSolver::add_thermal_forces(const double* x, const double* y, double* fx, double* fy) const {
  const double *d00 = tri_.dinv00.data(), *d01 = tri_.dinv01.data(), *d10 = tri_.dinv10.data(),
               *d11 = tri_.dinv11.data(), *area = tri_.area.data(), *thermal = pressure_.thermal_stress.data();
  std::vector<double>& kept = pressure_.thermal_force;
  kept.resize(2 * size_t(topology_.node_count()));
  for (int t = 0; t < topology_.triangle_count; ++t) {
    const int i = 3 * t;
    const auto rotation = corotated_strain(x, y, t, d00[t], d01[t], d10[t], d11[t]);
    const double c = rotation.c, s = rotation.s, scale = thermal[t] * area[t];
    const double g1x = d00[t], g1y = d01[t], g2x = d10[t], g2y = d11[t];  // grad N of nodes 1 and 2
    const double f1x = scale * (c * g1x - s * g1y), f1y = scale * (s * g1x + c * g1y);
    const double f2x = scale * (c * g2x - s * g2y), f2y = scale * (s * g2x + c * g2y);
    const double f[6] = {-(f1x + f2x), -(f1y + f2y), f1x, f1y, f2x, f2y};
    for (int k = 0; k < 3; ++k) {
      fx[i + k] += f[2 * k], fy[i + k] += f[2 * k + 1];
      kept[2 * (i + k)] = f[2 * k], kept[2 * (i + k) + 1] = f[2 * k + 1];
    }
  }
}

// Intact crack elements: penalty tractions sigma = pn d / L0 + t0n, tau = pt s / L0 + t0t on the
// gap at each end, in the frame of the element's midline (it follows the rotation of both faces).
// The force on A's node is +(L0/2)(sigma n + tau t); B's node takes the opposite.
template <bool Energy>
double FdemSolver::crack_forces(const double* x, const double* y, double* fx, double* fy,
                                    bool initial_traction) const {
  const int n = topology_.crack_count();
  const int *ia0 = topology_.crack_a0.data(), *ia1 = topology_.crack_a1.data(), *ib0 = topology_.crack_b0.data(),
            *ib1 = topology_.crack_b1.data();
  const double* length = crack_.length.data();
  const double half_pn = 0.5 * penalty_normal_, half_pt = 0.5 * penalty_tangential_;
  const bool pretraction = initial_traction && options_.insitu_on;
  double energy = 0.0;
  for (int c = 0; c < n; ++c) {
    const int a[2] = {ia0[c], ia1[c]}, b[2] = {ib0[c], ib1[c]};
    const CrackKinematics k = crack_kinematics(x, y, a, b);
    double sigma[2], tau[2];  // here tractions times L0/2, so the half length passed below is 1
    const double book = Energy ? booked_weight(c) : 0.0;  // each element's energy on one rank
    for (int end = 0; end < 2; ++end) {
      sigma[end] = half_pn * k.opening[end];
      tau[end] = half_pt * k.slip[end];
      if (Energy) energy += book * 0.5 * (sigma[end] * k.opening[end] + tau[end] * k.slip[end]);
      if (pretraction) {
        const double hn = 0.5 * length[c] * crack_.t0n[c], ht = 0.5 * length[c] * crack_.t0t[c];
        sigma[end] += hn;
        tau[end] += ht;
        if (Energy) energy += book * (hn * k.opening[end] + ht * k.slip[end]);
      }
    }
    apply_crack_forces(k, 1.0, sigma, tau, a, b, fx, fy);
  }
  return energy;
}

// The pre-peak branches of an element whose two ends have never yielded, the common case, without
// touching its history. Returns false when either end leaves them (the full law takes over).
// Written in force units, traction x L/2: with N = pn d and S = pt |s| (Pa m), the branches
// ft (2x - x^2), x = kn d / (2 ft), and fs (2y - y^2), y = kt |s| / (2 fs), become N/2 - N^2/(8 ft L)
// and S/2 - S^2/(8 fs L), fs L = c L + max(-N, 0) tan(phi_i): three numbers per element, no 1/L.
__attribute__((always_inline)) inline bool FdemSolver::pristine_response(int c, const double opening[2],
                                                                             const double slip[2], double sigma[2],
                                                                             double tau[2]) const {
  const Fracture& f = fracture_;
  const double inv_8ftl = f.inv_8_tensile_length[c], cohesion_length = f.cohesion_length[c];
  const double tan_internal = f.tan_internal[c];
  // No branches: whether an end is in tension or compression is random in a vibrating body, and the
  // mispredictions cost more than the arithmetic. The two ends share each instruction (one divide).
  typedef double Pair __attribute__((vector_size(16)));
  const Pair zero = {0.0, 0.0}, gap = {opening[0], opening[1]}, slide = {slip[0], slip[1]};
  const Pair normal = penalty_normal_ * gap;
  const Pair shear = penalty_tangential_ * (slide < zero ? -slide : slide);
  const Pair tension = normal > zero ? normal : zero;
  const Pair fs_length = cohesion_length + (normal < zero ? -normal : zero) * tan_internal;
  // Shear: Y-Geo's curve to its peak slip 2 fs / kt, or (-mech_shear_plastic) linear up to fs.
  const auto ok = (tension * inv_8ftl <= 0.25) & (shear <= pristine_shear_reach_ * fs_length);
  const Pair sigma_pair = 0.5 * normal - tension * tension * inv_8ftl;
  const Pair magnitude = 0.5 * shear - shear * shear * (pristine_shear_curvature_ / fs_length);
  const Pair tau_pair = slide < zero ? -magnitude : magnitude;
  sigma[0] = sigma_pair[0], sigma[1] = sigma_pair[1], tau[0] = tau_pair[0], tau[1] = tau_pair[1];
  return ok[0] && ok[1];
}


namespace {
// An element at x_(n-1): its frame, the law's opening and slip, the gap vectors.
struct PreviousStep {
  bool known = false;
  double nx = 0.0, ny = 0.0, tx = 0.0, ty = 0.0;
  double opening[2] = {0.0, 0.0}, slip[2] = {0.0, 0.0}, gap_x[2] = {0.0, 0.0}, gap_y[2] = {0.0, 0.0};
};

// An element's kinematics at x_(n-1) = x_n - dt v_(n-1/2) (central differences: exact to the rounding).
PreviousStep previous_step(const double* x, const double* y, const double* vx, const double* vy, double dt,
                           const int a[2], const int b[2], double opening0, double slip0) {
  const int node[4] = {a[0], a[1], b[0], b[1]};
  double px[4], py[4];
  for (int j = 0; j < 4; ++j) px[j] = x[node[j]] - dt * vx[node[j]], py[j] = y[node[j]] - dt * vy[node[j]];
  const int pa[2] = {0, 1}, pb[2] = {2, 3};
  PreviousStep previous;
  const CrackKinematics k = crack_kinematics(px, py, pa, pb);
  previous.known = true;
  previous.nx = k.nx, previous.ny = k.ny, previous.tx = k.tx, previous.ty = k.ty;
  for (int end = 0; end < 2; ++end) {
    previous.opening[end] = k.opening[end] + opening0, previous.slip[end] = k.slip[end] + slip0;
    previous.gap_x[end] = k.gap_x[end], previous.gap_y[end] = k.gap_y[end];
  }
  return previous;
}

// The energy a point whose state moved took over the step x_(n-1) -> x_n: the trapezoid of its traction
// vectors over the change of its gap vector, less what its store and the joint's friction took
// (step_dissipation, crack_law.hpp), J/m2.
double booked_dissipation(const SofteningCurve& curve, const CrackStrength& strength, double kn, double kt,
                          const CrackKinematics& now, const PreviousStep& previous, int end,
                          const CrackPointState& before, const CrackPointState& after,
                          const CohesiveResponse& response) {
  CrackPointState unchanged = before;  // the law at x_(n-1) in the state it left there: no change
  const CohesiveResponse old =
      cohesive_point(curve, strength, kn, kt, previous.opening[end], previous.slip[end], unchanged);
  const double gap_x = now.gap_x[end] - previous.gap_x[end], gap_y = now.gap_y[end] - previous.gap_y[end];
  const double tx = old.sigma * previous.nx + old.tau * previous.tx + response.sigma * now.nx + response.tau * now.tx;
  const double ty = old.sigma * previous.ny + old.tau * previous.ty + response.sigma * now.ny + response.tau * now.ty;
  const PointStep step{previous.opening[end], previous.slip[end], now.opening[end], now.slip[end],
                       0.5 * (tx * gap_x + ty * gap_y),
                       0.5 * (old.sigma + response.sigma) * (now.opening[end] - previous.opening[end])};
  return step_dissipation(curve, strength, kn, kt, step, before, after, response.friction);
}
}  // namespace

// Crack elements with the Y-Geo law at both ends (crack_law.hpp): damage, breakage, joints.
// Two passes: a tight loop over the pristine elements (pre-peak branches, no history), and the
// full law over the active list (elements that ever left those branches). A pristine element that
// leaves them joins the list and is evaluated in the same step by the second pass.
// The in-situ traction is carried by an initial gap (opening0, slip0) set up in setup_fracture.
template <bool Energy>
FdemSolver::CrackTotals FdemSolver::fracture_forces(const double* __restrict x, const double* __restrict y,
                                                            double* __restrict fx, double* __restrict fy) {
  const int n = topology_.crack_count();
  const int *ia0 = topology_.crack_a0.data(), *ia1 = topology_.crack_a1.data(), *ib0 = topology_.crack_b0.data(),
            *ib1 = topology_.crack_b1.data();
  const SofteningCurve& curve = options_.softening;
  Fracture& f = fracture_;
  const bool offset = !f.opening0.empty();
  CrackTotals totals;
  int* active = f.active.data();
  int active_count = f.active_count;
  const int active_before = active_count;
  for (int c = 0; c < n; ++c) {
    if (!f.pristine[c]) continue;
    const int a[2] = {ia0[c], ia1[c]}, b[2] = {ib0[c], ib1[c]};
    CrackKinematics k = crack_kinematics(x, y, a, b);
    if (offset)
      for (int end = 0; end < 2; ++end) k.opening[end] += f.opening0[c], k.slip[end] += f.slip0[c];
    double sigma[2], tau[2];  // tractions times L/2
    if (!pristine_response(c, k.opening, k.slip, sigma, tau)) {
      f.pristine[c] = 0;
      active[active_count++] = c;
      continue;
    }
    if (Energy) {
      const double kn = penalty_normal_ * f.inv_length[c], kt = penalty_tangential_ * f.inv_length[c];
      for (int end = 0; end < 2; ++end)
        totals.energy += booked_weight(c) * 0.5 * crack_.length[c] *
                         cohesive_energy(curve, crack_strength(c), kn, kt, k.opening[end], k.slip[end], CrackPointState{});
    }
    apply_crack_forces(k, 1.0, sigma, tau, a, b, fx, fy);
  }
  f.active_count = active_count;
  for (int i = 0; i < active_count; ++i) {
    const int c = active[i];
    const int a[2] = {ia0[c], ia1[c]}, b[2] = {ib0[c], ib1[c]};
    CrackKinematics k = crack_kinematics(x, y, a, b);
    if (offset)
      for (int end = 0; end < 2; ++end) k.opening[end] += f.opening0[c], k.slip[end] += f.slip0[c];
    const double length = crack_.length[c], kn = penalty_normal_ * f.inv_length[c],
                 kt = penalty_tangential_ * f.inv_length[c];
    const CrackStrength strength = crack_strength(c);
    const double book = booked_weight(c);  // decomposed: 1 on the one rank that books the element
    double sigma[2], tau[2];
    PreviousStep previous;
    for (int end = 0; end < 2; ++end) {
      const int p = 2 * c + end;
      const CrackPointState before{f.damage[p], f.plastic_slip[p], f.broken[p] != 0};
      CrackPointState point = before;
      CohesiveResponse r = cohesive_point(curve, strength, kn, kt, k.opening[end], k.slip[end], point);
      const bool moved = point.broken || point.damage != before.damage || point.plastic_slip != before.plastic_slip;
      if (!before.broken && moved) {
        if (!previous.known)
          previous = previous_step(x, y, nodes_.vx.data(), nodes_.vy.data(), dt_, a, b, offset ? f.opening0[c] : 0.0,
                                   offset ? f.slip0[c] : 0.0);
        r.dissipated = booked_dissipation(curve, strength, kn, kt, k, previous, end, before, point, r);
      }
      f.damage[p] = point.damage;
      f.plastic_slip[p] = point.plastic_slip;
      f.broken[p] = point.broken;
      totals.dissipated += book * 0.5 * length * r.dissipated;
      totals.friction += book * 0.5 * length * r.friction;
      if (r.broke != BreakMode::None && f.broken[2 * c + 1 - end]) {  // the element's second end broke
        if (book > 0.0) ++f.broken_count, f.broken_length[static_cast<int>(r.broke) - 1] += length;
        ++f.piece_breaks;
        f.newly_broken.push_back(c);
      }
      if (Energy) totals.energy += book * 0.5 * length * cohesive_energy(curve, strength, kn, kt, k.opening[end], k.slip[end], point);
      sigma[end] = r.sigma;
      tau[end] = r.tau;
    }
    apply_crack_forces(k, 0.5 * length, sigma, tau, a, b, fx, fy);
  }
  if (Energy) totals.energy -= f.initial_energy;
  // The list stays in element order (the new ones came in that order): the forces on a node then add up
  // in an order that does not depend on when its elements left the pristine branches, so that a
  // checkpoint restarts alike on any number of ranks.
  if (active_count > active_before) std::inplace_merge(active, active + active_before, active + active_count);
  return totals;
}

void FdemSolver::triangle_stress(int t, double stress[4]) const {
  settled();
  const auto [c, s, exx, eyy, exy] =
      corotated_strain(nodes_.x.data(), nodes_.y.data(), t, tri_.dinv00[t], tri_.dinv01[t], tri_.dinv10[t],
                       tri_.dinv11[t]);
  const double lam = constants_.lambda[tri_.material[t]], mu2 = 2.0 * constants_.shear[tri_.material[t]];
  double txx = lam * (exx + eyy) + mu2 * exx, tyy = lam * (exx + eyy) + mu2 * eyy, txy = mu2 * exy;
  double tzz = lam * (exx + eyy);
  if (options_.insitu_on) {
    txx += tri_.s0xx[t];
    tyy += tri_.s0yy[t];
    txy += tri_.s0xy[t];
    tzz += options_.materials[tri_.material[t]].poisson_ratio * (tri_.s0xx[t] + tri_.s0yy[t]);
  }
  if (!pressure_.thermal_stress.empty()) {  // the thermal strain's share of the total stress, isotropic
    const double thermal = pressure_.thermal_stress[t];
    txx -= thermal, tyy -= thermal, tzz -= thermal;
  }
  // sigma = R T R^T
  stress[0] = c * c * txx - 2 * c * s * txy + s * s * tyy;
  stress[1] = s * s * txx + 2 * c * s * txy + c * c * tyy;
  stress[2] = c * s * (txx - tyy) + (c * c - s * s) * txy;
  stress[3] = tzz;
}

// At the midpoint: the mean of the two ends (the gap is linear along the element), plus the gap that
// carries the in-situ traction (negative where it compresses: the faces touch until the fluid or the
// load has undone it), or the initial gap of an open joint (-mech_joint_aperture), both in opening0.
// This is the gap the crack law sees, so a joint closed by the in-situ stress has no aperture.
void FdemSolver::crack_opening_slip(int c, double& opening, double& slip) const {
  settled();
  const int a[2] = {topology_.crack_a0[c], topology_.crack_a1[c]}, b[2] = {topology_.crack_b0[c], topology_.crack_b1[c]};
  const CrackKinematics k = crack_kinematics(nodes_.x.data(), nodes_.y.data(), a, b);
  const bool offset = !fracture_.opening0.empty();
  opening = 0.5 * (k.opening[0] + k.opening[1]) + (offset ? fracture_.opening0[c] : 0.0);  // holds the joint gap too
  slip = 0.5 * (k.slip[0] + k.slip[1]) + (offset ? fracture_.slip0[c] : 0.0);
}

template FdemSolver::CrackTotals FdemSolver::fracture_forces<true>(const double* __restrict,
                                                                          const double* __restrict,
                                                                          double* __restrict, double* __restrict);
template FdemSolver::CrackTotals FdemSolver::fracture_forces<false>(const double* __restrict,
                                                                           const double* __restrict,
                                                                           double* __restrict, double* __restrict);
template double FdemSolver::triangle_forces<true>(const double*, const double*, double*, double*, bool) const;
template double FdemSolver::triangle_forces<false>(const double*, const double*, double*, double*, bool) const;
template double FdemSolver::crack_forces<true>(const double*, const double*, double*, double*, bool) const;
template double FdemSolver::crack_forces<false>(const double*, const double*, double*, double*, bool) const;

}  // namespace hydrofrac
