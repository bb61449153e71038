// Ghassemi et al. (2008) leak-off problem (Abuaisha et al. 2015, §7.7.2.2): lubrication flow in a 1000 m fracture
// between an injection well (x = 0) and an extraction well at p = 0 (x = L).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <functional>

#include "hydrofrac/flow/solver.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kLength = 1000.0, kRate = 1e-4, kAperture = 1e-3, kViscosity = 1e-3;
constexpr double kDiffusivity = 2.2e-5, kPoisson = 0.185, kShear = 27.5e9;
const double kSixMonths = 0.5 * 365.25 * 86400.0;
const double kP0 = 12.0 * kViscosity * kLength * kRate / std::pow(kAperture, 3);  // 1.2 MPa

std::string number(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// The fracture from (0, 0) to (L, 0) in n equal segments, inside a coarse block (the matrix is not solved).
ContinuumMesh fracture_mesh(int segments) {
  const std::string geo =
      "L = 1000; n = " + std::to_string(segments) + ";\n"
      "Point(1) = {-200, -200, 0}; Point(2) = {1200, -200, 0}; Point(3) = {1200, 200, 0}; Point(4) = {-200, 200, 0};\n"
      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
      "Point(5) = {0, 0, 0}; Point(6) = {L, 0, 0}; Line(5) = {5, 6};\n"
      "Transfinite Curve{5} = n + 1;\n"
      "Curve{5} In Surface{1};\n"
      "Physical Curve(\"fracture\") = {5}; Physical Point(\"injection\") = {5}; Physical Point(\"extraction\") = {6};\n"
      "Physical Curve(\"outer\") = {1, 2, 3, 4}; Physical Surface(\"rock\") = {1};\n";
  return test::mesh_from_geo(geo, 200.0, "ghassemi");
}

FlowOptions lubrication_options(double leakoff_fraction, const std::string& aperture, const ContinuumMesh& mesh) {
  FlowOptions o;
  o.viscosity = kViscosity;
  o.fracture_curves = {"fracture"};
  o.aperture = Expression::parse(aperture, "-flow_aperture");
  if (leakoff_fraction > 0.0) {
    o.leakoff = Leakoff::Uniform;
    o.leakoff_rate = leakoff_fraction * kRate / (2.0 * kLength);
  }
  FlowWell injection;
  injection.name = "injection";
  injection.schedule_time = {0.0};
  injection.schedule_rate = {kRate};
  FlowWell extraction;
  extraction.name = "extraction";
  extraction.kind = FlowWell::Kind::Pressure;
  extraction.pressure = Expression::parse("0", "-flow_well_extraction");
  o.wells = {injection, extraction};
  o.dt = kSixMonths;
  resolve_flow_options(o, mesh);
  return o;
}

// Pressure along the fracture after one step to six months: x -> p.
std::vector<std::pair<double, double>> fracture_profile(const ContinuumMesh& mesh, const FlowSolver& flow) {
  std::vector<std::pair<double, double>> profile;
  for (int v = 0; v < mesh.vertex_count(); ++v)
    if (flow.in_solve(v)) profile.emplace_back(mesh.vertex_x[v], flow.vertex_pressure(v));
  std::sort(profile.begin(), profile.end());
  return profile;
}

double constant_aperture_pressure(double xi, double m) { return kP0 * (1.0 - xi) * (1.0 - 0.5 * m * (1.0 + xi)); }

// Composite Simpson on [a, b] with n (even) intervals.
double simpson(const std::function<double(double)>& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}
}  // namespace

TEST(GhassemiLubrication, UniformLeakoffConstantApertureIsExact) {
  for (double m : {0.0, 0.25, 0.5}) {
    ContinuumMesh mesh = fracture_mesh(10);
    FlowSolver flow(PETSC_COMM_WORLD, mesh, lubrication_options(m, number(kAperture), mesh), kSixMonths);
    flow.step();
    ASSERT_TRUE(flow.finished());
    double worst = 0.0;
    std::printf("m = %.2f   x/L   p/p0 (hydrofrac)   p/p0 (closed form)\n", m);
    for (const auto& [x, p] : fracture_profile(mesh, flow)) {
      const double xi = x / kLength, exact = constant_aperture_pressure(xi, m);
      worst = std::max(worst, std::abs(p - exact) / kP0);
      std::printf("         %.1f   %.10f       %.10f\n", xi, p / kP0, exact / kP0);
    }
    std::printf("m = %.2f: max |p - p_exact| / p0 = %.3e (tolerance 1e-8); mass balance error %.2e\n", m, worst,
                flow.volumes().balance_error);
    EXPECT_LT(worst, 1e-8);
    EXPECT_LT(flow.volumes().balance_error, 1e-9);
  }
}

// The poroelastic closure of Eq. 7.42 prescribed as the aperture. The scheme also carries the fluid
// squeezed out by the closure over the step (dw/dt = (w(t) - w0)/t in one step); the reference
// includes it, and the check against the quasi-steady Ghassemi integral (which drops it) is printed and
// asserted at the finest mesh.
TEST(GhassemiLubrication, PoroelasticApertureConvergesAtSecondOrder) {
  const double m = 0.5, t = kSixMonths;
  const double leak = m * kRate / (2.0 * kLength);
  const double k1 = 12.0 * kViscosity * leak / std::pow(kAperture, 3);
  const double eta = (1.0 - 2.0 * kPoisson) / (2.0 * (1.0 - kPoisson));  // kappa = 1
  const double closure = 2.0 * eta * k1 / kShear * std::sqrt(kDiffusivity * t / M_PI);  // w0 - w = closure (L^2 - x^2)
  const std::string aperture = number(kAperture) + " - " + number(2.0 * eta * k1 / kShear) + "*sqrt(" +
                               number(kDiffusivity) + "*t/pi)*(" + number(kLength * kLength) + " - x^2)";
  auto w = [&](double x) { return kAperture - closure * (kLength * kLength - x * x); };
  std::printf("closure at x = 0 after 6 months: %.4f %% of w0 (w/w0 = %.4f)\n",
              100.0 * closure * kLength * kLength / kAperture, w(0.0) / kAperture);
  auto flux = [&](double s) {  // injected, minus leak-off, plus what the closure squeezed out over the step
    return kRate - 2.0 * leak * s + closure / t * (kLength * kLength * s - s * s * s / 3.0);
  };
  auto reference = [&](double x) {
    return simpson([&](double s) { return 12.0 * kViscosity * flux(s) / std::pow(w(s), 3); }, x, kLength, 2000);
  };
  auto ghassemi = [&](double x) {
    return simpson([&](double s) { return 12.0 * kViscosity * (kRate - 2.0 * leak * s) / std::pow(w(s), 3); }, x,
                   kLength, 2000);
  };
  std::vector<double> errors;
  double finest_ghassemi = 0.0;
  for (int segments : {10, 20, 40, 80}) {
    ContinuumMesh mesh = fracture_mesh(segments);
    FlowSolver flow(PETSC_COMM_WORLD, mesh, lubrication_options(m, aperture, mesh), t);
    flow.step();
    double worst = 0.0, worst_ghassemi = 0.0;
    const auto profile = fracture_profile(mesh, flow);
    for (const auto& [x, p] : profile) {
      worst = std::max(worst, std::abs(p - reference(x)) / kP0);
      worst_ghassemi = std::max(worst_ghassemi, std::abs(p - ghassemi(x)) / kP0);
    }
    errors.push_back(worst);
    finest_ghassemi = worst_ghassemi;
    std::printf("%3d segments: max error / p0 = %.3e (vs quasi-steady Ghassemi integral: %.3e); p(0)/p0 = %.5f "
                "(constant-w value %.4f); mass balance %.1e\n",
                segments, worst, worst_ghassemi, profile.front().second / kP0,
                constant_aperture_pressure(0.0, m) / kP0, flow.volumes().balance_error);
  }
  for (size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    std::printf("observed order %zu: %.3f (required >= 1.8)\n", k, order);
    EXPECT_GE(order, 1.8);
  }
  EXPECT_LT(errors.back(), 1e-3);
  EXPECT_LT(finest_ghassemi, 1e-3);
}
