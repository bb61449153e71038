// Nodal perturbation of a generated mesh: a random mesh of a given size in many realisations, and a
// mesh whose edges do not line up in rows (Paulino, Park, Celes and Espinha 2010 perturb nodes for the
// same reason: cohesive cracks on element edges follow the edges' directions).
#include "jitter.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>
#include <vector>

namespace hydrofrac {

namespace {
struct NodeCloud {
  std::vector<double> x, y;
  std::unordered_map<std::size_t, int> index;  // gmsh node tag -> position
  std::vector<int> triangles;                  // 3 positions per triangle
};

NodeCloud triangles_and_nodes() {
  NodeCloud cloud;
  std::vector<std::size_t> tags;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(tags, coord, param, -1, -1, false, false);
  for (size_t i = 0; i < tags.size(); ++i) {
    cloud.index[tags[i]] = static_cast<int>(i);
    cloud.x.push_back(coord[3 * i]);
    cloud.y.push_back(coord[3 * i + 1]);
  }
  std::vector<std::size_t> element_tags, node_tags;
  gmsh::model::mesh::getElementsByType(2, element_tags, node_tags, -1);
  for (std::size_t n : node_tags) cloud.triangles.push_back(cloud.index.at(n));
  return cloud;
}

double signed_area(const std::vector<double>& x, const std::vector<double>& y, const int* v) {
  return 0.5 * ((x[v[1]] - x[v[0]]) * (y[v[2]] - y[v[0]]) - (x[v[2]] - x[v[0]]) * (y[v[1]] - y[v[0]]));
}
}  // namespace

int jitter_surface_nodes(double fraction, int seed) {
  NodeCloud cloud = triangles_and_nodes();
  const size_t node_count = cloud.x.size(), triangle_count = cloud.triangles.size() / 3;
  std::vector<double> shortest(node_count, INFINITY);
  for (size_t t = 0; t < triangle_count; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = cloud.triangles[3 * t + k], b = cloud.triangles[3 * t + (k + 1) % 3];
      const double length = std::hypot(cloud.x[b] - cloud.x[a], cloud.y[b] - cloud.y[a]);
      shortest[a] = std::min(shortest[a], length);
      shortest[b] = std::min(shortest[b], length);
    }
  std::vector<std::size_t> interior_tags;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(interior_tags, coord, param, 2, -1, false, false);
  std::mt19937_64 random(static_cast<std::uint64_t>(seed));
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> dx(node_count, 0.0), dy(node_count, 0.0);
  std::vector<int> moved;
  for (std::size_t tag : interior_tags) {
    const int n = cloud.index.at(tag);
    if (!std::isfinite(shortest[n])) continue;
    const double radius = fraction * shortest[n] * std::sqrt(uniform(random)), angle = 2.0 * M_PI * uniform(random);
    dx[n] = radius * std::cos(angle);
    dy[n] = radius * std::sin(angle);
    moved.push_back(n);
  }
  std::vector<double> area(triangle_count);
  for (size_t t = 0; t < triangle_count; ++t) area[t] = signed_area(cloud.x, cloud.y, &cloud.triangles[3 * t]);
  // Halve the moves at a spoilt triangle four times, then drop them until every triangle is sound
  // (all moves dropped is the original mesh, so this ends).
  std::vector<double> x = cloud.x, y = cloud.y;
  for (int pass = 0;; ++pass) {
    for (int n : moved) x[n] = cloud.x[n] + dx[n], y[n] = cloud.y[n] + dy[n];
    const double keep = pass < 4 ? 0.5 : 0.0;
    bool spoilt = false;
    for (size_t t = 0; t < triangle_count; ++t) {
      const int* v = &cloud.triangles[3 * t];
      if (area[t] == 0.0) continue;  // degenerate already: finish_mesh names it
      if (signed_area(x, y, v) / area[t] >= 1.0 / 3.0) continue;
      spoilt = true;
      for (int k = 0; k < 3; ++k) dx[v[k]] *= keep, dy[v[k]] *= keep;
    }
    if (!spoilt) break;
  }
  int count = 0;
  for (std::size_t tag : interior_tags) {
    const int n = cloud.index.at(tag);
    if (dx[n] == 0.0 && dy[n] == 0.0) continue;
    gmsh::model::mesh::setNode(tag, {cloud.x[n] + dx[n], cloud.y[n] + dy[n], 0.0}, {});
    ++count;
  }
  return count;
}

}  // namespace hydrofrac
