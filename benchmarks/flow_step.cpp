// Flow step time against the number of unknowns (matrix Darcy on a perturbed square), split into
// set-up and solve, with iteration counts; beside it a bare PETSc backward-Euler diffusion solve of
// the same P1 operator (KSP alone, same PC, same tolerance), and the same solve of a structured
// five-point operator on the same number of unknowns (the cheapest operator of the kind, for scale).
// Writes a table and a CSV.
#include <petscksp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/solvers.hpp"
#include "hydrofrac/flow/solver.hpp"
#include "perturbed_square.hpp"

using namespace hydrofrac;

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Timing {
  double setup = 0, first = 0, step = 0;
  long iterations = 0;
};

Timing time_flow(const ContinuumMesh& mesh, int steps) {
  FlowOptions o = square_darcy_options(mesh);
  Timing t;
  auto start = Clock::now();
  FlowSolver flow(PETSC_COMM_WORLD, mesh, o, (steps + 1) * o.dt);
  t.setup = since(start);
  start = Clock::now();
  flow.step();
  t.first = since(start);
  start = Clock::now();
  for (int s = 0; s < steps; ++s) flow.step();
  t.step = since(start) / steps;
  t.iterations = flow.linear_iterations();
  return t;
}

// Backward-Euler steps of a diffusion operator a with lumped mass m (per dt): CG + the chosen PC to rtol
// 1e-10, the preconditioner kept (with the flow's BoomerAMG settings, or PETSc's). Held rows carry
// held_diagonal * 1 MPa; lift holds what the held values add to the other rows.
PetscErrorCode solve_steps(Mat a, Vec m, const std::vector<char>& held, const std::vector<double>& lift,
                           double held_diagonal, const char* prefix, bool project_amg, int steps,
                           Clock::time_point start, Timing& t) {
  PetscFunctionBeginUser;
  const PetscInt size = PetscInt(held.size());
  Vec x, b;
  KSP ksp;
  PetscCall(MatCreateVecs(a, &x, &b));
  PetscCall(KSPCreate(PETSC_COMM_WORLD, &ksp));
  PetscCall(KSPSetOptionsPrefix(ksp, prefix));
  PetscCall(KSPSetOperators(ksp, a, a));
  PetscCall(KSPSetType(ksp, KSPCG));
  PetscCall(KSPSetNormType(ksp, KSP_NORM_UNPRECONDITIONED));
  PetscCall(KSPSetTolerances(ksp, 1e-10, 1e-50, PETSC_DEFAULT, 1000));
  if (project_amg) {  // the flow's own BoomerAMG settings, so that the two solve alike
    PC pc;
    PetscCall(KSPGetPC(ksp, &pc));
    set_default_amg(pc, AmgOperator::Continuum);
  }
  PetscCall(KSPSetInitialGuessNonzero(ksp, PETSC_TRUE));  // from the last step, like the flow's Newton update,
  PetscCall(KSPConvergedDefaultSetUIRNorm(ksp));            // and rtol relative to that step's initial residual
  PetscCall(KSPSetFromOptions(ksp));
  PetscCall(KSPSetReusePreconditioner(ksp, PETSC_TRUE));
  t.setup = since(start);
  for (int s = 0; s <= steps; ++s) {
    start = Clock::now();
    PetscCall(VecPointwiseMult(b, m, x));  // b = M/dt x + lift, and the held values
    PetscScalar* values;  // one rank: the global index is the local one
    PetscCall(VecGetArray(b, &values));
    for (PetscInt i = 0; i < size; ++i) values[i] = held[i] ? held_diagonal * 1e6 : values[i] + lift[i];
    PetscCall(VecRestoreArray(b, &values));
    PetscCall(KSPSolve(ksp, b, x));
    PetscInt iterations;
    PetscCall(KSPGetIterationNumber(ksp, &iterations));
    t.iterations += iterations;
    (s == 0 ? t.first : t.step) += since(start);
  }
  t.step /= steps;
  PetscCall(KSPDestroy(&ksp));
  PetscCall(VecDestroy(&x));
  PetscCall(VecDestroy(&b));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The same P1 operator assembled straight into PETSc (lumped storage, Dirichlet rows scaled like
// the interior), solved by backward Euler with KSP alone: no TS, no SNES, no bookkeeping.
PetscErrorCode time_bare(const ContinuumMesh& mesh, int steps, Timing& t) {
  PetscFunctionBeginUser;
  const PetscInt size = mesh.vertex_count();
  const double c = 1e-12 / 1e-3, storage = 1e-9, dt = 1e-3;
  auto start = Clock::now();
  std::vector<char> held(size, 0);
  for (int e : mesh.curve_groups[0].edges) held[mesh.edge_vertices[2 * e]] = held[mesh.edge_vertices[2 * e + 1]] = 1;
  std::vector<double> mass(size, 0.0), lift(size, 0.0);
  Mat a;
  Vec m;
  PetscCall(MatCreateAIJ(PETSC_COMM_WORLD, PETSC_DECIDE, PETSC_DECIDE, size, size, 9, nullptr, 0, nullptr, &a));
  for (int tri = 0; tri < mesh.triangle_count(); ++tri) {
    const int* v = &mesh.triangle_vertices[3 * tri];
    const double x0 = mesh.vertex_x[v[0]], y0 = mesh.vertex_y[v[0]], x1 = mesh.vertex_x[v[1]], y1 = mesh.vertex_y[v[1]];
    const double x2 = mesh.vertex_x[v[2]], y2 = mesh.vertex_y[v[2]];
    const double twice = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    const double gx[3] = {(y1 - y2) / twice, (y2 - y0) / twice, (y0 - y1) / twice};
    const double gy[3] = {(x2 - x1) / twice, (x0 - x2) / twice, (x1 - x0) / twice};
    for (int i = 0; i < 3; ++i) {
      mass[v[i]] += storage * twice / 6.0 / dt;
      if (held[v[i]]) continue;
      for (int j = 0; j < 3; ++j) {
        const double k = 0.5 * twice * c * (gx[i] * gx[j] + gy[i] * gy[j]);
        if (held[v[j]]) lift[v[i]] -= k * 1e6;  // the held value moves to the right-hand side
        else PetscCall(MatSetValue(a, v[i], v[j], k, ADD_VALUES));
      }
    }
  }
  for (PetscInt i = 0; i < size; ++i) PetscCall(MatSetValue(a, i, i, held[i] ? 4.0 * c : mass[i], ADD_VALUES));
  PetscCall(MatAssemblyBegin(a, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(a, MAT_FINAL_ASSEMBLY));
  PetscCall(MatCreateVecs(a, &m, nullptr));
  for (PetscInt i = 0; i < size; ++i) PetscCall(VecSetValue(m, i, held[i] ? 0.0 : mass[i], INSERT_VALUES));
  PetscCall(VecAssemblyBegin(m));
  PetscCall(VecAssemblyEnd(m));
  PetscCall(solve_steps(a, m, held, lift, 4.0 * c, "bare_", true, steps, start, t));
  PetscCall(VecDestroy(&m));
  PetscCall(MatDestroy(&a));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// A five-point operator on an n x n grid of (n+1)^2 vertices (h = 1/n, the same c and storage, the
// left column held), solved as the bare P1 solve is, with PETSc's BoomerAMG defaults.
PetscErrorCode time_structured(int n, int steps, Timing& t) {
  PetscFunctionBeginUser;
  const PetscInt side = n + 1, size = side * side;
  const double c = 1e-12 / 1e-3, storage = 1e-9, dt = 1e-3, h = 1.0 / n;
  auto start = Clock::now();
  std::vector<char> held(size, 0);
  std::vector<double> lift(size, 0.0);
  Mat a;
  Vec m;
  PetscCall(MatCreateAIJ(PETSC_COMM_WORLD, PETSC_DECIDE, PETSC_DECIDE, size, size, 5, nullptr, 0, nullptr, &a));
  PetscCall(MatCreateVecs(a, &m, nullptr));
  for (PetscInt j = 0; j < side; ++j)
    for (PetscInt i = 0; i < side; ++i) {
      const PetscInt row = j * side + i;
      if (i == 0) {  // held, scaled like the interior
        held[row] = 1;
        PetscCall(MatSetValue(a, row, row, 4.0 * c, INSERT_VALUES));
        PetscCall(VecSetValue(m, row, 0.0, INSERT_VALUES));
        continue;
      }
      // Half cells on the boundary: the edge conductances and the mass scale with the cell's share.
      const double wx = (j == 0 || j == n) ? 0.5 : 1.0, wy = (i == n) ? 0.5 : 1.0;
      const double mass = storage * h * h * wx * wy / dt;
      double diagonal = mass;
      const PetscInt neighbour[4] = {row - 1, i < n ? row + 1 : -1, j > 0 ? row - side : -1, j < n ? row + side : -1};
      const double weight[4] = {wx, wx, wy, wy};
      for (int k = 0; k < 4; ++k) {
        if (neighbour[k] < 0) continue;
        const double conductance = c * weight[k];
        diagonal += conductance;
        if (neighbour[k] % side == 0) lift[row] += conductance * 1e6;  // the held value on the right-hand side
        else PetscCall(MatSetValue(a, row, neighbour[k], -conductance, INSERT_VALUES));
      }
      PetscCall(MatSetValue(a, row, row, diagonal, INSERT_VALUES));
      PetscCall(VecSetValue(m, row, mass, INSERT_VALUES));
    }
  PetscCall(MatAssemblyBegin(a, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(a, MAT_FINAL_ASSEMBLY));
  PetscCall(VecAssemblyBegin(m));
  PetscCall(VecAssemblyEnd(m));
  PetscCall(solve_steps(a, m, held, lift, 4.0 * c, "structured_", false, steps, start, t));
  PetscCall(VecDestroy(&m));
  PetscCall(MatDestroy(&a));
  PetscFunctionReturn(PETSC_SUCCESS);
}
}  // namespace

int main(int argc, char** argv) {
  if (PetscInitialize(&argc, &argv, nullptr,
                      "bench_flow_step: -sizes 1e4,1e5,1e6 -steps 5 -flow_pc_type hypre|gamg "
                      "(-bare_, -structured_ options)\n"))
    return 1;
  double sizes[8] = {1e4, 1e5, 1e6};
  PetscInt count = 8, steps = 5;
  PetscBool set = PETSC_FALSE;
  char output[PETSC_MAX_PATH_LEN] = "benchmarks/results/flow_step.csv", pc[64] = "hypre";
  PetscOptionsGetRealArray(nullptr, nullptr, "-sizes", sizes, &count, &set);
  if (!set) count = 3;
  PetscOptionsGetInt(nullptr, nullptr, "-steps", &steps, nullptr);
  PetscOptionsGetString(nullptr, nullptr, "-output", output, sizeof output, nullptr);
  PetscOptionsGetString(nullptr, nullptr, "-flow_pc_type", pc, sizeof pc, nullptr);
  PetscOptionsSetValue(nullptr, "-bare_pc_type", pc);
  PetscOptionsSetValue(nullptr, "-structured_pc_type", pc);
  std::ofstream csv(output, std::ios::app);
  if (csv.tellp() == 0)
    csv << "pc,unknowns,flow_setup_s,flow_first_step_s,flow_step_s,flow_iterations_per_step,bare_setup_s,"
           "bare_first_solve_s,bare_solve_s,bare_iterations_per_solve,step_ratio,memory_bytes_per_unknown,"
           "structured_first_solve_s,structured_solve_s,structured_iterations_per_solve,structured_ratio\n";
  std::printf("pc %s, %d timed steps after the first\n%10s %9s %9s %9s %5s | %9s %9s %5s | %9s %9s %5s | %6s %6s %6s\n",
              pc, int(steps), "unknowns", "setup s", "1st step", "step s", "its", "bare 1st", "bare s", "its",
              "5pt 1st", "5pt s", "its", "/bare", "/5pt", "B/unk");
  try {
    for (PetscInt k = 0; k < count; ++k) {
      const int n = std::max(2, int(std::lround(std::sqrt(sizes[k]))) - 1);
      ContinuumMesh mesh = perturbed_square(n);
      PetscLogDouble before = 0, after = 0;
      PetscMemoryGetCurrentUsage(&before);
      Timing flow = time_flow(mesh, int(steps));
      PetscMemoryGetCurrentUsage(&after);
      Timing bare, structured;
      HF_PETSC(time_bare(mesh, int(steps), bare));
      HF_PETSC(time_structured(n, int(steps), structured));
      const double unknowns = double(mesh.vertex_count());
      const double per_unknown = (after - before) / unknowns;
      auto per_solve = [&](const Timing& t) { return double(t.iterations) / (steps + 1); };
      std::printf("%10.0f %9.3f %9.4f %9.4f %5.1f | %9.4f %9.4f %5.1f | %9.4f %9.4f %5.1f | %6.2f %6.2f %6.0f\n",
                  unknowns, flow.setup, flow.first, flow.step, per_solve(flow), bare.first, bare.step,
                  per_solve(bare), structured.first, structured.step, per_solve(structured), flow.step / bare.step,
                  flow.step / structured.step, per_unknown);
      csv << pc << ',' << unknowns << ',' << flow.setup << ',' << flow.first << ',' << flow.step << ','
          << per_solve(flow) << ',' << bare.setup << ',' << bare.first << ',' << bare.step << ',' << per_solve(bare)
          << ',' << flow.step / bare.step << ',' << per_unknown << ',' << structured.first << ',' << structured.step
          << ',' << per_solve(structured) << ',' << flow.step / structured.step << '\n';
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_flow_step: %s\n", e.what());
    PetscFinalize();
    return 1;
  }
  PetscFinalize();
  return 0;
}
