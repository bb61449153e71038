#include "hydrofrac/mech/contact.hpp"

#include <algorithm>
#include <cmath>

namespace hydrofrac {

namespace {
constexpr double kContactDampingRatio = 0.2;

std::uint64_t cell_key(std::int64_t i, std::int64_t j) {
  return (static_cast<std::uint64_t>(i + (1ll << 31)) << 32) | static_cast<std::uint64_t>(j + (1ll << 31));
}
}  // namespace

Contact::Contact(const FdemTopology& topology, double penalty, double friction, double cell)
    : topology_(topology), half_penalty_(0.5 * penalty), friction_(friction), cell_(cell),
      surface_edges_(topology.triangle_count, 0),
      vertex_edges_(topology.vertex_node_offset.size() - 1) {
  for (int b = 0; b < topology.boundary_edge_count(); ++b)
    mark_surface(topology.boundary_node0[b] / 3, topology.boundary_node0[b] % 3);  // n0 -> n1 counter-clockwise
}

void Contact::mark_surface(int triangle, int local_edge) {
  const std::uint8_t bit = static_cast<std::uint8_t>(1u << local_edge);
  if (surface_edges_[triangle] & bit) return;
  surface_edges_[triangle] |= bit;
  const int edge = 3 * triangle + local_edge;
  edges_.push_back(edge);
  for (int node : {edge, 3 * triangle + (local_edge + 1) % 3}) vertex_edges_[topology_.node_vertex[node]].push_back(edge);
}

void Contact::pseudo_normal(int node, const double* x, const double* y, double& nx, double& ny) const {
  nx = ny = 0.0;
  for (int e : vertex_edges_[topology_.node_vertex[node]]) {
    const int a = e, b = 3 * (e / 3) + (e % 3 + 1) % 3;
    const double dx = x[b] - x[a], dy = y[b] - y[a], inv = 1.0 / std::sqrt(dx * dx + dy * dy);
    nx += dy * inv, ny -= dx * inv;
  }
}

bool Contact::share_vertex(int a, int b) const {
  const int* va = &topology_.node_vertex[3 * a];
  const int* vb = &topology_.node_vertex[3 * b];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (va[i] == vb[j]) return true;
  return false;
}

// Node-to-segment: a node of another body that lies behind a surface edge (less than half the
// edge's length deep) and projects inside it has penetrated. Only the shallowest such edge acts on
// a node. Penalty force along the edge's outward normal, shared by the edge's nodes as the node
// projects on it; Coulomb friction along the edge, capped at half the force that would stop the
// relative sliding in one step (stiffer explicit friction oscillates): that cap is the stick.
ContactTotals Contact::add_forces(const double* x, const double* y, const double* vx, const double* vy,
                                  const double* inv_m, double dt, double* fx, double* fy) {
  keyed_.clear();
  for (int e : edges_) {
    const int a = e, b = 3 * (e / 3) + (e % 3 + 1) % 3;
    keyed_.emplace_back(cell_key(static_cast<std::int64_t>(std::floor(0.5 * (x[a] + x[b]) / cell_)),
                                 static_cast<std::int64_t>(std::floor(0.5 * (y[a] + y[b]) / cell_))),
                        e);
  }
  std::sort(keyed_.begin(), keyed_.end());
  candidates_.clear();
  for (const auto& [key, e] : keyed_) {
    const std::int64_t i = static_cast<std::int64_t>(key >> 32) - (1ll << 31);
    const std::int64_t j = static_cast<std::int64_t>(key & 0xffffffffu) - (1ll << 31);
    const int a = e, b = 3 * (e / 3) + (e % 3 + 1) % 3, owner = e / 3;
    const double dx = x[b] - x[a], dy = y[b] - y[a], length2 = dx * dx + dy * dy;
    const double limit = 0.5 * std::sqrt(length2);
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj) {
        auto range = std::equal_range(keyed_.begin(), keyed_.end(), std::pair{cell_key(i + di, j + dj), -1},
                                      [](const auto& l, const auto& r) { return l.first < r.first; });
        for (auto it = range.first; it != range.second; ++it) {
          const int other = it->second;
          if (other / 3 == owner || share_vertex(owner, other / 3)) continue;  // same body, touching: cracks act
          for (int node : {other, 3 * (other / 3) + (other % 3 + 1) % 3}) {
            const double xi = std::clamp(((x[node] - x[a]) * dx + (y[node] - y[a]) * dy) / length2, 0.0, 1.0);
            const double distance = std::hypot(x[node] - (x[a] + xi * dx), y[node] - (y[a] + xi * dy));
            if (distance < limit) candidates_.push_back({node, e, distance, xi});
          }
        }
      }
  }
  // The closest point of the other body's surface decides, per node: inside if behind that edge,
  // or, where the closest point is a corner, behind the corner's pseudo-normal (the sum of the
  // normals of the surface edges that meet there). Pushed out towards that point.
  std::sort(candidates_.begin(), candidates_.end(), [](const Candidate& l, const Candidate& r) {
    return l.node != r.node ? l.node < r.node : l.depth < r.depth;
  });
  size_t kept = 0;
  for (size_t k = 0; k < candidates_.size(); ++k) {
    if (k > 0 && candidates_[k].node == candidates_[k - 1].node) continue;
    Candidate c = candidates_[k];
    const int a = c.edge, b = 3 * (c.edge / 3) + (c.edge % 3 + 1) % 3;
    double nx, ny;
    if (c.xi > 0.0 && c.xi < 1.0) {
      const double dx = x[b] - x[a], dy = y[b] - y[a], inv = 1.0 / std::sqrt(dx * dx + dy * dy);
      nx = dy * inv, ny = -dx * inv;
    } else {
      pseudo_normal(c.xi == 0.0 ? a : b, x, y, nx, ny);
    }
    const int corner = c.xi == 0.0 ? a : b;
    const double px = x[c.node] - (c.xi > 0.0 && c.xi < 1.0 ? x[a] : x[corner]);
    const double py = y[c.node] - (c.xi > 0.0 && c.xi < 1.0 ? y[a] : y[corner]);
    if (px * nx + py * ny >= 0.0 || c.depth == 0.0) continue;  // outside the other body
    candidates_[kept++] = c;
  }
  candidates_.resize(kept);
  ContactTotals totals;
  for (size_t k = 0; k < candidates_.size(); ++k) {
    const Candidate& c = candidates_[k];
    const int node = c.node, a = c.edge, b = 3 * (c.edge / 3) + (c.edge % 3 + 1) % 3;
    const double xi = c.xi;
    const double qx = x[a] + xi * (x[b] - x[a]), qy = y[a] + xi * (y[b] - y[a]);
    const double nx = (qx - x[node]) / c.depth, ny = (qy - y[node]) / c.depth, tx = -ny, ty = nx;
    // A damper in parallel with the penalty spring (ratio 0.2 of critical for the node against the
    // edge) takes out the energy that switching contacts pump in at corners.
    const double approach = (vx[node] - ((1 - xi) * vx[a] + xi * vx[b])) * nx + (vy[node] - ((1 - xi) * vy[a] + xi * vy[b])) * ny;
    const double inv_mass_n = inv_m[node] + (1 - xi) * (1 - xi) * inv_m[a] + xi * xi * inv_m[b];
    const double damper = 2.0 * kContactDampingRatio * std::sqrt(half_penalty_ / inv_mass_n);
    const double normal = std::max(0.0, half_penalty_ * c.depth - damper * approach);
    totals.friction += damper * approach * approach * dt * (normal > 0.0);
    const double slide = (vx[node] - ((1 - xi) * vx[a] + xi * vx[b])) * tx + (vy[node] - ((1 - xi) * vy[a] + xi * vy[b])) * ty;
    const double stop = 0.5 * std::abs(slide) / (dt * inv_mass_n);
    const double tangential = -std::copysign(std::min(friction_ * normal, stop), slide);
    const double force_x = normal * nx + tangential * tx, force_y = normal * ny + tangential * ty;
    fx[node] += force_x;
    fy[node] += force_y;
    fx[a] -= (1 - xi) * force_x;
    fy[a] -= (1 - xi) * force_y;
    fx[b] -= xi * force_x;
    fy[b] -= xi * force_y;
    totals.energy += 0.5 * half_penalty_ * c.depth * c.depth;
    totals.friction -= tangential * slide * dt;
    totals.max_penetration = std::max(totals.max_penetration, c.depth);
    ++totals.contacts;
  }
  return totals;
}

}  // namespace hydrofrac
