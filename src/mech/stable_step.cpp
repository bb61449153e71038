// The stable explicit step: 2 / omega_max of M^-1 K for the assembled FDEM system (triangles and
// penalty springs together), by Lanczos on M^-1/2 K M^-1/2 with matrix-free K from the kernels.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "hydrofrac/core/carried_sum.hpp"
#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/mech/solver.hpp"

namespace hydrofrac {

namespace {
// 1 where a node's component (0: x, 1: y) is free in the mask of free axes (bit 0 x, bit 1 y), else 0.
double free_component(unsigned char free_axes, int axis) { return double((free_axes >> axis) & 1); }

// The start vector's draws: a linear congruential stream, two draws per node in the whole mesh's node
// order, so that every piece of a decomposed run draws its nodes' values as one piece does.
class StartVector {
 public:
  double draw() {
    seed_ = seed_ * kMultiplier + kIncrement;
    ++drawn_;
    return static_cast<double>(seed_ >> 11) * 0x1.0p-53 * 2.0 - 1.0;
  }
  // Skips ahead to the draw `index` (counting from 0) in O(log) steps: the k-fold affine map by squaring.
  void skip_to(std::uint64_t index) {
    std::uint64_t steps = index - drawn_, multiplier = kMultiplier, increment = kIncrement;
    std::uint64_t total_multiplier = 1, total_increment = 0;
    for (; steps > 0; steps >>= 1) {
      if (steps & 1) total_multiplier *= multiplier, total_increment = total_increment * multiplier + increment;
      increment = (multiplier + 1) * increment;
      multiplier *= multiplier;
    }
    seed_ = total_multiplier * seed_ + total_increment;
    drawn_ = index;
  }

 private:
  static constexpr std::uint64_t kMultiplier = 6364136223846793005ull, kIncrement = 1442695040888963407ull;
  std::uint64_t seed_ = 0x9E3779B97F4A7C15ull;  // fixed: the estimate is reproducible
  std::uint64_t drawn_ = 0;
};

}  // namespace

// Called while the body rests in its reference state (construction): the iteration borrows the node
// arrays (positions, velocities, forces, and the reference positions, which the mesh still holds)
// for its vectors and leaves them as it found them, so that it needs no memory of its own (88 bytes a
// node with vectors of its own: at 2e5 triangles 53 MB above the solver's state at set-up).
double FdemSolver::lanczos_highest_eigenvalue() {
  const int n = topology_.node_count();
  for (int i = 0; i < n; ++i)
    if (nodes_.vx[i] != 0.0 || nodes_.vy[i] != 0.0 || nodes_.x[i] != nodes_.ref_x[i] || nodes_.y[i] != nodes_.ref_y[i])
      throw Error("internal: the stable-step estimate needs the body at rest in its reference state");
  std::vector<unsigned char> free_axes(n, 3);  // bit 0: x free, bit 1: y free
  for (size_t k = 0; k < constraints_.node.size(); ++k) {
    if (constraints_.condition_x[k] >= 0) free_axes[constraints_.node[k]] &= 2;
    if (constraints_.condition_y[k] >= 0) free_axes[constraints_.node[k]] &= 1;
  }
  std::vector<double>&qx = nodes_.vx, &qy = nodes_.vy, &wx = nodes_.fx, &wy = nodes_.fy;
  std::vector<double>&px = nodes_.ref_x, &py = nodes_.ref_y;
  std::fill(px.begin(), px.end(), 0.0);
  std::fill(py.begin(), py.end(), 0.0);
  StartVector random;
  for (int i = 0; i < n; ++i) {  // in the whole mesh's node order (a piece's triangles keep it)
    random.skip_to(2 * global_node(i));
    qx[i] = random.draw() * free_component(free_axes[i], 0);
    qy[i] = random.draw() * free_component(free_axes[i], 1);
  }
  CarriedSum squares;
  for (const auto& [first, last] : triangle_runs_)
    for (int i = 3 * first; i < 3 * last; ++i) squares.add(qx[i] * qx[i] + qy[i] * qy[i]);
  double norm = total_over_ranks(squares, share_ ? share_->comm : MPI_COMM_NULL);
  std::vector<double> alpha, beta;
  if (norm > 0.0) {  // else everything is constrained
    norm = std::sqrt(norm);
    for (int i = 0; i < n; ++i) qx[i] /= norm, qy[i] /= norm;
    lanczos_iterations(free_axes, alpha, beta, px, py);
  }
  std::fill(qx.begin(), qx.end(), 0.0);  // the borrowed arrays as they were
  std::fill(qy.begin(), qy.end(), 0.0);
  std::fill(wx.begin(), wx.end(), 0.0);
  std::fill(wy.begin(), wy.end(), 0.0);
  for (int i = 0; i < n; ++i) {
    const int vertex = topology_.node_vertex[i];
    nodes_.x[i] = nodes_.ref_x[i] = mesh_.vertex_x[vertex];
    nodes_.y[i] = nodes_.ref_y[i] = mesh_.vertex_y[vertex];
  }
  if (alpha.empty()) return 0.0;
  const int m = static_cast<int>(alpha.size());
  Eigen::VectorXd diagonal = Eigen::Map<Eigen::VectorXd>(alpha.data(), m);
  Eigen::VectorXd off = Eigen::Map<Eigen::VectorXd>(beta.data(), m - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> tridiagonal;
  tridiagonal.computeFromTridiagonal(diagonal, off, Eigen::EigenvaluesOnly);
  return tridiagonal.eigenvalues().maxCoeff();
}

// The Lanczos recurrence from the unit vector in (vx, vy), positions in (x, y) (from the mesh's
// vertices), M^-1/2 K M^-1/2 q in (fx, fy); p holds the previous vector; free_axes: bit 0 x, bit 1 y
// free per node.
void FdemSolver::lanczos_iterations(const std::vector<unsigned char>& free_axes, std::vector<double>& alpha,
                                    std::vector<double>& beta, std::vector<double>& px, std::vector<double>& py) {
  const int n = topology_.node_count();
  std::vector<double>&qx = nodes_.vx, &qy = nodes_.vy, &wx = nodes_.fx, &wy = nodes_.fy;
  const double h_min = share_ ? share_->min_edge_length : mesh_.min_edge_length();
  // Sums over the nodes this rank owns (all on one piece), over all ranks.
  auto owned_sum = [&](auto&& term) {
    CarriedSum sum;
    for (const auto& [first, last] : triangle_runs_)
      for (int i = 3 * first; i < 3 * last; ++i) sum.add(term(i));
    return total_over_ranks(sum, share_ ? share_->comm : MPI_COMM_NULL);
  };
  double beta_prev = 0.0;
  for (int j = 0; j < options_.lanczos_iterations; ++j) {
    if (share_) exchange_now();  // the ghosts' q from their owners (q lives in vx, vy)
    // w = M^-1/2 K M^-1/2 q, with K u = -(f(X + eps u) - f(X)) / eps and f(X) = 0 without prestress.
    double umax = 0.0;
    for (int i = 0; i < n; ++i) {
      const double root = std::sqrt(nodes_.inv_mass[i]);
      umax = std::max({umax, std::abs(qx[i] * root), std::abs(qy[i] * root)});
    }
    reduce(&umax, 1, MPI_MAX);
    const double eps = 1e-7 * h_min / umax;
    for (int i = 0; i < n; ++i) {
      const double root = std::sqrt(nodes_.inv_mass[i]);
      const int vertex = topology_.node_vertex[i];
      nodes_.x[i] = mesh_.vertex_x[vertex] + eps * qx[i] * root;
      nodes_.y[i] = mesh_.vertex_y[vertex] + eps * qy[i] * root;
    }
    std::fill(wx.begin(), wx.end(), 0.0);
    std::fill(wy.begin(), wy.end(), 0.0);
    triangle_forces<false>(nodes_.x.data(), nodes_.y.data(), wx.data(), wy.data(), false);
    crack_forces<false>(nodes_.x.data(), nodes_.y.data(), wx.data(), wy.data(), false);
    const double a = owned_sum([&](int i) {
      const double root = std::sqrt(nodes_.inv_mass[i]);
      wx[i] = -wx[i] * root / eps * free_component(free_axes[i], 0) - beta_prev * px[i];
      wy[i] = -wy[i] * root / eps * free_component(free_axes[i], 1) - beta_prev * py[i];
      return wx[i] * qx[i] + wy[i] * qy[i];
    });
    const double b = std::sqrt(owned_sum([&](int i) {
      wx[i] -= a * qx[i];
      wy[i] -= a * qy[i];
      return wx[i] * wx[i] + wy[i] * wy[i];
    }));
    alpha.push_back(a);
    if (b <= 1e-12 * std::abs(a)) break;  // invariant subspace: the Ritz values are exact
    beta.push_back(b);
    for (int i = 0; i < n; ++i) {
      px[i] = qx[i], py[i] = qy[i];
      qx[i] = wx[i] / b, qy[i] = wy[i] / b;
    }
    beta_prev = b;
  }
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
  reduce(&stable_.triangle_cfl, 1, MPI_MIN);
  stable_.penalty_limit = INFINITY;
  const double spring = 0.5 * std::max(penalty_normal_, penalty_tangential_);
  for (int c = 0; c < topology_.crack_count(); ++c) {
    const double w2 = spring * (nodes_.inv_mass[topology_.crack_a0[c]] + nodes_.inv_mass[topology_.crack_b0[c]]);
    stable_.penalty_limit = std::min(stable_.penalty_limit, 2.0 / std::sqrt(w2));
  }
  reduce(&stable_.penalty_limit, 1, MPI_MIN);
  const double lambda_max = lanczos_highest_eigenvalue();
  if (!(lambda_max > 0) || !std::isfinite(lambda_max))
    throw Error("could not estimate the highest frequency of the mesh (Lanczos gave " + format_number(lambda_max) + ")");
  stable_.lanczos = 2.0 / std::sqrt(lambda_max);
  dt_ = options_.dt_safety * stable_.lanczos;
  if (options_.dt_max > 0) dt_ = std::min(dt_, options_.dt_max);
  stable_.used = dt_;
}

}  // namespace hydrofrac
