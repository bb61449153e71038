// A shared well: perforations of one frictionless wellbore are one pressure unknown, so the rate
// splits between their fractures by conductance. Two fractures of one aperture from two perforations,
// 16 m and 8 m long, each ending at a pressure outlet p = 0: at steady state the cubic law gives the
// short one 2/3 of the rate and both perforations the pressure Q_A 12 mu L_A / w^3. In fixed shares
// (not shared) each takes half and the perforation pressures differ by a factor 2. With perforation
// friction dp = K q^2 the wellbore pressure p_w = R q + K q^2 on both branches (R = 12 mu L / w^3) and
// the split moves towards halves: the rates and p_w follow from that pair of equations.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <cmath>
#include <cstdio>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/flow/solver.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kAperture = 1e-4, kViscosity = 1e-3, kRate = 1e-5, kLongLength = 16.0, kShortLength = 8.0;

ContinuumMesh two_fractures() {
  const std::string geo =
      "Point(1) = {0, 0, 0}; Point(2) = {20, 0, 0}; Point(3) = {20, 10, 0}; Point(4) = {0, 10, 0};\n"
      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
      "Point(5) = {2, 3, 0}; Point(6) = {18, 3, 0}; Point(7) = {2, 7, 0}; Point(8) = {10, 7, 0};\n"
      "Line(5) = {5, 6}; Line(6) = {7, 8}; Curve{5, 6} In Surface{1};\n"
      "Physical Curve(\"fractures\") = {5, 6}; Physical Point(\"perforations\") = {5, 7};\n"
      "Physical Point(\"outlet_long\") = {6}; Physical Point(\"outlet_short\") = {8};\n"
      "Physical Curve(\"outer\") = {1, 2, 3, 4}; Physical Surface(\"rock\") = {1};\n";
  return test::mesh_from_geo(geo, 1.0, "two_fractures");
}

FlowWell outlet(const std::string& name) {
  FlowWell well;
  well.name = name;
  well.kind = FlowWell::Kind::Pressure;
  well.pressure = Expression::parse("0", "-flow_well_" + name);
  return well;
}

struct Split {
  double long_rate, short_rate, long_pressure, short_pressure, balance, well_pressure;
  std::vector<double> perforation_rates;
};

Split run(const ContinuumMesh& mesh, bool shared, double friction = 0.0) {
  FlowOptions o;
  o.viscosity = kViscosity;
  o.fluid_compressibility = 4.5e-10;
  o.fracture_curves = {"fractures"};
  o.aperture = Expression::parse("1e-4", "-flow_aperture");
  FlowWell perforations;
  perforations.name = "perforations";
  perforations.schedule_time = {0.0};
  perforations.schedule_rate = {kRate};
  perforations.shared = shared;
  perforations.perforation_friction = friction;
  o.wells = {perforations, outlet("outlet_long"), outlet("outlet_short")};
  o.dt = 100.0;
  resolve_flow_options(o, mesh);
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, 20 * o.dt);
  while (!flow.finished()) flow.step();
  std::vector<double> inflow;
  flow.vertex_inflow(inflow);
  auto at = [&](double x, double y) {
    for (int v = 0; v < mesh.vertex_count(); ++v)
      if (std::hypot(mesh.vertex_x[v] - x, mesh.vertex_y[v] - y) < 1e-9) return v;
    throw Error("no vertex at the point");
  };
  return {-inflow[at(18, 3)], -inflow[at(10, 7)], flow.vertex_pressure(at(2, 3)), flow.vertex_pressure(at(2, 7)),
          flow.volumes().balance_error, flow.injection_pressure(), flow.perforation_rates()};
}

// The long branch's rate with friction: R_L q + K q^2 = R_S (Q - q) + K (Q - q)^2, by bisection.
double long_rate_with_friction(double friction) {
  const double resistance_long = 12.0 * kViscosity * kLongLength / std::pow(kAperture, 3);
  const double resistance_short = 12.0 * kViscosity * kShortLength / std::pow(kAperture, 3);
  double low = 0.0, high = kRate;
  for (int k = 0; k < 200; ++k) {
    const double q = 0.5 * (low + high), rest = kRate - q;
    const double excess = resistance_long * q + friction * q * q - resistance_short * rest - friction * rest * rest;
    (excess > 0.0 ? high : low) = q;
  }
  return 0.5 * (low + high);
}
}  // namespace

TEST(SharedWell, RateSplitsByConductance) {
  const ContinuumMesh mesh = two_fractures();
  const Split split = run(mesh, true);
  const double long_share = (1.0 / kLongLength) / (1.0 / kLongLength + 1.0 / kShortLength);
  const double pressure = long_share * kRate * 12.0 * kViscosity * kLongLength / std::pow(kAperture, 3);
  const double share_error = std::abs(split.long_rate / kRate - long_share) / long_share;
  const double pressure_error = std::abs(split.long_pressure - pressure) / pressure;
  std::printf("shared: long fracture takes %.6f of the rate (exact %.6f, error %.2e), short %.6f; perforation "
              "pressures %.6e and %.6e Pa (exact %.6e, error %.2e); mass balance %.1e\n",
              split.long_rate / kRate, long_share, share_error, split.short_rate / kRate, split.long_pressure,
              split.short_pressure, pressure, pressure_error, split.balance);
  EXPECT_LT(share_error, 1e-3);
  EXPECT_LT(pressure_error, 1e-3);
  EXPECT_EQ(split.long_pressure, split.short_pressure);
  EXPECT_LT(std::abs(split.long_rate + split.short_rate - kRate) / kRate, 1e-3);
  EXPECT_LT(split.balance, 1e-9);

  const Split fixed = run(mesh, false);  // fixed shares: half each, the long one at twice the pressure
  std::printf("fixed shares: %.6f and %.6f of the rate; perforation pressures %.6e and %.6e Pa (ratio %.4f)\n",
              fixed.long_rate / kRate, fixed.short_rate / kRate, fixed.long_pressure, fixed.short_pressure,
              fixed.long_pressure / fixed.short_pressure);
  EXPECT_LT(std::abs(fixed.long_rate / kRate - 0.5), 1e-3);
  EXPECT_LT(std::abs(fixed.long_pressure / fixed.short_pressure - 2.0), 1e-3);
}

TEST(SharedWell, PerforationFrictionEvensTheSplit) {
  const ContinuumMesh mesh = two_fractures();
  constexpr double kFriction = 4e16;  // Pa s2/m4: 1 MPa at half the rate, as much as the long branch's drop
  const double long_rate = long_rate_with_friction(kFriction);
  const double well_pressure =
      12.0 * kViscosity * kLongLength / std::pow(kAperture, 3) * long_rate + kFriction * long_rate * long_rate;
  const Split split = run(mesh, true, kFriction);
  const double share_error = std::abs(split.long_rate - long_rate) / long_rate;
  const double pressure_error = std::abs(split.well_pressure - well_pressure) / well_pressure;
  const double reported_error = std::abs(split.perforation_rates.at(0) - split.long_rate) / split.long_rate;
  const double loss = split.well_pressure - split.long_pressure;
  const double law_error = std::abs(loss - kFriction * split.long_rate * split.long_rate) / loss;
  std::printf("friction %.1e Pa s2/m4: long fracture takes %.6f of the rate (exact %.6f, error %.2e; frictionless "
              "0.333333); wellbore %.6e Pa (exact %.6e, error %.2e); entry loss %.4e Pa against K q^2 (error %.2e); "
              "reported perforation rate error %.2e; mass balance %.1e\n",
              kFriction, split.long_rate / kRate, long_rate / kRate, share_error, split.well_pressure, well_pressure,
              pressure_error, loss, law_error, reported_error, split.balance);
  ASSERT_EQ(split.perforation_rates.size(), 2u);
  EXPECT_LT(share_error, 1e-3);
  EXPECT_LT(pressure_error, 1e-3);
  EXPECT_LT(law_error, 1e-3);
  EXPECT_LT(reported_error, 1e-3);
  EXPECT_LT(std::abs(split.perforation_rates[0] + split.perforation_rates[1] - kRate) / kRate, 1e-12);
  EXPECT_GT(split.long_rate / kRate, 0.34);  // friction moves the split towards halves
  EXPECT_LT(split.balance, 1e-9);
}
