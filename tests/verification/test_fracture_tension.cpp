// Uniaxial tension of a bar with the FDEM crack law: the peak stress is ft (within 10 %), the bar
// breaks in tension across its width, and the energy balance closes with the fracture term.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hydrofrac/mech/heterogeneity.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
constexpr double kE = 30e9, kFt = 5e6, kLength = 0.1, kHeight = 0.04, kSize = 0.004;

MechOptions fracture_options() {
  MechOptions o = test::elastic_options(kE, 0.25, 2500.0);
  test::enable_fracture(o, {kFt, 10e6, 30, 30, 50.0, 500.0});
  o.damping_critical = 0.02;
  return o;
}
struct TensionRun {
  double peak = 0.0;
  std::vector<int> broken;  // crack elements broken at the end
};

// Pulls the bar (curves left, right, bottom; bottom on rollers) until it has broken.
TensionRun pull(const ContinuumMesh& mesh, const FdemTopology& topology, MechOptions o, const std::string& left,
                const std::string& right) {
  test::add_bc(o, mesh, left, "fixed_x");
  test::add_bc(o, mesh, "bottom", "fixed_y");
  test::add_bc(o, mesh, right, "velocity_x 0.02 ramp 1e-4");
  FdemSolver solver(PETSC_COMM_SELF, mesh, topology, o);
  TensionRun run;
  double separated_at = INFINITY;  // then pull 0.2 ms more so that the crack opens fully
  while (solver.time() < std::min(2e-3, separated_at + 2e-4)) {
    solver.step();
    double rx, ry;
    solver.boundary_reaction(0, rx, ry);
    run.peak = std::max(run.peak, -rx / kHeight);
    if (solver.broken_count() > 0 && -rx / kHeight < 0.05 * run.peak) separated_at = std::min(separated_at, solver.time());
  }
  for (int c = 0; c < topology.crack_count(); ++c)
    if (solver.crack_state(c) == CrackState::Broken) run.broken.push_back(c);
  return run;
}

double edge_angle(const ContinuumMesh& mesh, const FdemTopology& topology, int c) {
  const int e = topology.crack_edge[c], a = mesh.edge_vertices[2 * e], b = mesh.edge_vertices[2 * e + 1];
  return std::atan2(mesh.vertex_y[b] - mesh.vertex_y[a], mesh.vertex_x[b] - mesh.vertex_x[a]);
}
}  // namespace

// Bedding (Abuaisha et al. 2015, Fig. 9): strength and G scale linearly from `ratio` (parallel) to 1
// (perpendicular). A tensile crack across the bar is weak when the bedding runs across it.
TEST(FractureTension, BeddingChangesThePeakByTheLinearLaw) {
  ContinuumMesh mesh = test::rectangle(kLength, kHeight, kSize);
  FdemTopology topology = build_fdem_topology(mesh);
  const double ratio = 0.5;
  double peaks[2];
  for (int k = 0; k < 2; ++k) {
    const double bedding = k == 0 ? 0.0 : 90.0;  // along the pull, then across it
    MechOptions o = fracture_options();
    o.bedding_on = true;
    o.bedding_angle = bedding;
    o.bedding_ratio = ratio;
    TensionRun run = pull(mesh, topology, o, "left", "right");
    double factor = 0, length = 0;
    for (int c : run.broken) {
      const int e = topology.crack_edge[c], a = mesh.edge_vertices[2 * e], b = mesh.edge_vertices[2 * e + 1];
      const double l = std::hypot(mesh.vertex_x[b] - mesh.vertex_x[a], mesh.vertex_y[b] - mesh.vertex_y[a]);
      factor += l * bedding_factor(edge_angle(mesh, topology, c), bedding * M_PI / 180, ratio);
      length += l;
    }
    factor /= length;
    peaks[k] = run.peak;
    const double error = std::abs(run.peak - factor * kFt) / (factor * kFt);
    std::printf("bedding %2.0f deg: peak %.4e Pa; the broken elements' mean factor %.3f predicts %.4e Pa: error %.3f "
                "(tolerance 0.10)\n", bedding, run.peak, factor, factor * kFt, error);
    EXPECT_LT(error, 0.10);
  }
  std::printf("peak across / along the bedding: %.3f (linear law with ratio %.1f: weaker across)\n", peaks[1] / peaks[0],
              ratio);
  EXPECT_LT(peaks[1], 0.8 * peaks[0]);
}

const char* kTwoRocks = R"(
Point(1) = {0, 0, 0}; Point(2) = {0.05, 0, 0}; Point(3) = {0.1, 0, 0};
Point(4) = {0.1, 0.04, 0}; Point(5) = {0.05, 0.04, 0}; Point(6) = {0, 0.04, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6}; Line(6) = {6, 1};
Line(7) = {2, 5};
Curve Loop(1) = {1, 7, 5, 6}; Plane Surface(1) = {1};
Curve Loop(2) = {2, 3, 4, -7}; Plane Surface(2) = {2};
Physical Curve("bottom") = {1, 2}; Physical Curve("right") = {3}; Physical Curve("left") = {6};
Physical Curve("top") = {4, 5};
Physical Surface("sandstone") = {1}; Physical Surface("shale") = {2}; Physical Curve("plane") = {7};
)";

int on_plane(const ContinuumMesh& mesh, const FdemTopology& topology, const std::vector<int>& broken) {
  int count = 0;
  for (int c : broken) {
    const int e = topology.crack_edge[c];
    count += std::abs(mesh.vertex_x[mesh.edge_vertices[2 * e]] - 0.05) < 1e-9 &&
             std::abs(mesh.vertex_x[mesh.edge_vertices[2 * e + 1]] - 0.05) < 1e-9;
  }
  return count;
}

// The interface between two materials takes its own strength (-mech_pair_<a>_<b>_...).
TEST(FractureTension, InterfaceBreaksAtItsPairStrength) {
  ContinuumMesh mesh = test::mesh_from_geo(kTwoRocks, kSize, "two_rocks");
  FdemTopology topology = build_fdem_topology(mesh);
  MechOptions o = fracture_options();
  for (const char* name : {"sandstone", "shale"}) {
    Material m = o.materials[0];
    m.region = name;
    o.materials.push_back(m);
  }
  PairStrength weak_contact{"sandstone", "shale"};
  weak_contact.tensile_strength = 0.5 * kFt;
  weak_contact.fracture_energy_mode1 = 25.0;
  o.pairs.push_back(weak_contact);
  o.preexisting_joints = false;  // the curve between the rocks is bonded here: only the pair strength acts
  TensionRun run = pull(mesh, topology, o, "left", "right");
  const int on_interface = on_plane(mesh, topology, run.broken);
  const double error = std::abs(run.peak - 0.5 * kFt) / (0.5 * kFt);
  std::printf("weak interface: peak %.4e Pa vs its ft %.4e Pa, error %.3f (tolerance 0.10); %d of %zu broken elements "
              "on the interface\n", run.peak, 0.5 * kFt, error, on_interface, run.broken.size());
  EXPECT_LT(error, 0.10);
  EXPECT_EQ(on_interface, static_cast<int>(run.broken.size()));
}

// An embedded curve is a frictional joint from the start (no tension), or, given its own strength
// (-mech_curve_<name>_...), a weak plane that breaks at that strength.
TEST(FractureTension, EmbeddedCurveIsAJointOrAWeakPlane) {
  ContinuumMesh mesh = test::mesh_from_geo(kTwoRocks, kSize, "two_rocks");
  FdemTopology topology = build_fdem_topology(mesh);
  MechOptions joint = fracture_options();
  TensionRun open = pull(mesh, topology, joint, "left", "right");
  MechOptions weak = fracture_options();
  PairStrength plane{"plane", ""};
  plane.tensile_strength = 0.4 * kFt;
  plane.fracture_energy_mode1 = 20.0;
  weak.curve_strengths.push_back(plane);
  resolve_mech_options(weak, mesh);
  TensionRun broken = pull(mesh, topology, weak, "left", "right");
  const double error = std::abs(broken.peak - 0.4 * kFt) / (0.4 * kFt);
  std::printf("embedded curve as a joint: peak %.3e Pa (%.1e of ft, tolerance 0.05); as a weak plane: peak %.4e Pa vs "
              "its ft %.4e Pa, error %.3f (tolerance 0.10), %d of %zu broken elements on it\n", open.peak,
              open.peak / kFt, broken.peak, 0.4 * kFt, error, on_plane(mesh, topology, broken.broken),
              broken.broken.size());
  EXPECT_LT(open.peak, 0.05 * kFt);
  EXPECT_LT(error, 0.10);
  EXPECT_EQ(on_plane(mesh, topology, broken.broken), static_cast<int>(broken.broken.size()));
}

TEST(FractureTension, PeakStressIsTensileStrength) {
  ContinuumMesh mesh = test::rectangle(kLength, kHeight, kSize);
  FdemTopology topology = build_fdem_topology(mesh);
  MechOptions o = fracture_options();
  o.residual_aperture = 1e-5;
  test::add_bc(o, mesh, "left", "fixed_x");
  test::add_bc(o, mesh, "bottom", "fixed_y");
  test::add_bc(o, mesh, "right", "velocity_x 0.02 ramp 1e-4");
  FdemSolver solver(PETSC_COMM_SELF, mesh, topology, o);
  double short_zone, long_zone;
  solver.process_zone(mesh.mean_edge_length(), short_zone, long_zone);
  std::printf("process zone %.4f m (long crack), %.1f elements across it\n", long_zone, long_zone / mesh.mean_edge_length());
  double peak = 0.0, worst_balance = 0.0;
  while (solver.time() < 2e-3) {
    solver.step();
    double rx, ry;
    solver.boundary_reaction(0, rx, ry);
    peak = std::max(peak, -rx / kHeight);
    if (solver.energy_evaluated() && solver.energies().external_work > 1e-3)
      worst_balance = std::max(worst_balance, std::abs(solver.energies().balance_error));
    if (solver.broken_count() > 0 && -rx / kHeight < 0.05 * peak) break;
  }
  const EnergyTerms& e = solver.energies();
  std::printf("uniaxial tension: peak stress %.4e Pa, ft %.4e Pa, error %.3f (tolerance 0.10)\n", peak, kFt,
              std::abs(peak - kFt) / kFt);
  std::printf("broken: %ld elements, length %.4f m tensile, %.4f m shear, %.4f m mixed (bar height %.3f m)\n",
              solver.broken_count(), solver.broken_length(0), solver.broken_length(1), solver.broken_length(2), kHeight);
  std::printf("energy: work %.4e, elastic %.4e, kinetic %.4e, damping %.4e, fracture %.4e J/m; worst balance error %.2e "
              "(tolerance 0.02)\n", e.external_work, e.elastic, e.kinetic, e.damping_dissipation, e.fracture_dissipation,
              worst_balance);
  EXPECT_LT(std::abs(peak - kFt) / kFt, 0.10);
  EXPECT_GT(solver.broken_count(), 0);
  EXPECT_GE(solver.broken_length(0) + solver.broken_length(2), kHeight);
  EXPECT_LT(worst_balance, 0.02);
  // Hydraulic apertures: opening + residual on broken elements, zero on intact rock.
  double worst_aperture = 0.0, intact_aperture = 0.0;
  for (int c = 0; c < topology.crack_count(); ++c) {
    double opening, slip;
    solver.crack_opening_slip(c, opening, slip);
    if (solver.crack_state(c) == CrackState::Broken)
      worst_aperture = std::max(worst_aperture, std::abs(solver.crack_aperture(c) - (std::max(opening, 0.0) + 1e-5)));
    else if (solver.crack_state(c) == CrackState::Intact)
      intact_aperture = std::max(intact_aperture, solver.crack_aperture(c));
  }
  std::printf("apertures: broken elements within %.1e m of opening + residual, intact ones %.1e m (tolerance 0)\n",
              worst_aperture, intact_aperture);
  EXPECT_EQ(worst_aperture, 0.0);
  EXPECT_EQ(intact_aperture, 0.0);
}
