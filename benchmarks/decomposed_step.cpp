// The explicit FDEM step on the ranks' pieces (mech/decomposition.hpp) against one rank: run it with
// mpiexec -n 1 and -n 2 on the same .msh. Each rank steps its triangles and exchanges the ghost nodes
// every step; reports the whole mesh's triangle-steps per second (the slowest rank's
// time), the ghost nodes and bytes an exchange, and the exchange's share of the step (issue 19 item 6).
#include <petscsys.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/mech/decomposition.hpp"
#include "hydrofrac/mech/options.hpp"
#include "hydrofrac/mesh/topology.hpp"
#include "vibrating_block.hpp"

using namespace hydrofrac;

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// One rank: the solver on the whole mesh. Several: as the hydrofrac command steps them, each rank's
// solver on its piece with its share (mech/decomposition.hpp), the exchange (timed here) inside each
// step and the energies reduced every guard interval.
// blocking: the exchange begun and ended at the end of each step (no overlap with the triangle forces).
void run(const std::string& file, const std::string& fixed, bool fracturing, long steps, bool blocking) {
  int size = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  MeshOptions mesh_options;
  mesh_options.file = file;
  mesh_options.verbosity = 0;
  const ContinuumMesh mesh = load_mesh(mesh_options);
  const FdemTopology whole_topology = build_fdem_topology(mesh);
  std::unique_ptr<DecomposedFdem> decomposed;
  PieceShare share;
  double exchanging = 0.0, decomposing = 0.0;
  if (size > 1) {
    const auto begun = Clock::now();
    decomposed = std::make_unique<DecomposedFdem>(PETSC_COMM_WORLD, mesh, whole_topology);
    decomposing = since(begun);
    share = decomposed->share();
    const HaloExchange* halo = &decomposed->halo();
    share.begin_exchange = [halo, &exchanging, blocking](NodeState& nodes) {
      const auto t = Clock::now();
      blocking ? halo->exchange(nodes) : halo->begin(nodes);
      exchanging += since(t);
    };
    share.end_exchange = [halo, &exchanging, blocking]() {
      const auto t = Clock::now();
      if (!blocking) halo->end();
      exchanging += since(t);
    };
  }
  const ContinuumMesh& solver_mesh = decomposed ? decomposed->piece().mesh : mesh;
  FdemSolver solver(PETSC_COMM_WORLD, solver_mesh, decomposed ? decomposed->topology() : whole_topology,
                    vibrating_rock(solver_mesh, fixed, fracturing, false), decomposed ? &share : nullptr);
  start_vibrating(mesh, solver.nodes_mutable());
  for (int k = 0; k < 20; ++k) solver.step();  // page in, settle
  MPI_Barrier(PETSC_COMM_WORLD);
  exchanging = 0.0;
  const auto start = Clock::now();
  for (long k = 0; k < steps; ++k) solver.step();
  double wall = since(start);
  double ghosts = decomposed ? static_cast<double>(decomposed->halo().ghost_nodes()) : 0.0;
  double bytes = decomposed ? decomposed->halo().bytes_per_exchange() : 0.0;
  MPI_Allreduce(MPI_IN_PLACE, &wall, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &exchanging, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &decomposing, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &ghosts, 1, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &bytes, 1, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  const TrianglePartition* partition = decomposed ? &decomposed->partition() : nullptr;
  PetscPrintf(PETSC_COMM_WORLD,
              "%d ranks%s, %d triangles (%s), %ld steps: %.3f s, %.2f M triangle-steps/s; imbalance %.4f, %d crack "
              "elements cut; ghost nodes %.0f, %.0f bytes an exchange (all ranks), exchange %.1f us a step "
              "(%.2f %% of the step, slowest rank); decomposition set up in %.2f s (slowest rank)\n",
              size, size > 1 ? (blocking ? " (blocking exchange)" : " (exchange overlapped)") : "",
              mesh.triangle_count(), fracturing ? "crack law" : "elastic", steps, wall,
              mesh.triangle_count() * static_cast<double>(steps) / wall / 1e6, partition ? partition->imbalance() : 1.0,
              partition ? partition->cut_cracks : 0, ghosts, bytes, 1e6 * exchanging / steps, 100.0 * exchanging / wall, decomposing);
}
}  // namespace

int main(int argc, char** argv) {
  if (PetscInitialize(&argc, &argv, nullptr,
                      "bench_decomposed_step -mesh_file F.msh [-fixed_curve left] [-steps 200] [-fracturing] [-blocking]\n"))
    return 4;
  char file[PETSC_MAX_PATH_LEN] = "", fixed[256] = "left";
  PetscInt steps = 200;
  PetscBool fracturing = PETSC_FALSE, blocking = PETSC_FALSE;
  PetscOptionsGetString(nullptr, nullptr, "-mesh_file", file, sizeof file, nullptr);
  PetscOptionsGetString(nullptr, nullptr, "-fixed_curve", fixed, sizeof fixed, nullptr);
  PetscOptionsGetInt(nullptr, nullptr, "-steps", &steps, nullptr);
  PetscOptionsGetBool(nullptr, nullptr, "-fracturing", &fracturing, nullptr);
  PetscOptionsGetBool(nullptr, nullptr, "-blocking", &blocking, nullptr);
  int status = 0;
  try {
    if (!file[0]) throw InputError("option -mesh_file: give the .msh to step");
    if (steps < 1) throw InputError("option -steps = " + std::to_string(steps) + ": give at least 1");
    run(file, fixed, fracturing, steps, blocking);
  } catch (const std::exception& e) {
    PetscPrintf(PETSC_COMM_WORLD, "bench_decomposed_step: %s\n", e.what());
    status = 1;
  }
  PetscFinalize();
  return status;
}
