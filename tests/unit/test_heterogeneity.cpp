// Grain-based minerals, Weibull strength scatter and the bedding law, as functions of their seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>

#include "hydrofrac/mech/heterogeneity.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
MechOptions granite(unsigned seed) {
  MechOptions o = test::elastic_options(50e9, 0.25, 2650.0);
  for (const char* mineral : {"biotite", "quartz", "feldspar"}) {
    Material m = o.materials[0];
    m.region = mineral;
    o.materials.push_back(m);
  }
  o.grains.count = 2000;
  o.grains.minerals = {"biotite", "quartz", "feldspar"};
  o.grains.fractions = {0.10, 0.35, 0.55};
  o.grains.seed = seed;
  return o;
}
}  // namespace

TEST(Grains, MineralFractionsAndSeed) {
  ContinuumMesh mesh = test::rectangle(0.075, 0.075, 0.0012);
  GrainSample a = make_grains(mesh, granite(7)), b = make_grains(mesh, granite(7)), c = make_grains(mesh, granite(8));
  const double total = std::accumulate(a.mineral_area.begin(), a.mineral_area.end(), 0.0);
  const double targets[3] = {0.10, 0.35, 0.55};
  double worst = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double fraction = a.mineral_area[k] / total;
    std::printf("mineral %d: area fraction %.4f (target %.2f)\n", k, fraction, targets[k]);
    worst = std::max(worst, std::abs(fraction - targets[k]));
  }
  std::set<int> grains(a.triangle_grain.begin(), a.triangle_grain.end());
  int differ = 0;
  for (size_t t = 0; t < a.triangle_material.size(); ++t) differ += a.triangle_material[t] != c.triangle_material[t];
  std::printf("%d triangles in %zu non-empty grains; worst fraction error %.4f (tolerance 0.02); same seed identical: "
              "%s; another seed changes %d triangles\n", mesh.triangle_count(), grains.size(), worst,
              a.triangle_material == b.triangle_material ? "yes" : "no", differ);
  EXPECT_LT(worst, 0.02);
  EXPECT_GT(grains.size(), 1800u);
  EXPECT_EQ(a.triangle_material, b.triangle_material);
  EXPECT_EQ(a.triangle_grain, b.triangle_grain);
  EXPECT_GT(differ, mesh.triangle_count() / 10);
}

TEST(Weibull, MeanOneAndTheScatterOfItsModulus) {
  for (double m : {3.0, 10.0}) {
    std::vector<double> f = weibull_factors(200000, m, 42);
    const double mean = std::accumulate(f.begin(), f.end(), 0.0) / f.size();
    double variance = 0;
    for (double v : f) variance += (v - mean) * (v - mean) / f.size();
    const double cv = std::sqrt(variance) / mean;
    const double expected_cv = std::sqrt(std::tgamma(1 + 2 / m) / std::pow(std::tgamma(1 + 1 / m), 2) - 1);
    std::printf("Weibull m = %.0f: mean %.4f (tolerance 0.01 of 1), CV %.4f vs %.4f (tolerance 0.02 relative)\n", m,
                mean, cv, expected_cv);
    EXPECT_NEAR(mean, 1.0, 0.01);
    EXPECT_NEAR(cv / expected_cv, 1.0, 0.02);
    EXPECT_EQ(f, weibull_factors(200000, m, 42));
  }
}

TEST(Bedding, LinearInTheAngle) {
  const double r = 0.4, bedding = 30 * M_PI / 180;
  const double parallel = bedding_factor(bedding + M_PI, bedding, r);  // direction does not matter
  const double perpendicular = bedding_factor(bedding - M_PI / 2, bedding, r);
  const double half = bedding_factor(bedding + M_PI / 4, bedding, r);
  std::printf("bedding factor: parallel %.6f (%.1f), perpendicular %.6f (1), 45 deg %.6f (%.2f)\n", parallel, r,
              perpendicular, half, 0.5 * (1 + r));
  EXPECT_NEAR(parallel, r, 1e-12);
  EXPECT_NEAR(perpendicular, 1.0, 1e-12);
  EXPECT_NEAR(half, 0.5 * (1 + r), 1e-12);
}
