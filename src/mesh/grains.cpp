#include "hydrofrac/mesh/grains.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <unordered_map>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"

namespace hydrofrac {

double grain_seed_spacing(double area, int count) { return 0.7 * std::sqrt(area / count); }

bool BoundaryPolyline::inside(double x, double y) const {
  bool in = false;
  for (size_t k = 0; k < segments.size(); k += 4) {
    const double ax = segments[k], ay = segments[k + 1], bx = segments[k + 2], by = segments[k + 3];
    if ((ay > y) != (by > y) && x < ax + (y - ay) * (bx - ax) / (by - ay)) in = !in;
  }
  return in;
}

int BoundaryPolyline::nearest_segment(double x, double y, double& distance) const {
  int best = -1;
  distance = INFINITY;
  for (size_t k = 0; k < segments.size(); k += 4) {
    const double ax = segments[k], ay = segments[k + 1], dx = segments[k + 2] - ax, dy = segments[k + 3] - ay;
    const double u = std::clamp(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    const double d = std::hypot(x - (ax + u * dx), y - (ay + u * dy));
    if (d < distance) distance = d, best = static_cast<int>(k / 4);
  }
  return best;
}

std::vector<double> sample_grain_seeds(int count, long seed, double spacing, const BoundaryPolyline& boundary) {
  double x_min = INFINITY, y_min = INFINITY, x_max = -INFINITY, y_max = -INFINITY;
  for (size_t k = 0; k < boundary.segments.size(); k += 2)
    x_min = std::min(x_min, boundary.segments[k]), x_max = std::max(x_max, boundary.segments[k]),
    y_min = std::min(y_min, boundary.segments[k + 1]), y_max = std::max(y_max, boundary.segments[k + 1]);
  // A bucket grid of cells `spacing` wide: a closer seed can only be in the 3 x 3 cells around.
  const int nx = std::max(1, static_cast<int>((x_max - x_min) / spacing) + 1);
  const int ny = std::max(1, static_cast<int>((y_max - y_min) / spacing) + 1);
  std::vector<std::vector<int>> bucket(static_cast<size_t>(nx) * ny);
  std::mt19937_64 random(static_cast<unsigned long>(seed));
  std::uniform_real_distribution<double> ux(x_min, x_max), uy(y_min, y_max);
  std::vector<double> seeds;
  const long attempts = 2000L * count;
  for (long attempt = 0; attempt < attempts && static_cast<int>(seeds.size()) < 2 * count; ++attempt) {
    const double x = ux(random), y = uy(random);
    const int i = std::min(nx - 1, static_cast<int>((x - x_min) / spacing));
    const int j = std::min(ny - 1, static_cast<int>((y - y_min) / spacing));
    bool free = true;
    for (int jj = std::max(0, j - 1); free && jj <= std::min(ny - 1, j + 1); ++jj)
      for (int ii = std::max(0, i - 1); free && ii <= std::min(nx - 1, i + 1); ++ii)
        for (int s : bucket[static_cast<size_t>(jj) * nx + ii])
          if (std::hypot(seeds[2 * s] - x, seeds[2 * s + 1] - y) < spacing) free = false;
    double distance = 0.0;
    if (!free || !boundary.inside(x, y)) continue;
    boundary.nearest_segment(x, y, distance);
    if (distance < 0.5 * spacing) continue;
    bucket[static_cast<size_t>(j) * nx + i].push_back(static_cast<int>(seeds.size() / 2));
    seeds.insert(seeds.end(), {x, y});
  }
  if (static_cast<int>(seeds.size()) < 2 * count)
    throw InputError("option -mesh_grains = " + std::to_string(count) + ": only " + std::to_string(seeds.size() / 2) +
                     " grains fit at a seed spacing of " + format_number(spacing) +
                     " m (0.7 of the mean spacing); the domain is too narrow for them, use fewer");
  return seeds;
}

namespace {
// A cell under construction: vertex k starts the edge that lies on generator label[k] (a seed >= 0,
// or a side of the box -1 .. -4).
struct Cell {
  std::vector<double> x, y;
  std::vector<int> label;
};

// Keeps the part of the cell nearer seed s than seed n (Sutherland-Hodgman on the bisector).
void clip(Cell& cell, const double* seeds, int s, int n) {
  const double mx = 0.5 * (seeds[2 * s] + seeds[2 * n]), my = 0.5 * (seeds[2 * s + 1] + seeds[2 * n + 1]);
  const double dx = seeds[2 * n] - seeds[2 * s], dy = seeds[2 * n + 1] - seeds[2 * s + 1];
  auto side = [&](double x, double y) { return (x - mx) * dx + (y - my) * dy; };
  Cell out;
  const size_t m = cell.x.size();
  for (size_t k = 0; k < m; ++k) {
    const size_t next = (k + 1) % m;
    const double a = side(cell.x[k], cell.y[k]), b = side(cell.x[next], cell.y[next]);
    if (a <= 0) out.x.push_back(cell.x[k]), out.y.push_back(cell.y[k]), out.label.push_back(cell.label[k]);
    if ((a <= 0) != (b <= 0)) {
      const double u = a / (a - b);
      out.x.push_back(cell.x[k] + u * (cell.x[next] - cell.x[k]));
      out.y.push_back(cell.y[k] + u * (cell.y[next] - cell.y[k]));
      out.label.push_back(a <= 0 ? n : cell.label[k]);  // leaving: the new edge runs along the bisector
    }
  }
  cell = std::move(out);
}

// The position of the vertex where generators a < b < c meet (box sides are negative, so first).
std::array<double, 2> vertex_position(std::array<int, 3> key, const double* seeds, const double box[4]) {
  if (key[1] < 0) return {key[0] == -4 || key[1] == -4 ? box[0] : box[2], key[0] == -1 || key[1] == -1 ? box[1] : box[3]};
  const double ax = seeds[2 * key[1]], ay = seeds[2 * key[1] + 1];
  if (key[0] < 0) {  // the bisector of two seeds meets a side of the box
    const double bx = seeds[2 * key[2]], by = seeds[2 * key[2] + 1], mx = 0.5 * (ax + bx), my = 0.5 * (ay + by);
    if (key[0] == -2 || key[0] == -4) {
      const double x = key[0] == -2 ? box[2] : box[0];
      return {x, my - (x - mx) * (bx - ax) / (by - ay)};
    }
    const double y = key[0] == -1 ? box[1] : box[3];
    return {mx - (y - my) * (by - ay) / (bx - ax), y};
  }
  const double bx = seeds[2 * key[0]] - ax, by = seeds[2 * key[0] + 1] - ay;  // circumcentre, relative to a seed
  const double cx = seeds[2 * key[2]] - ax, cy = seeds[2 * key[2] + 1] - ay;
  const double d = 2.0 * (bx * cy - by * cx), b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  return {ax + (cy * b2 - by * c2) / d, ay + (bx * c2 - cx * b2) / d};
}
}  // namespace

VoronoiEdges voronoi_edges(const std::vector<double>& seeds, double x_min, double y_min, double x_max, double y_max) {
  const int n = static_cast<int>(seeds.size() / 2);
  const double box[4] = {x_min, y_min, x_max, y_max};
  std::map<std::array<int, 3>, int> vertex_of;
  VoronoiEdges edges;
  auto vertex = [&](int s, int a, int b) {
    std::array<int, 3> key{s, a, b};
    std::sort(key.begin(), key.end());
    auto [it, inserted] = vertex_of.emplace(key, static_cast<int>(edges.vertex_x.size()));
    if (inserted) {
      const auto p = vertex_position(key, seeds.data(), box);
      edges.vertex_x.push_back(p[0]), edges.vertex_y.push_back(p[1]);
    }
    return it->second;
  };
  // Seeds in buckets about a mean spacing wide; a cell is clipped by ring after ring of buckets round
  // its seed until no seed in the next ring can be within twice its farthest vertex.
  const double bucket_size = std::sqrt((x_max - x_min) * (y_max - y_min) / std::max(n, 1));
  const int nx = std::max(1, static_cast<int>((x_max - x_min) / bucket_size) + 1);
  const int ny = std::max(1, static_cast<int>((y_max - y_min) / bucket_size) + 1);
  auto bucket_of = [&](double x, double y) {
    return std::pair{std::clamp(static_cast<int>((x - x_min) / bucket_size), 0, nx - 1),
                     std::clamp(static_cast<int>((y - y_min) / bucket_size), 0, ny - 1)};
  };
  std::vector<std::vector<int>> bucket(static_cast<size_t>(nx) * ny);
  for (int s = 0; s < n; ++s) {
    auto [i, j] = bucket_of(seeds[2 * s], seeds[2 * s + 1]);
    bucket[static_cast<size_t>(j) * nx + i].push_back(s);
  }
  for (int s = 0; s < n; ++s) {
    const double sx = seeds[2 * s], sy = seeds[2 * s + 1];
    Cell cell{{x_min, x_max, x_max, x_min}, {y_min, y_min, y_max, y_max}, {-1, -2, -3, -4}};
    const auto [ci, cj] = bucket_of(sx, sy);
    for (int ring = 0; ring <= std::max(nx, ny); ++ring) {
      for (int j = cj - ring; j <= cj + ring; ++j)
        for (int i = ci - ring; i <= ci + ring; ++i) {
          if (i < 0 || j < 0 || i >= nx || j >= ny || std::max(std::abs(i - ci), std::abs(j - cj)) != ring) continue;
          for (int o : bucket[static_cast<size_t>(j) * nx + i])
            if (o != s) clip(cell, seeds.data(), s, o);
        }
      double reach = 0.0;  // no seed beyond twice the cell's farthest vertex can cut it
      for (size_t k = 0; k < cell.x.size(); ++k) reach = std::max(reach, std::hypot(cell.x[k] - sx, cell.y[k] - sy));
      if (ring * bucket_size > 2.0 * reach) break;  // the next ring's seeds are at least this far
    }
    const size_t m = cell.x.size();
    for (size_t k = 0; k < m; ++k) {
      const int other = cell.label[k];
      if (other <= s) continue;  // a side of the box, or emitted by the other cell
      const int before = cell.label[(k + m - 1) % m], after = cell.label[(k + 1) % m];
      edges.edge_vertices.insert(edges.edge_vertices.end(), {vertex(s, before, other), vertex(s, other, after)});
      edges.edge_seeds.insert(edges.edge_seeds.end(), {s, other});
    }
  }
  return edges;
}

namespace {
int find_root(std::vector<int>& parent, int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

// One pass: vertices closer than min_length merged at their mean; returns whether any moved.
bool merge_close_vertices(VoronoiEdges& e, double min_length) {
  const int n = static_cast<int>(e.vertex_x.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::unordered_map<long long, std::vector<int>> bucket;
  auto cell = [&](double v) { return static_cast<long long>(std::floor(v / min_length)); };
  auto key = [](long long i, long long j) { return i * 1000003LL + j; };
  for (int v = 0; v < n; ++v) bucket[key(cell(e.vertex_x[v]), cell(e.vertex_y[v]))].push_back(v);
  bool merged = false;
  for (int v = 0; v < n; ++v)
    for (long long dj = -1; dj <= 1; ++dj)
      for (long long di = -1; di <= 1; ++di) {
        auto it = bucket.find(key(cell(e.vertex_x[v]) + di, cell(e.vertex_y[v]) + dj));
        if (it == bucket.end()) continue;
        for (int w : it->second)
          if (w > v && std::hypot(e.vertex_x[w] - e.vertex_x[v], e.vertex_y[w] - e.vertex_y[v]) < min_length) {
            const int a = find_root(parent, v), b = find_root(parent, w);
            if (a != b) parent[std::max(a, b)] = std::min(a, b), merged = true;
          }
      }
  if (!merged) return false;
  std::vector<int> index(n, -1), members;
  std::vector<double> x, y;
  for (int v = 0; v < n; ++v) {
    const int root = find_root(parent, v);
    if (index[root] < 0) index[root] = static_cast<int>(x.size()), x.push_back(0.0), y.push_back(0.0), members.push_back(0);
    const int k = index[root];
    x[k] += e.vertex_x[v], y[k] += e.vertex_y[v], ++members[k];
  }
  for (size_t k = 0; k < x.size(); ++k) x[k] /= members[k], y[k] /= members[k];
  std::map<std::pair<int, int>, int> seen;
  std::vector<int> vertices, seeds;
  for (int k = 0; k < e.edge_count(); ++k) {
    int a = index[find_root(parent, e.edge_vertices[2 * k])], b = index[find_root(parent, e.edge_vertices[2 * k + 1])];
    if (a == b || !seen.emplace(std::minmax(a, b), k).second) continue;
    vertices.insert(vertices.end(), {a, b});
    seeds.insert(seeds.end(), {e.edge_seeds[2 * k], e.edge_seeds[2 * k + 1]});
  }
  e.vertex_x = std::move(x), e.vertex_y = std::move(y), e.edge_vertices = std::move(vertices), e.edge_seeds = std::move(seeds);
  return true;
}
}  // namespace

void collapse_short_edges(VoronoiEdges& edges, double min_length) {
  for (int pass = 0; pass < 20 && merge_close_vertices(edges, min_length); ++pass) {
  }
}

void push_vertices_off_boundary(VoronoiEdges& edges, double clearance, const BoundaryPolyline& boundary) {
  for (size_t v = 0; v < edges.vertex_x.size(); ++v) {
    double& x = edges.vertex_x[v];
    double& y = edges.vertex_y[v];
    double distance = 0.0;
    const int k = boundary.nearest_segment(x, y, distance);
    if (k < 0 || distance >= clearance) continue;
    const double* s = &boundary.segments[4 * k];
    const double dx = s[2] - s[0], dy = s[3] - s[1], u = std::clamp(((x - s[0]) * dx + (y - s[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    const double px = s[0] + u * dx, py = s[1] + u * dy, length = std::hypot(dx, dy);
    double nx = -dy / length, ny = dx / length;  // the segment's normal, turned to point out of the domain
    if (boundary.inside(px + 1e-6 * clearance * nx, py + 1e-6 * clearance * ny)) nx = -nx, ny = -ny;
    x = px + clearance * nx, y = py + clearance * ny;
  }
}

void snap_crossings_to_corners(VoronoiEdges& edges, double clearance, const BoundaryPolyline& boundary) {
  for (size_t c = 0; c < boundary.corners.size(); c += 2) {
    const double px = boundary.corners[c], py = boundary.corners[c + 1];
    for (int k = 0; k < edges.edge_count(); ++k) {
      int in = edges.edge_vertices[2 * k], out = edges.edge_vertices[2 * k + 1];
      if (boundary.inside(edges.vertex_x[out], edges.vertex_y[out])) std::swap(in, out);
      const double ix = edges.vertex_x[in], iy = edges.vertex_y[in];
      double& ox = edges.vertex_x[out];
      double& oy = edges.vertex_y[out];
      if (!boundary.inside(ix, iy) || boundary.inside(ox, oy)) continue;  // not a crossing
      const double dx = ox - ix, dy = oy - iy, length = std::hypot(dx, dy);
      const double u = std::clamp(((px - ix) * dx + (py - iy) * dy) / (length * length), 0.0, 1.0);
      const double to_corner = std::hypot(px - ix, py - iy);
      if (std::hypot(px - (ix + u * dx), py - (iy + u * dy)) >= clearance || to_corner == 0.0) continue;
      ox = ix + (px - ix) * length / to_corner, oy = iy + (py - iy) * length / to_corner;
    }
  }
}

}  // namespace hydrofrac
