// The explicit FDEM stepped on the ranks' pieces with their shares (the halo exchange, the booked
// energies, the global stable step) against the same run on one piece (issue 19 items 1 and 5):
// every node within 1e-10 of the displacement scale, the same step, the energies within round-off.
// Run it on two ranks (verification.fdem_halo_2ranks); on one rank the piece is the whole mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hydrofrac/mech/decomposition.hpp"
#include "hydrofrac/mech/options.hpp"
#include "hydrofrac/mesh/topology.hpp"
#include "test_support.hpp"

using namespace hydrofrac;

namespace {
MechOptions elastic_block(const ContinuumMesh& mesh, bool fracturing) {
  MechOptions o;
  Material rock;
  rock.youngs_modulus = 30e9, rock.poisson_ratio = 0.25, rock.density = 2500.0;
  rock.tensile_strength = 5e6, rock.cohesion = 20e6;
  rock.fracture_energy_mode1 = 50.0, rock.fracture_energy_mode2 = 500.0;
  o.materials = {rock};
  o.fracturing = fracturing;
  o.softening.prepare();
  o.boundary_conditions.push_back(parse_boundary_condition("left", "fixed", mesh));
  return o;
}

// Bending and stretching away from the fixed left side: the FDEM copies of a vertex start together.
void start_moving(NodeState& nodes, double speed) {
  for (size_t i = 0; i < nodes.vx.size(); ++i) {
    const double x = nodes.ref_x[i], y = nodes.ref_y[i];
    nodes.vx[i] = speed * x * (y - 0.25), nodes.vy[i] = speed * x * x;
  }
}

// A fluid pressure on the crack elements whose midpoints lie within 3 cm of the block's mid-height
// between x = 0.3 and 0.7 m, found by position: on a piece every copy it holds (a crack element
// between ranks is loaded on both sides). Equal end pressures, so either side may be A.
void load_cracks(FdemSolver& solver, const ContinuumMesh& mesh, const FdemTopology& topology, double pressure) {
  std::vector<int> cracks;
  for (int c = 0; c < topology.crack_count(); ++c) {
    const int a = mesh.edge_vertices[2 * topology.crack_edge[c]], b = mesh.edge_vertices[2 * topology.crack_edge[c] + 1];
    const double x = 0.5 * (mesh.vertex_x[a] + mesh.vertex_x[b]), y = 0.5 * (mesh.vertex_y[a] + mesh.vertex_y[b]);
    if (std::abs(y - 0.25) < 0.03 && x > 0.3 && x < 0.7) cracks.push_back(c);
  }
  solver.set_crack_pressure(cracks, std::vector<double>(2 * cracks.size(), pressure));
}

// The largest distance between the pieces' owned nodes and the one-piece run's, over the largest
// displacement of that run; the step (one global Lanczos estimate) and the energies (each rank's
// booked part, reduced) against the one piece's. pressure: on some crack elements (load_cracks), Pa.
void compare(const char* name, double speed, bool fracturing, long steps, double pressure = 0.0) {
  int rank = 0, size = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  const ContinuumMesh mesh = test::rectangle(1.0, 0.5, 0.04);
  const FdemTopology whole_topology = build_fdem_topology(mesh);
  FdemSolver whole(PETSC_COMM_SELF, mesh, whole_topology, elastic_block(mesh, fracturing));
  start_moving(whole.nodes_mutable(), speed);

  const DecomposedFdem decomposed(PETSC_COMM_WORLD, mesh, whole_topology);
  const FdemPiece& piece = decomposed.piece();
  FdemSolver local(PETSC_COMM_WORLD, piece.mesh, decomposed.topology(), elastic_block(piece.mesh, fracturing),
                   &decomposed.share());
  EXPECT_EQ(local.dt(), whole.dt()) << "the pieces' Lanczos estimate differs from the whole mesh's";
  start_moving(local.nodes_mutable(), speed);
  if (pressure > 0.0) {
    load_cracks(whole, mesh, whole_topology, pressure);
    load_cracks(local, piece.mesh, decomposed.topology(), pressure);
  }
  for (long s = 0; s < steps; ++s) {
    if (s + 1 == steps) whole.request_energy(), local.request_energy();
    whole.step();
    local.step();  // exchanges the ghosts itself
  }
  double largest = 0.0, worst = 0.0;
  const NodeState &w = whole.nodes(), &l = local.nodes();
  for (size_t i = 0; i < w.x.size(); ++i)
    largest = std::max(largest, std::hypot(w.x[i] - w.ref_x[i], w.y[i] - w.ref_y[i]));
  for (size_t t = 0; t < piece.global_triangle.size(); ++t) {
    if (!piece.owned[t]) continue;
    for (int k = 0; k < 3; ++k) {
      const size_t i = 3 * t + k, g = 3 * static_cast<size_t>(piece.global_triangle[t]) + k;
      worst = std::max(worst, std::hypot(l.x[i] - w.x[g], l.y[i] - w.y[g]));
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  const EnergyTerms &ew = whole.energies(), &el = local.energies();
  const double input = std::max(std::abs(ew.external_work), ew.kinetic + ew.elastic);
  const double energy_error =
      std::max({std::abs(ew.kinetic - el.kinetic), std::abs(ew.elastic - el.elastic),
                std::abs(ew.damping_dissipation - el.damping_dissipation),
                std::abs(ew.fracture_dissipation - el.fracture_dissipation), std::abs(ew.external_work - el.external_work),
                std::abs(ew.fluid_work - el.fluid_work)}) /
      input;
  const long broken = fracturing ? whole.broken_count() : 0, broken_pieces = fracturing ? local.broken_count() : 0;
  const HaloExchange& halo = decomposed.halo();
  PetscPrintf(PETSC_COMM_WORLD,
              "%s on %d ranks, %ld steps: largest displacement %.3e m, worst node %.2e of it (tolerance 1e-10), "
              "energies %.2e of the largest (1e-12; fluid work %.4e J/m), balance error %.3e / %.3e; %ld ghost nodes "
              "on rank 0 (%.0f bytes an exchange), broken %ld / %ld\n",
              name, size, steps, largest, worst / largest, energy_error, ew.fluid_work, ew.balance_error, el.balance_error,
              halo.ghost_nodes(), halo.bytes_per_exchange(), broken, broken_pieces);
  EXPECT_LT(worst / largest, 1e-10);
  EXPECT_LT(energy_error, 1e-12);  // the same terms summed in another order: round-off
  EXPECT_EQ(broken, broken_pieces);
}
}  // namespace

TEST(FdemHalo, ElasticBlockMatchesOnePiece) { compare("elastic block", 0.01, false, 400); }

TEST(FdemHalo, BreakingBlockMatchesOnePiece) { compare("breaking block", 20.0, true, 400); }

// Fluid loads on a piece (the coupled runs' crack pressures): each rank books its own nodes' work.
TEST(FdemHalo, PressurisedCracksMatchOnePiece) { compare("pressurised block", 0.01, true, 400, 20e6); }
