// Quasi-static equilibrium in one implicit linear-elastic solve (PETSc KSP, prefix mech_) on the same
// FDEM elements: small-strain CST triangles, penalty springs for the intact crack elements, nothing
// across an open joint (broken or pre-existing) and the penalty across a closed one (active set).
// Loads: boundary tractions and pressures, gravity, in-situ stress and the fluid loads (fluid_loads.cpp).
#include <petscksp.h>

#include <algorithm>
#include <cmath>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/mech/solver.hpp"

namespace hydrofrac {

namespace {
// Small-strain CST stiffness A B^T D B (plane strain), dofs (x0, y0, x1, y1, x2, y2).
void triangle_stiffness(double d00, double d01, double d10, double d11, double area, double lambda, double shear,
                        double k[6][6]) {
  const double gx[3] = {-(d00 + d10), d00, d10}, gy[3] = {-(d01 + d11), d01, d11};
  double b[3][6] = {};
  for (int a = 0; a < 3; ++a) {
    b[0][2 * a] = gx[a];
    b[1][2 * a + 1] = gy[a];
    b[2][2 * a] = gy[a];
    b[2][2 * a + 1] = gx[a];
  }
  const double d[3][3] = {{lambda + 2 * shear, lambda, 0}, {lambda, lambda + 2 * shear, 0}, {0, 0, shear}};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      double sum = 0.0;
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) sum += b[p][i] * d[p][q] * b[q][j];
      k[i][j] = area * sum;
    }
}
}  // namespace

// One end pair of a crack element, the nodes' dofs a and b (/ 2): stiffness kn n n^T + kt t t^T on u_b - u_a.
void FdemSolver::add_spring(Mat matrix, PetscInt a, PetscInt b, double kn, double kt, double nx, double ny) const {
  const double tx = -ny, ty = nx;
  const double k[2][2] = {{kn * nx * nx + kt * tx * tx, kn * nx * ny + kt * tx * ty},
                          {kn * nx * ny + kt * tx * ty, kn * ny * ny + kt * ty * ty}};
  const PetscInt rows[4] = {2 * a, 2 * a + 1, 2 * b, 2 * b + 1};
  PetscScalar values[16];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) values[4 * i + j] = ((i < 2) == (j < 2) ? 1.0 : -1.0) * k[i % 2][j % 2];
  HF_PETSC(MatSetValues(matrix, 4, rows, 4, rows, values, ADD_VALUES));
}

// Decomposed: each rank adds its owned triangles and its booked crack elements (a spring across the cut
// reaches the other rank's rows, which PETSc sends there at the assembly).
void FdemSolver::assemble_quasistatic(Mat matrix, const std::vector<char>& closed) const {
  const std::vector<PetscInt>& dof = quasistatic_->node_dof;
  HF_PETSC(MatZeroEntries(matrix));
  for (int t = 0; t < topology_.triangle_count; ++t) {
    if (!node_owned(3 * t)) continue;
    const int m = tri_.material[t];
    double k[6][6];
    triangle_stiffness(tri_.dinv00[t], tri_.dinv01[t], tri_.dinv10[t], tri_.dinv11[t], tri_.area[t],
                       constants_.lambda[m], constants_.shear[m], k);
    PetscInt dofs[6];
    for (int a = 0; a < 3; ++a) dofs[2 * a] = 2 * dof[3 * t + a], dofs[2 * a + 1] = 2 * dof[3 * t + a] + 1;
    HF_PETSC(MatSetValues(matrix, 6, dofs, 6, dofs, &k[0][0], ADD_VALUES));
  }
  for (int c = 0; c < topology_.crack_count(); ++c) {
    if (booked_weight(c) == 0.0) continue;
    const bool joint = crack_state(c) == CrackState::Broken, open = joint && !closed[c];  // an open joint carries nothing
    const int a[2] = {topology_.crack_a0[c], topology_.crack_a1[c]}, b[2] = {topology_.crack_b0[c], topology_.crack_b1[c]};
    const double tx = nodes_.ref_x[a[1]] - nodes_.ref_x[a[0]], ty = nodes_.ref_y[a[1]] - nodes_.ref_y[a[0]];
    const double length = std::hypot(tx, ty);
    // Force per end = (pn/2) opening: the kernels' traction pn opening / L over half the length.
    // (Zeros are still added, so that the pattern stays the same when joints open and close.)
    const double kn = open ? 0.0 : 0.5 * penalty_normal_, kt = joint ? 0.0 : 0.5 * penalty_tangential_;
    for (int end = 0; end < 2; ++end) add_spring(matrix, dof[a[end]], dof[b[end]], kn, kt, ty / length, -tx / length);
  }
  HF_PETSC(MatAssemblyBegin(matrix, MAT_FINAL_ASSEMBLY));
  HF_PETSC(MatAssemblyEnd(matrix, MAT_FINAL_ASSEMBLY));
}

// A closed joint that started open by a gap g presses with (pn/2)(opening + g) per end: the matrix
// holds the part in the opening, the right-hand side the constant (pn/2) g (the reference state,
// open, gave it no force).
// Decomposed, b is the rank's part: each copy of a crack element loads the nodes its rank owns.
void FdemSolver::add_joint_gap_load(const std::vector<char>& closed, PetscScalar* b) const {
  if (fracture_.joint_gap.empty()) return;
  const std::vector<PetscInt>& dof = quasistatic_->node_dof;
  const PetscInt first = quasistatic_->first_node;
  const auto add = [&](int node, double fx, double fy) {
    if (!node_owned(node)) return;
    b[2 * (dof[node] - first)] += fx, b[2 * (dof[node] - first) + 1] += fy;
  };
  for (int c = 0; c < topology_.crack_count(); ++c) {
    if (!closed[c] || fracture_.joint_gap[c] <= 0.0) continue;
    const int a[2] = {topology_.crack_a0[c], topology_.crack_a1[c]}, bn[2] = {topology_.crack_b0[c], topology_.crack_b1[c]};
    const double tx = nodes_.ref_x[a[1]] - nodes_.ref_x[a[0]], ty = nodes_.ref_y[a[1]] - nodes_.ref_y[a[0]];
    const double length = std::hypot(tx, ty), nx = ty / length, ny = -tx / length;
    const double force = 0.5 * penalty_normal_ * fracture_.joint_gap[c];
    for (int end = 0; end < 2; ++end) add(a[end], force * nx, force * ny), add(bn[end], -force * nx, -force * ny);
  }
}

// External loads at time t minus the internal force of the reference state (prestress), per dof.
void FdemSolver::quasistatic_load(std::vector<double>& load) {
  const int n = topology_.node_count();
  std::vector<double> save_x = nodes_.x, save_y = nodes_.y;
  nodes_.x = nodes_.ref_x, nodes_.y = nodes_.ref_y;  // small strain: loads on the reference geometry
  std::fill(nodes_.fx.begin(), nodes_.fx.end(), 0.0);
  std::fill(nodes_.fy.begin(), nodes_.fy.end(), 0.0);
  boundary_forces(time_);
  if (options_.gravity_on)
    for (int i = 0; i < n; ++i) {
      nodes_.fx[i] += options_.gravity[0] * node_weight_mass(i);
      nodes_.fy[i] += options_.gravity[1] * node_weight_mass(i);
    }
  add_crack_pressure_forces(nodes_.ref_x.data(), nodes_.ref_y.data(), nodes_.fx.data(), nodes_.fy.data());
  std::vector<double> ix, iy;
  internal_forces(true, true, ix, iy);  // the prestress (and in-situ crack traction) of the reference state
  load.assign(2 * n, 0.0);
  for (int i = 0; i < n; ++i) load[2 * i] = nodes_.fx[i] + ix[i], load[2 * i + 1] = nodes_.fy[i] + iy[i];
  nodes_.x = std::move(save_x), nodes_.y = std::move(save_y);
}

// Decomposed: the owned nodes of each rank numbered in one range, the ghosts taking their owners' numbers
// through the halo (sent as positions, exact in a double), the positions then exchanged back.
int FdemSolver::number_quasistatic_dofs() {
  QuasiStatic& q = *quasistatic_;
  const int n = topology_.node_count();
  q.node_dof.resize(n);
  if (!share_) {
    for (int i = 0; i < n; ++i) q.node_dof[i] = i;
    return n;
  }
  int owned = 0, first = 0, rank = 0;
  for (int i = 0; i < n; ++i) owned += node_owned(i);
  MPI_Exscan(&owned, &first, 1, MPI_INT, MPI_SUM, share_->comm);
  MPI_Comm_rank(share_->comm, &rank);
  q.first_node = rank == 0 ? 0 : first;
  std::vector<double> positions = nodes_.x;
  PetscInt next = q.first_node;
  for (int i = 0; i < n; ++i)
    if (node_owned(i)) nodes_.x[i] = static_cast<double>(next++);
  exchange_now();
  for (int i = 0; i < n; ++i) q.node_dof[i] = static_cast<PetscInt>(nodes_.x[i]);
  nodes_.x = std::move(positions);
  exchange_now();
  return owned;
}

int FdemSolver::quasistatic_sum(int value, MPI_Op op) const {
  if (share_) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_INT, op, share_->comm);
  return value;
}

// The matrix over the ranks' owned dofs (on one piece, all), factored by MUMPS where PETSc has it.
void FdemSolver::create_quasistatic() {
  QuasiStatic& q = *quasistatic_;
  const int owned = number_quasistatic_dofs();
  const MPI_Comm comm = share_ ? share_->comm : PETSC_COMM_SELF;
  HF_PETSC(MatCreateAIJ(comm, 2 * owned, 2 * owned, PETSC_DETERMINE, PETSC_DETERMINE, 14, nullptr, share_ ? 14 : 0,
                        nullptr, &q.matrix));
  HF_PETSC(MatSetOption(q.matrix, MAT_SYMMETRIC, PETSC_TRUE));
  HF_PETSC(KSPCreate(comm, &q.ksp));
  HF_PETSC(KSPSetOptionsPrefix(q.ksp, "mech_"));
  HF_PETSC(KSPSetType(q.ksp, KSPPREONLY));
  PC pc;
  HF_PETSC(KSPGetPC(q.ksp, &pc));
  HF_PETSC(PCSetType(pc, PCLU));
#if defined(PETSC_HAVE_MUMPS)
  HF_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
#endif
  HF_PETSC(KSPSetFromOptions(q.ksp));
  HF_PETSC(MatCreateVecs(q.matrix, &q.solution, &q.rhs));
}

int FdemSolver::solve_quasistatic() {
  settled();
  const int n = topology_.node_count();
  LogEventScope scope(events_.mech_quasistatic);
  if (!quasistatic_) quasistatic_ = std::make_unique<QuasiStatic>();  // a restart may have made it, without objects
  if (!quasistatic_->ksp) create_quasistatic();
  QuasiStatic& q = *quasistatic_;
  std::vector<double> load;
  quasistatic_load(load);
  // Prescribed components: every constrained node keeps its current displacement (rows of the rank's part).
  const auto row = [&](int node) { return 2 * (q.node_dof[node] - q.first_node); };
  std::vector<PetscInt> held;
  std::vector<std::pair<PetscInt, double>> held_value;  // local row, value
  for (size_t k = 0; k < constraints_.node.size(); ++k) {
    const int i = constraints_.node[k];
    if (constraints_.condition_x[k] >= 0) held_value.push_back({row(i), nodes_.x[i] - nodes_.ref_x[i]});
    if (constraints_.condition_y[k] >= 0) held_value.push_back({row(i) + 1, nodes_.y[i] - nodes_.ref_y[i]});
  }
  for (const auto& [local, value] : held_value) held.push_back(local + 2 * q.first_node);
  if (quasistatic_sum(static_cast<int>(held.size()), MPI_SUM) == 0)
    throw InputError("the quasi-static solve needs a displacement condition (fixed, fixed_x, fixed_y or velocity) "
                     "on some boundary; a free body has no unique equilibrium");
  // Start from the joint set of the last solve: in a coupled run it rarely changes, and then the
  // factorisation is reused (when every held value is zero, the right-hand side needs no lift).
  bool zero_held = true;
  for (const auto& [local, value] : held_value) zero_held = zero_held && value == 0.0;
  std::vector<char> closed = q.closed.size() == static_cast<size_t>(topology_.crack_count())
                                 ? q.closed
                                 : std::vector<char>(topology_.crack_count(), 0);
  std::vector<char> joints(topology_.crack_count());
  for (int c = 0; c < topology_.crack_count(); ++c) joints[c] = crack_state(c) == CrackState::Broken;
  int passes = 0;
  for (bool changed = true; changed && passes < 20; ++passes) {
    const bool reuse = quasistatic_sum(q.ready && zero_held && closed == q.closed && joints == q.joints, MPI_MIN);
    PetscScalar* b = nullptr;
    HF_PETSC(VecGetArray(q.rhs, &b));
    for (int i = 0; i < n; ++i)
      if (node_owned(i)) b[row(i)] = load[2 * i], b[row(i) + 1] = load[2 * i + 1];
    add_joint_gap_load(closed, b);
    if (reuse)
      for (const auto& [local, value] : held_value) b[local] = 0.0;
    HF_PETSC(VecRestoreArray(q.rhs, &b));
    if (!reuse) {
      assemble_quasistatic(q.matrix, closed);
      HF_PETSC(VecSet(q.solution, 0.0));
      HF_PETSC(VecGetArray(q.solution, &b));
      for (const auto& [local, value] : held_value) b[local] = value;
      HF_PETSC(VecRestoreArray(q.solution, &b));
      HF_PETSC(MatZeroRowsColumns(q.matrix, static_cast<PetscInt>(held.size()), held.data(), penalty_normal_,
                                  q.solution, q.rhs));
      HF_PETSC(KSPSetOperators(q.ksp, q.matrix, q.matrix));
      q.closed = closed;
      q.joints = joints;
      q.ready = true;
      ++q.factorisations;
    }
    HF_PETSC(KSPSolve(q.ksp, q.rhs, q.solution));
    KSPConvergedReason reason;
    HF_PETSC(KSPGetConvergedReason(q.ksp, &reason));
    if (reason < 0)
      throw InstabilityError("the quasi-static solve failed (" + std::string(KSPConvergedReasons[reason]) +
                             "): a fragment may be held by nothing; try the dynamic mode or more boundary conditions");
    take_quasistatic_solution();
    changed = false;  // joints that interpenetrate close (penalty on), open ones in tension release
    for (int c = 0; c < topology_.crack_count(); ++c) {
      if (crack_state(c) != CrackState::Broken) continue;
      double opening, slip;
      crack_opening_slip(c, opening, slip);
      const char now = opening < 0.0 ? 1 : 0;
      if (now != closed[c]) closed[c] = now, changed = true;
    }
    changed = quasistatic_sum(changed, MPI_MAX);
  }
  return passes;
}

// The owned nodes from the rank's part of the solution, the ghosts from their owners.
void FdemSolver::take_quasistatic_solution() {
  const QuasiStatic& q = *quasistatic_;
  const PetscScalar* u = nullptr;
  HF_PETSC(VecGetArrayRead(q.solution, &u));
  for (int i = 0; i < topology_.node_count(); ++i) {
    if (!node_owned(i)) continue;
    const PetscInt r = 2 * (q.node_dof[i] - q.first_node);
    nodes_.x[i] = nodes_.ref_x[i] + u[r], nodes_.y[i] = nodes_.ref_y[i] + u[r + 1];
    nodes_.vx[i] = nodes_.vy[i] = 0.0;
    if (!std::isfinite(u[r]) || !std::isfinite(u[r + 1]))
      throw InstabilityError("the quasi-static solve gave a non-finite displacement at FDEM node " +
                             std::to_string(global_node(i)) + "; a fragment may be held by nothing");
  }
  HF_PETSC(VecRestoreArrayRead(q.solution, &u));
  if (share_) exchange_now();
}

FdemSolver::QuasiStatic::~QuasiStatic() {
  KSPDestroy(&ksp);
  MatDestroy(&matrix);
  VecDestroy(&solution);
  VecDestroy(&rhs);
}

}  // namespace hydrofrac
