// Hot loops of the explicit step: triangle and crack-element forces.
#include <cmath>

#include "hydrofrac/mech/crack_law.hpp"

#include "hydrofrac/mech/solver.hpp"

namespace hydrofrac {

// Co-rotational CST: F = R U by 2D polar decomposition, Biot stress T = C:(U - I) + sigma0,
// first Piola P = R T (exact for an isotropic law), nodal force f_a = -A0 P grad N_a.
// A rigid rotation gives U = I and no stress.
template <bool Energy>
double ExplicitSolver::triangle_forces(const double* x, const double* y, double* fx, double* fy,
                                       bool initial_stress) const {
  const int n = topology_.triangle_count;
  const double *d00 = tri_.dinv00.data(), *d01 = tri_.dinv01.data(), *d10 = tri_.dinv10.data(),
               *d11 = tri_.dinv11.data(), *area = tri_.area.data();
  const int* material = tri_.material.data();
  const double *lambda = constants_.lambda.data(), *shear = constants_.shear.data();
  const bool prestress = initial_stress && options_.insitu_on;
  double energy = 0.0;
  for (int t = 0; t < n; ++t) {
    const int i = 3 * t;
    const double e1x = x[i + 1] - x[i], e1y = y[i + 1] - y[i], e2x = x[i + 2] - x[i], e2y = y[i + 2] - y[i];
    const double F00 = e1x * d00[t] + e2x * d10[t], F01 = e1x * d01[t] + e2x * d11[t];
    const double F10 = e1y * d00[t] + e2y * d10[t], F11 = e1y * d01[t] + e2y * d11[t];
    const double a = F00 + F11, b = F10 - F01, inv_r = 1.0 / std::sqrt(a * a + b * b);
    const double c = a * inv_r, s = b * inv_r;
    const double exx = c * F00 + s * F10 - 1.0, eyy = -s * F01 + c * F11 - 1.0;
    const double exy = 0.5 * ((c * F01 + s * F11) + (-s * F00 + c * F10));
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

// Intact crack elements: penalty tractions sigma = pn d / L0 + t0n, tau = pt s / L0 + t0t on the
// gap at each end, in the frame of the element's midline (it follows the rotation of both faces).
// The force on A's node is +(L0/2)(sigma n + tau t); B's node takes the opposite.
template <bool Energy>
double ExplicitSolver::crack_forces(const double* x, const double* y, double* fx, double* fy,
                                    bool initial_traction) const {
  const int n = topology_.crack_count();
  const int *ia0 = topology_.crack_a0.data(), *ia1 = topology_.crack_a1.data(), *ib0 = topology_.crack_b0.data(),
            *ib1 = topology_.crack_b1.data();
  const double* length = crack_.length.data();
  const double half_pn = 0.5 * penalty_normal_, half_pt = 0.5 * penalty_tangential_;
  const bool pretraction = initial_traction && options_.insitu_on;
  double energy = 0.0;
  for (int c = 0; c < n; ++c) {
    const int a0 = ia0[c], a1 = ia1[c], b0 = ib0[c], b1 = ib1[c];
    double tx = 0.5 * ((x[a1] + x[b1]) - (x[a0] + x[b0])), ty = 0.5 * ((y[a1] + y[b1]) - (y[a0] + y[b0]));
    const double inv_len = 1.0 / std::sqrt(tx * tx + ty * ty);
    tx *= inv_len;
    ty *= inv_len;
    const double nx = ty, ny = -tx;
    const double g0x = x[b0] - x[a0], g0y = y[b0] - y[a0], g1x = x[b1] - x[a1], g1y = y[b1] - y[a1];
    const double open0 = g0x * nx + g0y * ny, slip0 = g0x * tx + g0y * ty;
    const double open1 = g1x * nx + g1y * ny, slip1 = g1x * tx + g1y * ty;
    double fn0 = half_pn * open0, ft0 = half_pt * slip0, fn1 = half_pn * open1, ft1 = half_pt * slip1;
    if (Energy) energy += 0.5 * (fn0 * open0 + ft0 * slip0 + fn1 * open1 + ft1 * slip1);
    if (pretraction) {
      const double hn = 0.5 * length[c] * crack_.t0n[c], ht = 0.5 * length[c] * crack_.t0t[c];
      fn0 += hn;
      fn1 += hn;
      ft0 += ht;
      ft1 += ht;
      if (Energy) energy += hn * (open0 + open1) + ht * (slip0 + slip1);
    }
    const double f0x = fn0 * nx + ft0 * tx, f0y = fn0 * ny + ft0 * ty;
    const double f1x = fn1 * nx + ft1 * tx, f1y = fn1 * ny + ft1 * ty;
    fx[a0] += f0x;
    fy[a0] += f0y;
    fx[b0] -= f0x;
    fy[b0] -= f0y;
    fx[a1] += f1x;
    fy[a1] += f1y;
    fx[b1] -= f1x;
    fy[b1] -= f1y;
  }
  return energy;
}

// Crack elements with the Y-Geo law at both ends (crack_law.hpp): damage, breakage, joints.
// The in-situ traction is carried by an initial gap (opening0, slip0) set up in setup_fracture.
template <bool Energy>
ExplicitSolver::CrackTotals ExplicitSolver::fracture_forces(const double* x, const double* y, double* fx,
                                                            double* fy) {
  const int n = topology_.crack_count();
  const int *ia0 = topology_.crack_a0.data(), *ia1 = topology_.crack_a1.data(), *ib0 = topology_.crack_b0.data(),
            *ib1 = topology_.crack_b1.data();
  const SofteningCurve& curve = options_.softening;
  Fracture& f = fracture_;
  const bool offset = !f.opening0.empty();
  CrackTotals totals;
  for (int c = 0; c < n; ++c) {
    const int a[2] = {ia0[c], ia1[c]}, b[2] = {ib0[c], ib1[c]};
    double tx = 0.5 * ((x[a[1]] + x[b[1]]) - (x[a[0]] + x[b[0]])), ty = 0.5 * ((y[a[1]] + y[b[1]]) - (y[a[0]] + y[b[0]]));
    const double inv_len = 1.0 / std::sqrt(tx * tx + ty * ty);
    tx *= inv_len;
    ty *= inv_len;
    const double nx = ty, ny = -tx;
    const double length = crack_.length[c], kn = penalty_normal_ / length, kt = penalty_tangential_ / length;
    const CrackStrength strength = crack_strength(c);
    for (int end = 0; end < 2; ++end) {
      const double gx = x[b[end]] - x[a[end]], gy = y[b[end]] - y[a[end]];
      double opening = gx * nx + gy * ny, slip = gx * tx + gy * ty;
      if (offset) opening += f.opening0[c], slip += f.slip0[c];
      const int k = 2 * c + end;
      CrackPointState point{f.damage[k], f.plastic_slip[k], f.broken[k] != 0};
      const CohesiveResponse r = cohesive_point(curve, strength, kn, kt, opening, slip, point);
      f.damage[k] = point.damage;
      f.plastic_slip[k] = point.plastic_slip;
      f.broken[k] = point.broken;
      totals.dissipated += 0.5 * length * r.dissipated;
      totals.friction += 0.5 * length * r.friction;
      if (r.broke != BreakMode::None && f.broken[2 * c + 1 - end]) {  // the element's second end broke
        ++f.broken_count;
        f.broken_length[static_cast<int>(r.broke) - 1] += length;
      }
      if (Energy) totals.energy += 0.5 * length * cohesive_energy(curve, strength, kn, kt, opening, slip, point);
      const double fn = 0.5 * length * r.sigma, ft = 0.5 * length * r.tau;
      const double force_x = fn * nx + ft * tx, force_y = fn * ny + ft * ty;
      fx[a[end]] += force_x;
      fy[a[end]] += force_y;
      fx[b[end]] -= force_x;
      fy[b[end]] -= force_y;
    }
  }
  if (Energy) totals.energy -= f.initial_energy;
  return totals;
}

template ExplicitSolver::CrackTotals ExplicitSolver::fracture_forces<true>(const double*, const double*, double*,
                                                                          double*);
template ExplicitSolver::CrackTotals ExplicitSolver::fracture_forces<false>(const double*, const double*, double*,
                                                                           double*);
template double ExplicitSolver::triangle_forces<true>(const double*, const double*, double*, double*, bool) const;
template double ExplicitSolver::triangle_forces<false>(const double*, const double*, double*, double*, bool) const;
template double ExplicitSolver::crack_forces<true>(const double*, const double*, double*, double*, bool) const;
template double ExplicitSolver::crack_forces<false>(const double*, const double*, double*, double*, bool) const;

}  // namespace hydrofrac
