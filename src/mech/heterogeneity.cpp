#include "hydrofrac/mech/heterogeneity.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"

namespace hydrofrac {

namespace {
int material_index(const MechOptions& options, const std::string& name) {
  for (size_t k = 0; k < options.materials.size(); ++k)
    if (options.materials[k].region == name) return static_cast<int>(k);
  throw InputError("option -mech_grain_minerals: mineral '" + name + "' has no material");
}

// Nearest seed by a uniform bucket grid over the seeds: O(triangles) for evenly spread seeds.
std::vector<int> nearest_seed(const std::vector<double>& px, const std::vector<double>& py,
                              const std::vector<double>& sx, const std::vector<double>& sy, double x0, double y0,
                              double width, double height) {
  const int cells = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(sx.size()))));
  const double cw = width / cells, ch = height / cells;
  std::vector<std::vector<int>> bucket(cells * cells);
  auto cell_of = [&](double x, double y) {
    int i = std::clamp(static_cast<int>((x - x0) / cw), 0, cells - 1), j = std::clamp(static_cast<int>((y - y0) / ch), 0, cells - 1);
    return std::pair{i, j};
  };
  for (size_t s = 0; s < sx.size(); ++s) {
    auto [i, j] = cell_of(sx[s], sy[s]);
    bucket[j * cells + i].push_back(static_cast<int>(s));
  }
  std::vector<int> nearest(px.size());
  for (size_t p = 0; p < px.size(); ++p) {
    auto [ci, cj] = cell_of(px[p], py[p]);
    double best = INFINITY;
    int found = -1;
    for (int ring = 0; ring <= cells; ++ring) {  // grow the search until no closer seed can exist
      for (int j = cj - ring; j <= cj + ring; ++j)
        for (int i = ci - ring; i <= ci + ring; ++i) {
          if (i < 0 || j < 0 || i >= cells || j >= cells) continue;
          if (std::max(std::abs(i - ci), std::abs(j - cj)) != ring) continue;
          for (int s : bucket[j * cells + i]) {
            const double d = std::hypot(sx[s] - px[p], sy[s] - py[p]);
            if (d < best) best = d, found = s;
          }
        }
      if (found >= 0 && best <= ring * std::min(cw, ch)) break;
    }
    nearest[p] = found;
  }
  return nearest;
}

// -mech_grains: the seed nearest each triangle's centroid, the seeds uniform in the bounding box.
std::vector<int> nearest_seed_grains(const ContinuumMesh& mesh, const GrainOptions& g, const std::vector<double>& cx,
                                     const std::vector<double>& cy, std::mt19937_64& random) {
  const auto [xmin, xmax] = std::minmax_element(mesh.vertex_x.begin(), mesh.vertex_x.end());
  const auto [ymin, ymax] = std::minmax_element(mesh.vertex_y.begin(), mesh.vertex_y.end());
  std::uniform_real_distribution<double> ux(*xmin, *xmax), uy(*ymin, *ymax);
  std::vector<double> sx(g.count), sy(g.count);
  for (int s = 0; s < g.count; ++s) sx[s] = ux(random), sy[s] = uy(random);
  return nearest_seed(cx, cy, sx, sy, *xmin, *ymin, *xmax - *xmin, *ymax - *ymin);
}
}  // namespace

GrainSample make_grains(const ContinuumMesh& mesh, const MechOptions& options) {
  const GrainOptions& g = options.grains;
  const int n = mesh.triangle_count();
  std::vector<double> cx(n), cy(n), area(n);
  for (int t = 0; t < n; ++t) {
    const int* v = &mesh.triangle_vertices[3 * t];
    cx[t] = (mesh.vertex_x[v[0]] + mesh.vertex_x[v[1]] + mesh.vertex_x[v[2]]) / 3.0;
    cy[t] = (mesh.vertex_y[v[0]] + mesh.vertex_y[v[1]] + mesh.vertex_y[v[2]]) / 3.0;
    area[t] = 0.5 * ((mesh.vertex_x[v[1]] - mesh.vertex_x[v[0]]) * (mesh.vertex_y[v[2]] - mesh.vertex_y[v[0]]) -
                     (mesh.vertex_y[v[1]] - mesh.vertex_y[v[0]]) * (mesh.vertex_x[v[2]] - mesh.vertex_x[v[0]]));
  }
  std::mt19937_64 random(static_cast<unsigned long>(g.seed));
  GrainSample sample;
  const bool conforming = mesh.grain_count > 0;  // the mesh's own (-mesh_grains); -1 outside their surface
  const int grains = conforming ? mesh.grain_count : g.count;
  sample.triangle_grain = conforming ? mesh.triangle_grain : nearest_seed_grains(mesh, g, cx, cy, random);
  std::vector<double> grain_area(grains, 0.0);
  double total = 0.0;
  for (int t = 0; t < n; ++t)
    if (sample.triangle_grain[t] >= 0) grain_area[sample.triangle_grain[t]] += area[t], total += area[t];
  std::vector<int> order(grains);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), random);
  sample.mineral_area.assign(g.minerals.size(), 0.0);
  std::vector<int> grain_mineral(grains, 0);
  for (int grain : order) {
    size_t most_missing = 0;
    for (size_t k = 1; k < g.minerals.size(); ++k)
      if (g.fractions[k] * total - sample.mineral_area[k] >
          g.fractions[most_missing] * total - sample.mineral_area[most_missing])
        most_missing = k;
    grain_mineral[grain] = static_cast<int>(most_missing);
    sample.mineral_area[most_missing] += grain_area[grain];
  }
  std::vector<int> mineral_material(g.minerals.size());
  for (size_t k = 0; k < g.minerals.size(); ++k) mineral_material[k] = material_index(options, g.minerals[k]);
  sample.triangle_material.assign(n, -1);
  for (int t = 0; t < n; ++t)
    if (sample.triangle_grain[t] >= 0) sample.triangle_material[t] = mineral_material[grain_mineral[sample.triangle_grain[t]]];
  return sample;
}

std::vector<double> weibull_factors(int count, double modulus, unsigned long seed) {
  std::mt19937_64 random(seed);
  std::weibull_distribution<double> weibull(modulus, 1.0 / std::tgamma(1.0 + 1.0 / modulus));  // mean 1
  std::vector<double> factors(count);
  for (double& f : factors) f = weibull(random);
  return factors;
}

double bedding_factor(double edge_angle, double bedding_angle, double ratio) {
  double relative = std::fmod(std::abs(edge_angle - bedding_angle), M_PI);  // in [0, pi)
  if (relative > M_PI / 2) relative = M_PI - relative;                    // in [0, pi/2]
  return ratio + (1.0 - ratio) * relative / (M_PI / 2);
}

void validate_heterogeneity(const MechOptions& o) {
  const GrainOptions& g = o.grains;
  if (g.count < 0) throw InputError("option -mech_grains = " + std::to_string(g.count) + " must be >= 0");
  if (g.count > 0 && g.minerals.empty())
    throw InputError("option -mech_grains needs -mech_grain_minerals (a comma list)");
  if (!g.minerals.empty()) {  // -mech_grains' or the mesh's (-mesh_grains)
    if (g.fractions.size() != g.minerals.size())
      throw InputError("option -mech_grain_fractions: give one area fraction per mineral (" +
                       std::to_string(g.minerals.size()) + "), got " + std::to_string(g.fractions.size()));
    double sum = 0;
    for (double f : g.fractions) {
      require_range("mech_grain_fractions", f, 0.0, 1.0, true, true, "");
      sum += f;
    }
    if (std::abs(sum - 1.0) > 1e-6)
      throw InputError("option -mech_grain_fractions: the fractions sum to " + format_number(sum) + ", not 1");
  }
  if (o.weibull_modulus != 0.0) require_range("mech_weibull_modulus", o.weibull_modulus, 1.0, 100.0, true, true, "");
  require_range("mech_bedding_strength_ratio", o.bedding_ratio, 0.0, 1.0, false, true, "");
  std::vector<std::pair<std::string, const PairStrength*>> interfaces;
  for (const PairStrength& p : o.pairs) interfaces.emplace_back("mech_pair_" + p.first + "_" + p.second + "_", &p);
  for (const PairStrength& c : o.curve_strengths) interfaces.emplace_back("mech_curve_" + c.first + "_", &c);
  for (const auto& [prefix, pointer] : interfaces) {
    const PairStrength& p = *pointer;
    for (auto [name, value] : {std::pair{"tensile_strength", p.tensile_strength}, {"cohesion", p.cohesion},
                               {"fracture_energy_mode1", p.fracture_energy_mode1},
                               {"fracture_energy_mode2", p.fracture_energy_mode2}})
      if (!std::isnan(value)) require_positive((prefix + name).c_str(), value, "SI");
    for (auto [name, value] : {std::pair{"friction_angle", p.friction_angle},
                               {"residual_friction_angle", p.residual_friction_angle}})
      if (!std::isnan(value)) require_range((prefix + name).c_str(), value, 0.0, 90.0, true, false, "degrees");
    if (!std::isnan(p.residual_cohesion))
      require_nonnegative((prefix + "residual_cohesion").c_str(), p.residual_cohesion, "Pa");
  }
}

void check_grain_source(const MechOptions& options, const ContinuumMesh& mesh) {
  if (mesh.grain_count > 0 && options.grains.count > 0)
    throw InputError("option -mech_grains = " + std::to_string(options.grains.count) + ": the mesh has " +
                     std::to_string(mesh.grain_count) + " conforming grains (-mesh_grains); give one of the two");
  if (mesh.grain_count > 0 && options.grains.minerals.empty())
    throw InputError("option -mesh_grains: the grains need their minerals, -mech_grain_minerals and "
                     "-mech_grain_fractions");
}

}  // namespace hydrofrac
