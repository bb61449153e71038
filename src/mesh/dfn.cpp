#include "hydrofrac/mesh/dfn.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "hydrofrac/core/error.hpp"

namespace hydrofrac {

double DfnSegment::length() const { return std::hypot(x1 - x0, y1 - y0); }
double DfnSegment::angle() const {
  double a = std::atan2(y1 - y0, x1 - x0);
  if (a > M_PI / 2) a -= M_PI;
  if (a <= -M_PI / 2) a += M_PI;
  return a;
}

namespace {
// Parameters (s, t) in [0, 1]^2 where the two segments cross; false when they do not.
bool crossing(const DfnSegment& p, const DfnSegment& q, double& s, double& t) {
  const double rx = p.x1 - p.x0, ry = p.y1 - p.y0, qx = q.x1 - q.x0, qy = q.y1 - q.y0;
  const double denominator = rx * qy - ry * qx;
  if (std::abs(denominator) < 1e-14 * (rx * rx + ry * ry + qx * qx + qy * qy)) return false;
  s = ((q.x0 - p.x0) * qy - (q.y0 - p.y0) * qx) / denominator;
  t = ((q.x0 - p.x0) * ry - (q.y0 - p.y0) * rx) / denominator;
  return s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0;
}

double point_segment_distance(double x, double y, const DfnSegment& q) {
  const double dx = q.x1 - q.x0, dy = q.y1 - q.y0;
  const double u = std::clamp(((x - q.x0) * dx + (y - q.y0) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(x - (q.x0 + u * dx), y - (q.y0 + u * dy));
}

bool compatible(const DfnSegment& p, const DfnSegment& q, double clearance) {
  double s, t;
  if (crossing(p, q, s, t)) {
    const double sine = std::abs(std::sin(p.angle() - q.angle()));
    return sine > std::sin(10.0 * M_PI / 180.0) && std::min(s, 1 - s) * p.length() > clearance &&
           std::min(t, 1 - t) * q.length() > clearance;
  }
  return std::min({point_segment_distance(p.x0, p.y0, q), point_segment_distance(p.x1, p.y1, q),
                   point_segment_distance(q.x0, q.y0, p), point_segment_distance(q.x1, q.y1, p)}) > clearance;
}
}  // namespace

std::vector<DfnSegment> sample_dfn(const DfnOptions& o, double x_min, double y_min, double x_max, double y_max,
                                   const std::function<bool(double, double)>& inside) {
  std::mt19937_64 random(static_cast<unsigned long>(o.seed));
  std::uniform_real_distribution<double> ux(x_min, x_max), uy(y_min, y_max);
  // Log-normal with the requested mean and standard deviation.
  const double variance = o.length_std * o.length_std, mean = o.length_mean;
  const double sigma2 = std::log(1.0 + variance / (mean * mean));
  std::lognormal_distribution<double> length(std::log(mean) - 0.5 * sigma2, std::sqrt(sigma2));
  std::normal_distribution<double> orientation(o.orientation_mean, o.orientation_std);
  std::vector<DfnSegment> accepted;
  const long attempts = 200L * o.count;
  for (long attempt = 0; attempt < attempts && static_cast<int>(accepted.size()) < o.count; ++attempt) {
    const double l = o.length_std > 0 ? length(random) : o.length_mean;
    const double a = (o.orientation_std > 0 ? orientation(random) : o.orientation_mean) * M_PI / 180.0;
    const double cx = ux(random), cy = uy(random), hx = 0.5 * l * std::cos(a), hy = 0.5 * l * std::sin(a);
    const DfnSegment s{cx - hx, cy - hy, cx + hx, cy + hy};
    if (!inside(s.x0, s.y0) || !inside(s.x1, s.y1) || !inside(cx, cy)) continue;
    if (std::all_of(accepted.begin(), accepted.end(), [&](const DfnSegment& q) { return compatible(s, q, o.clearance); }))
      accepted.push_back(s);
  }
  if (static_cast<int>(accepted.size()) < o.count)
    throw InputError("option -mesh_dfn_count = " + std::to_string(o.count) + ": only " +
                     std::to_string(accepted.size()) + " segments fit in the surface after " + std::to_string(attempts) +
                     " tries (they may not cross at < 10 degrees or pass closer than half the mesh size); "
                     "use fewer or shorter segments");
  return accepted;
}

std::vector<double> split_at_crossings(const std::vector<DfnSegment>& segments) {
  std::vector<double> pieces;
  const size_t n = segments.size();
  std::vector<std::vector<std::pair<double, std::pair<double, double>>>> cuts(n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      double s, t;
      if (!crossing(segments[i], segments[j], s, t)) continue;
      const DfnSegment& p = segments[i];
      const std::pair<double, double> point{p.x0 + s * (p.x1 - p.x0), p.y0 + s * (p.y1 - p.y0)};
      cuts[i].push_back({s, point});
      cuts[j].push_back({t, point});  // the same coordinates, so gmsh gets one shared point
    }
  for (size_t i = 0; i < n; ++i) {
    auto& c = cuts[i];
    std::sort(c.begin(), c.end());
    double px = segments[i].x0, py = segments[i].y0;
    for (const auto& [param, point] : c) {
      pieces.insert(pieces.end(), {px, py, point.first, point.second});
      px = point.first, py = point.second;
    }
    pieces.insert(pieces.end(), {px, py, segments[i].x1, segments[i].y1});
  }
  return pieces;
}

}  // namespace hydrofrac
