// The stable explicit step: 2 / omega_max of M^-1 K for the assembled FDEM system (triangles and
// penalty springs together), by Lanczos on M^-1/2 K M^-1/2 with matrix-free K from the kernels.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/mech/solver.hpp"

namespace hydrofrac {

double FdemSolver::lanczos_highest_eigenvalue() {
  const int n = topology_.node_count();
  std::vector<double> free_x(n, 1.0), free_y(n, 1.0), sqrt_inv_mass(n);
  for (size_t k = 0; k < constraints_.node.size(); ++k) {
    if (constraints_.condition_x[k] >= 0) free_x[constraints_.node[k]] = 0.0;
    if (constraints_.condition_y[k] >= 0) free_y[constraints_.node[k]] = 0.0;
  }
  for (int i = 0; i < n; ++i) sqrt_inv_mass[i] = std::sqrt(nodes_.inv_mass[i]);
  std::vector<double> qx(n), qy(n), px(n, 0.0), py(n, 0.0), wx(n), wy(n), posx(n), posy(n);
  std::uint64_t seed = 0x9E3779B97F4A7C15ull;  // fixed: the estimate is reproducible
  auto random = [&seed]() {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(seed >> 11) * 0x1.0p-53 * 2.0 - 1.0;
  };
  double norm = 0.0;
  for (int i = 0; i < n; ++i) {
    qx[i] = random() * free_x[i];
    qy[i] = random() * free_y[i];
    norm += qx[i] * qx[i] + qy[i] * qy[i];
  }
  if (norm == 0.0) return 0.0;  // everything constrained
  norm = std::sqrt(norm);
  for (int i = 0; i < n; ++i) qx[i] /= norm, qy[i] /= norm;
  const double h_min = mesh_.min_edge_length();
  std::vector<double> alpha, beta;
  double beta_prev = 0.0;
  for (int j = 0; j < options_.lanczos_iterations; ++j) {
    // w = M^-1/2 K M^-1/2 q, with K u = -(f(X + eps u) - f(X)) / eps and f(X) = 0 without prestress.
    double umax = 0.0;
    for (int i = 0; i < n; ++i) umax = std::max({umax, std::abs(qx[i] * sqrt_inv_mass[i]), std::abs(qy[i] * sqrt_inv_mass[i])});
    const double eps = 1e-7 * h_min / umax;
    for (int i = 0; i < n; ++i) {
      posx[i] = nodes_.ref_x[i] + eps * qx[i] * sqrt_inv_mass[i];
      posy[i] = nodes_.ref_y[i] + eps * qy[i] * sqrt_inv_mass[i];
    }
    std::fill(wx.begin(), wx.end(), 0.0);
    std::fill(wy.begin(), wy.end(), 0.0);
    triangle_forces<false>(posx.data(), posy.data(), wx.data(), wy.data(), false);
    crack_forces<false>(posx.data(), posy.data(), wx.data(), wy.data(), false);
    double a = 0.0;
    for (int i = 0; i < n; ++i) {
      wx[i] = -wx[i] * sqrt_inv_mass[i] / eps * free_x[i] - beta_prev * px[i];
      wy[i] = -wy[i] * sqrt_inv_mass[i] / eps * free_y[i] - beta_prev * py[i];
      a += wx[i] * qx[i] + wy[i] * qy[i];
    }
    double b = 0.0;
    for (int i = 0; i < n; ++i) {
      wx[i] -= a * qx[i];
      wy[i] -= a * qy[i];
      b += wx[i] * wx[i] + wy[i] * wy[i];
    }
    b = std::sqrt(b);
    alpha.push_back(a);
    if (b <= 1e-12 * std::abs(a)) break;  // invariant subspace: the Ritz values are exact
    beta.push_back(b);
    for (int i = 0; i < n; ++i) {
      px[i] = qx[i], py[i] = qy[i];
      qx[i] = wx[i] / b, qy[i] = wy[i] / b;
    }
    beta_prev = b;
  }
  const int m = static_cast<int>(alpha.size());
  Eigen::VectorXd diagonal = Eigen::Map<Eigen::VectorXd>(alpha.data(), m);
  Eigen::VectorXd off = Eigen::Map<Eigen::VectorXd>(beta.data(), m - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> tridiagonal;
  tridiagonal.computeFromTridiagonal(diagonal, off, Eigen::EigenvaluesOnly);
  return tridiagonal.eigenvalues().maxCoeff();
}

void FdemSolver::compute_stable_step() {
  LogEventScope scope(events_.mech_stable_step);
  // Classical estimates, reported for comparison: min altitude / c_p, and the stiffest spring alone.
  stable_.triangle_cfl = INFINITY;
  for (int t = 0; t < topology_.triangle_count; ++t) {
    const int i = 3 * t;
    double longest = 0.0;
    for (int k = 0; k < 3; ++k) {
      int a = i + k, b = i + (k + 1) % 3;
      longest = std::max(longest, std::hypot(nodes_.ref_x[b] - nodes_.ref_x[a], nodes_.ref_y[b] - nodes_.ref_y[a]));
    }
    const double altitude = 2.0 * tri_.area[t] / longest;
    stable_.triangle_cfl = std::min(stable_.triangle_cfl, altitude / options_.materials[tri_.material[t]].p_wave_speed());
  }
  stable_.penalty_limit = INFINITY;
  const double spring = 0.5 * std::max(penalty_normal_, penalty_tangential_);
  for (int c = 0; c < topology_.crack_count(); ++c) {
    const double w2 = spring * (nodes_.inv_mass[topology_.crack_a0[c]] + nodes_.inv_mass[topology_.crack_b0[c]]);
    stable_.penalty_limit = std::min(stable_.penalty_limit, 2.0 / std::sqrt(w2));
  }
  const double lambda_max = lanczos_highest_eigenvalue();
  if (!(lambda_max > 0) || !std::isfinite(lambda_max))
    throw Error("could not estimate the highest frequency of the mesh (Lanczos gave " + format_number(lambda_max) + ")");
  stable_.lanczos = 2.0 / std::sqrt(lambda_max);
  dt_ = options_.dt_safety * stable_.lanczos;
  if (options_.dt_max > 0) dt_ = std::min(dt_, options_.dt_max);
  stable_.used = dt_;
}

}  // namespace hydrofrac
