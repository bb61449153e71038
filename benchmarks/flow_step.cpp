// Flow step time against the number of unknowns (matrix Darcy on a structured square), split into
// set-up and solve, with iteration counts; beside it a bare PETSc backward-Euler diffusion solve of
// the same size (5-point operator, same KSP/PC, same tolerance). Writes a table and a CSV.
#include <petscksp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/flow/solver.hpp"

using namespace hydrofrac;

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

ContinuumMesh square(int n) {
  ContinuumMesh mesh;
  mesh.source = "structured square";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) mesh.vertex_x.push_back(double(i) / n), mesh.vertex_y.push_back(double(j) / n);
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.triangle_vertices.insert(mesh.triangle_vertices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangle_vertices.insert(mesh.triangle_vertices.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      mesh.triangle_region.insert(mesh.triangle_region.end(), {0, 0});
    }
  mesh.region_names = {"rock"};
  CurveGroup left{"left", {}, {}, 0, 0};
  for (int j = 0; j < n; ++j) left.segment_vertices.insert(left.segment_vertices.end(), {id(0, j), id(0, j + 1)});
  mesh.curve_groups = {left};
  finish_mesh(mesh);
  return mesh;
}

struct Timing {
  double setup = 0, first = 0, step = 0;
  long iterations = 0;
};

Timing time_flow(const ContinuumMesh& mesh, int steps) {
  FlowOptions o;
  o.leakoff = Leakoff::Darcy;
  o.matrix.permeability[0] = o.matrix.permeability[1] = 1e-12;
  o.matrix.storage = 1e-9;
  FlowBoundary left;
  left.curve = "left";
  left.kind = FlowBoundary::Kind::Pressure;
  left.value = Expression::parse("1e6", "-flow_bc_left");
  o.boundaries = {left};
  o.dt = 1e-3;
  resolve_flow_options(o, mesh);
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

// Backward-Euler diffusion on the (n+1)^2 grid, 5-point, p = 1e6 on the left column.
PetscErrorCode time_bare(int n, int steps, Timing& t) {
  PetscFunctionBeginUser;
  const PetscInt size = (n + 1) * (n + 1);
  const double h = 1.0 / n, c = 1e-12 / 1e-3, storage = 1e-9, dt = 1e-3;
  auto start = Clock::now();
  Mat a;
  Vec x, b;
  KSP ksp;
  PetscCall(MatCreateAIJ(PETSC_COMM_WORLD, PETSC_DECIDE, PETSC_DECIDE, size, size, 5, nullptr, 2, nullptr, &a));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const PetscInt row = j * (n + 1) + i;
      if (i == 0) {
        PetscCall(MatSetValue(a, row, row, 4.0 * c, INSERT_VALUES));  // scaled like the interior rows
        continue;
      }
      const double mass = storage * h * h / dt;
      double diagonal = mass;
      const int di[4] = {-1, 1, 0, 0}, dj[4] = {0, 0, -1, 1};
      for (int k = 0; k < 4; ++k) {
        const int ii = i + di[k], jj = j + dj[k];
        if (ii < 0 || ii > n || jj < 0 || jj > n) continue;
        diagonal += c;
        if (ii > 0) PetscCall(MatSetValue(a, row, jj * (n + 1) + ii, -c, INSERT_VALUES));
      }
      PetscCall(MatSetValue(a, row, row, diagonal, INSERT_VALUES));
    }
  PetscCall(MatAssemblyBegin(a, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(a, MAT_FINAL_ASSEMBLY));
  PetscCall(MatCreateVecs(a, &x, &b));
  PetscCall(KSPCreate(PETSC_COMM_WORLD, &ksp));
  PetscCall(KSPSetOptionsPrefix(ksp, "bare_"));
  PetscCall(KSPSetOperators(ksp, a, a));
  PetscCall(KSPSetType(ksp, KSPCG));
  PetscCall(KSPSetNormType(ksp, KSP_NORM_UNPRECONDITIONED));
  PetscCall(KSPSetTolerances(ksp, 1e-10, 1e-50, PETSC_DEFAULT, 1000));
  PetscCall(KSPSetFromOptions(ksp));
  PetscCall(KSPSetReusePreconditioner(ksp, PETSC_TRUE));
  t.setup = since(start);
  auto rhs = [&]() -> PetscErrorCode {  // b = M/dt x (lifting the Dirichlet column)
    PetscFunctionBeginUser;
    PetscCall(VecCopy(x, b));
    PetscCall(VecScale(b, storage * h * h / dt));
    PetscScalar* values;  // one rank: the global index is the local one
    PetscCall(VecGetArray(b, &values));
    for (int j = 0; j <= n; ++j) {
      values[j * (n + 1)] = 4.0 * c * 1e6;
      values[j * (n + 1) + 1] += c * 1e6;
    }
    PetscCall(VecRestoreArray(b, &values));
    PetscFunctionReturn(PETSC_SUCCESS);
  };
  for (int s = 0; s <= steps; ++s) {
    start = Clock::now();
    PetscCall(rhs());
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
  PetscCall(MatDestroy(&a));
  PetscFunctionReturn(PETSC_SUCCESS);
}
}  // namespace

int main(int argc, char** argv) {
  if (PetscInitialize(&argc, &argv, nullptr,
                      "bench_flow_step: -sizes 1e4,1e5,1e6 -steps 5 -flow_pc_type hypre|gamg -bare_pc_type ...\n"))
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
  std::ofstream csv(output, std::ios::app);
  if (csv.tellp() == 0)
    csv << "pc,unknowns,flow_setup_s,flow_first_step_s,flow_step_s,flow_iterations_per_step,bare_setup_s,"
           "bare_first_solve_s,bare_solve_s,bare_iterations_per_solve,step_ratio,memory_bytes_per_unknown\n";
  std::printf("pc %s, %d timed steps after the first\n%10s %10s %10s %10s %6s | %10s %10s %10s %6s | %6s %8s\n", pc,
              int(steps), "unknowns", "setup s", "1st step", "step s", "its", "bare set", "bare 1st", "bare s", "its",
              "ratio", "B/unk");
  try {
    for (PetscInt k = 0; k < count; ++k) {
      const int n = std::max(2, int(std::lround(std::sqrt(sizes[k]))) - 1);
      ContinuumMesh mesh = square(n);
      PetscLogDouble before = 0, after = 0;
      PetscMemoryGetCurrentUsage(&before);
      Timing flow = time_flow(mesh, int(steps));
      PetscMemoryGetCurrentUsage(&after);
      Timing bare;
      HF_PETSC(time_bare(n, int(steps), bare));
      const double unknowns = double(mesh.vertex_count());
      const double per_unknown = (after - before) / unknowns;
      std::printf("%10.0f %10.3f %10.4f %10.4f %6.1f | %10.3f %10.4f %10.4f %6.1f | %6.2f %8.0f\n", unknowns,
                  flow.setup, flow.first, flow.step, double(flow.iterations) / (steps + 1), bare.setup, bare.first,
                  bare.step, double(bare.iterations) / (steps + 1), flow.step / bare.step, per_unknown);
      csv << pc << ',' << unknowns << ',' << flow.setup << ',' << flow.first << ',' << flow.step << ','
          << double(flow.iterations) / (steps + 1) << ',' << bare.setup << ',' << bare.first << ',' << bare.step << ','
          << double(bare.iterations) / (steps + 1) << ',' << flow.step / bare.step << ',' << per_unknown << '\n';
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_flow_step: %s\n", e.what());
    PetscFinalize();
    return 1;
  }
  PetscFinalize();
  return 0;
}
