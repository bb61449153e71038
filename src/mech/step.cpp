// The central-difference step, boundary loads, constraints, energy bookkeeping and the guard.
#include <algorithm>
#include <cmath>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/mech/solver.hpp"

namespace hydrofrac {

// Tractions, pressures (follower: current normal) and in-situ tractions on boundary edges.
// Returns sum f . v over the loaded nodes, for the external work.
double FdemSolver::boundary_forces(double t) {
  const auto& bcs = options_.boundary_conditions;
  const double* s0 = options_.insitu_stress;
  double power = 0.0;
  for (size_t e = 0; e < loads_.node0.size(); ++e) {
    const int n0 = loads_.node0[e], n1 = loads_.node1[e];
    const double half = 0.5 * loads_.length[e], nx = loads_.nx[e], ny = loads_.ny[e];
    double fx = 0.0, fy = 0.0, gx = 0.0, gy = 0.0;  // on n0 and n1
    if (options_.insitu_on) {
      fx = gx = half * (s0[0] * nx + s0[2] * ny);
      fy = gy = half * (s0[2] * nx + s0[1] * ny);
    }
    if (loads_.condition[e] >= 0) {
      const BoundaryCondition& bc = bcs[loads_.condition[e]];
      const double k = bc.factor(t);
      if (bc.kind == BcKind::Traction) {
        fx += half * k * bc.value[0];
        fy += half * k * bc.value[1];
        gx += half * k * bc.value[0];
        gy += half * k * bc.value[1];
      } else {  // pressure on the current edge: -p n |edge| / 2 per node
        const double dx = nodes_.x[n1] - nodes_.x[n0], dy = nodes_.y[n1] - nodes_.y[n0];
        const double p = 0.5 * k * bc.value[0];
        fx -= p * dy;
        fy += p * dx;
        gx -= p * dy;
        gy += p * dx;
      }
    }
    nodes_.fx[n0] += fx;
    nodes_.fy[n0] += fy;
    nodes_.fx[n1] += gx;
    nodes_.fy[n1] += gy;
    double* f = &loads_.force[4 * e];
    f[0] = fx, f[1] = fy, f[2] = gx, f[3] = gy;
    power += fx * nodes_.vx[n0] + fy * nodes_.vy[n0] + gx * nodes_.vx[n1] + gy * nodes_.vy[n1];
  }
  return power;
}

// Damping bookkeeping that matches the conserved energy E_n = 1/2 v(n-1/2) M v(n+1/2) + U(x_n):
// E(n+1) - E(n) = -mu dt/4 v(n+1/2).(v(n+3/2) + 2 v(n+1/2) + v(n-1/2)). Each step adds
// mu dt v(n+1/2).vbar; the energy at step n adds mu dt/4 v(n-1/2).v(n+1/2) (returned in `cross`).
template <bool Energy, bool Damped>
void FdemSolver::update(double& kinetic, double& dissipation, double& cross, double& vmax) {
  double* __restrict x = nodes_.x.data();
  double* __restrict y = nodes_.y.data();
  double* __restrict vx = nodes_.vx.data();
  double* __restrict vy = nodes_.vy.data();
  const double* __restrict fx = nodes_.fx.data();
  const double* __restrict fy = nodes_.fy.data();
  const double* __restrict inv_mass = nodes_.inv_mass.data();
  const double* __restrict alpha = Damped ? damping_factor_.data() : nullptr;
  const double dt = dt_;
  double twice_kinetic = 0.0, twice_kinetic_plus = 0.0, damped_power = 0.0, damped_cross = 0.0, v2max = 0.0;
  for (const auto& [first_triangle, last_triangle] : triangle_runs_)
  for (int i = 3 * first_triangle; i < 3 * last_triangle; ++i) {
    double ax = dt * fx[i] * inv_mass[i], ay = dt * fy[i] * inv_mass[i];
    double nvx, nvy;
    if (Damped) {
      const double scale = 1.0 / (1.0 + alpha[i]), keep = 1.0 - alpha[i];
      nvx = (keep * vx[i] + ax) * scale;
      nvy = (keep * vy[i] + ay) * scale;
    } else {
      nvx = vx[i] + ax;
      nvy = vy[i] + ay;
    }
    if (Energy) {
      const double v2 = nvx * nvx + nvy * nvy;
      twice_kinetic += (vx[i] * nvx + vy[i] * nvy) / inv_mass[i];
      twice_kinetic_plus += v2 / inv_mass[i];
      v2max = std::max(v2max, v2);
    }
    if (Damped) {
      damped_power += nvx * 0.5 * (vx[i] + nvx) + nvy * 0.5 * (vy[i] + nvy);
      if (Energy) damped_cross += vx[i] * nvx + vy[i] * nvy;
    }
    vx[i] = nvx;
    vy[i] = nvy;
    x[i] += dt * nvx;
    y[i] += dt * nvy;
  }
  kinetic = 0.5 * twice_kinetic;
  if (Energy) kinetic_plus_ = 0.5 * twice_kinetic_plus;
  dissipation = Damped ? damping_ * dt * damped_power : 0.0;
  cross = Damped ? 0.25 * damping_ * dt * damped_cross : 0.0;
  vmax = std::sqrt(v2max);
}

// Prescribed velocity components (zero where fixed), evaluated at mid-step. The reaction is the
// force that turned the free update into the prescribed one; its work enters the external work.
// The kinetic energy and the damping dissipation of the update used the free velocity at these
// nodes; they are corrected to the prescribed one.
void FdemSolver::apply_constraints(double t_mid, double& reaction_power_before, double& reaction_power_after,
                                       double& kinetic, double& dissipation,
                                       double& cross) {
  const auto& bcs = options_.boundary_conditions;
  std::fill(constraints_.reaction_x.begin(), constraints_.reaction_x.end(), 0.0);
  std::fill(constraints_.reaction_y.begin(), constraints_.reaction_y.end(), 0.0);
  reaction_power_before = reaction_power_after = 0.0;
  for (size_t k = 0; k < constraints_.node.size(); ++k) {
    const int i = constraints_.node[k];
    const double mass = 1.0 / nodes_.inv_mass[i];
    const double grow = damping_factor_.empty() ? 1.0 : 1.0 + damping_factor_[i];
    for (int axis = 0; axis < 2; ++axis) {
      const int c = axis == 0 ? constraints_.condition_x[k] : constraints_.condition_y[k];
      if (c < 0) continue;
      double& v = axis == 0 ? nodes_.vx[i] : nodes_.vy[i];
      double& pos = axis == 0 ? nodes_.x[i] : nodes_.y[i];
      const double v_prev = axis == 0 ? constraints_.v_prev_x[k] : constraints_.v_prev_y[k];
      const double v_set = bcs[c].factor(t_mid) * bcs[c].velocity(axis, nodes_.ref_x[i], nodes_.ref_y[i]);
      const double reaction = grow * mass * (v_set - v) / dt_;
      kinetic += 0.5 * mass * v_prev * (v_set - v);
      if (!damping_factor_.empty()) {
        dissipation += damping_ * dt_ * (v_set * 0.5 * (v_prev + v_set) - v * 0.5 * (v_prev + v));
        cross += 0.25 * damping_ * dt_ * v_prev * (v_set - v);
      }
      pos += dt_ * (v_set - v);
      v = v_set;
      (axis == 0 ? constraints_.reaction_x : constraints_.reaction_y)[c] += reaction;
      reaction_power_before += reaction * v_prev;
      reaction_power_after += reaction * v_set;
    }
  }
}

double FdemSolver::gravity_work() const {
  if (!options_.gravity_on) return 0.0;
  double work = 0.0;
  for (const auto& [first_triangle, last_triangle] : triangle_runs_)
    for (int i = 3 * first_triangle; i < 3 * last_triangle; ++i)
      work += (options_.gravity[0] * (nodes_.x[i] - nodes_.ref_x[i]) +
             options_.gravity[1] * (nodes_.y[i] - nodes_.ref_y[i])) * node_weight_mass(i);
  return work;
}

// Triangle, crack-element and contact forces at x_n; returns their stored energy on energy steps.
double FdemSolver::internal_forces_at_n(bool energy_step) {
  const double *x = nodes_.x.data(), *y = nodes_.y.data();
  double *fx = nodes_.fx.data(), *fy = nodes_.fy.data();
  double elastic = 0.0;
  {
    LogEventScope scope(events_.mech_triangle_forces);
    if (options_.gravity_on) {
      for (int i = 0; i < topology_.node_count(); ++i) {
        fx[i] = options_.gravity[0] * node_weight_mass(i);
        fy[i] = options_.gravity[1] * node_weight_mass(i);
      }
    } else {
      std::fill(nodes_.fx.begin(), nodes_.fx.end(), 0.0);
      std::fill(nodes_.fy.begin(), nodes_.fy.end(), 0.0);
    }
    elastic += energy_step ? triangle_forces<true>(x, y, fx, fy, true) : triangle_forces<false>(x, y, fx, fy, true);
  }
  settled();  // the crack elements between ranks read the ghosts
  {
    LogEventScope scope(events_.mech_crack_forces);
    if (options_.fracturing) {
      const CrackTotals totals = energy_step ? fracture_forces<true>(x, y, fx, fy) : fracture_forces<false>(x, y, fx, fy);
      elastic += totals.energy;
      fracture_.dissipated += totals.dissipated;
      fracture_.friction += totals.friction;
    } else {
      elastic += energy_step ? crack_forces<true>(x, y, fx, fy, true) : crack_forces<false>(x, y, fx, fy, true);
    }
  }
  if (!pressure_.empty()) add_crack_pressure_forces(x, y, fx, fy, pressure_.force.data());
  if (contact_) {
    LogEventScope scope(events_.mech_contact);
    for (int c : fracture_.newly_broken) {  // a0 -> a1 runs counter-clockwise in A, b1 -> b0 in B
      contact_->mark_surface(topology_.crack_a0[c] / 3, topology_.crack_a0[c] % 3);
      contact_->mark_surface(topology_.crack_b0[c] / 3, topology_.crack_b1[c] % 3);
    }
    last_contact_ = contact_->add_forces(x, y, nodes_.vx.data(), nodes_.vy.data(), nodes_.inv_mass.data(), dt_, fx, fy);
    elastic += last_contact_.energy;
    contact_friction_ += last_contact_.friction;
  }
  fracture_.newly_broken.clear();
  return elastic;
}

// The energy below which the guard does not look: round-off of the strain energy, and the energy the
// in-situ stress stores (an excavation may release it).
double FdemSolver::energy_floor() const {
  double sums[2] = {0.0, 0.0};  // scale, insitu
  const double* s0 = options_.insitu_stress;
  for (const auto& [first, last] : triangle_runs_)
    for (int t = first; t < last; ++t) {
      const double e = options_.materials[tri_.material[t]].youngs_modulus;
      sums[0] += tri_.area[t] * e;
      if (options_.insitu_on) sums[1] += tri_.area[t] * (s0[0] * s0[0] + s0[1] * s0[1] + 2 * s0[2] * s0[2]) / e;
    }
  reduce(sums, 2, MPI_SUM);
  const double scale = sums[0], insitu = sums[1];
  return 1e-24 * scale + 1e-12 * std::abs(initial_energy_) + insitu;
}

// Energies at t_n: the kinetic energy 1/2 v(n-1/2) M v(n+1/2) is the one central differences conserve;
// work and damping are the parts consistent with it.
void FdemSolver::record_energies(double kinetic, double elastic, double vmax, double work_at_n,
                                     double dissipated_before, double cross) {
  LogEventScope scope(events_.mech_energy);
  double gravity = gravity_work(), fracture = fracture_.dissipated, friction = fracture_.friction + contact_friction_;
  double work_so_far = external_work_;  // through the end of this step, before gravity's
  if (share_) {  // this rank's parts, summed over the ranks
    double sums[11] = {kinetic, elastic, work_at_n, dissipated_before, cross, gravity, fracture, friction,
                       kinetic_plus_, external_work_, last_.fluid_work};
    reduce(sums, 11, MPI_SUM);
    reduce(&vmax, 1, MPI_MAX);
    kinetic = sums[0], elastic = sums[1], work_at_n = sums[2], dissipated_before = sums[3], cross = sums[4];
    gravity = sums[5], fracture = sums[6], friction = sums[7], kinetic_plus_ = sums[8], last_.fluid_work = sums[10];
    reduce_booked_totals();
    work_so_far = sums[9];
  }
  if (step_count_ == 0) {
    initial_cross_ = cross, initial_half_work_ = work_at_n;
    initial_energy_ = kinetic + elastic;
    energy_floor_ = energy_floor();
  }
  last_.time = time_;
  last_.kinetic = kinetic;
  last_.elastic = elastic;
  last_.max_velocity = vmax;
  last_.external_work = work_at_n - initial_half_work_ + gravity;
  guard_work_ = work_so_far - initial_half_work_ + gravity;
  last_.damping_dissipation = dissipated_before + cross - initial_cross_;
  last_.fracture_dissipation = fracture;
  last_.friction_dissipation = friction;
  max_abs_work_ = std::max(max_abs_work_, std::abs(last_.external_work));
  const double created = kinetic + elastic + last_.damping_dissipation + last_.fracture_dissipation +
                         last_.friction_dissipation - last_.external_work - initial_energy_;
  last_.balance_error = created / std::max({std::abs(initial_energy_), max_abs_work_, energy_floor_});
  check_stability();
}

void FdemSolver::step() {
  const bool energy_step = energy_requested_ || step_count_ % options_.guard_interval == 0;
  energy_requested_ = false;
  energy_evaluated_ = energy_step;
  const double elastic = internal_forces_at_n(energy_step);
  double power_before, fluid_power_before = 0.0;
  {
    LogEventScope scope(events_.mech_boundary_forces);
    power_before = boundary_forces(time_);
    if (!pressure_.empty()) fluid_power_before = crack_pressure_power(), power_before += fluid_power_before;
    if (!pressure_.thermal_stress.empty()) power_before += thermal_power();
    for (size_t k = 0; k < constraints_.node.size(); ++k) {
      constraints_.v_prev_x[k] = nodes_.vx[constraints_.node[k]];
      constraints_.v_prev_y[k] = nodes_.vy[constraints_.node[k]];
    }
  }
  double kinetic = 0.0, dissipation = 0.0, cross = 0.0, vmax = 0.0, reaction_before = 0.0, reaction_after = 0.0;
  {
    LogEventScope scope(events_.mech_update);
    const bool damped = !damping_factor_.empty();
    if (energy_step)
      damped ? update<true, true>(kinetic, dissipation, cross, vmax)
             : update<true, false>(kinetic, dissipation, cross, vmax);
    else
      damped ? update<false, true>(kinetic, dissipation, cross, vmax)
             : update<false, false>(kinetic, dissipation, cross, vmax);
    apply_constraints(time_ + 0.5 * dt_, reaction_before, reaction_after, kinetic, dissipation, cross);
  }
  double power_after = 0.0;
  for (size_t e = 0; e < loads_.node0.size(); ++e) {
    const double* f = &loads_.force[4 * e];
    const int n0 = loads_.node0[e], n1 = loads_.node1[e];
    power_after += f[0] * nodes_.vx[n0] + f[1] * nodes_.vy[n0] + f[2] * nodes_.vx[n1] + f[3] * nodes_.vy[n1];
  }
  double fluid_power_after = 0.0;
  if (!pressure_.empty()) fluid_power_after = crack_pressure_power(), power_after += fluid_power_after;
  if (!pressure_.thermal_stress.empty()) power_after += thermal_power();
  const double fluid_work_at_n = fluid_work_ + 0.5 * dt_ * fluid_power_before;
  fluid_work_ += 0.5 * dt_ * (fluid_power_before + fluid_power_after);
  // Work consistent with E_n: through step n-1, plus the half of step n that precedes x_n.
  const double work_at_n = external_work_ + 0.5 * dt_ * (power_before + reaction_before);
  external_work_ += 0.5 * dt_ * (power_before + power_after + reaction_before + reaction_after);
  const double dissipated_before = damping_dissipation_;
  damping_dissipation_ += dissipation;
  if (energy_step) {
    last_.fluid_work = fluid_work_at_n;
    record_energies(kinetic, elastic, vmax, work_at_n, dissipated_before, cross);
  }
  time_ += dt_;
  ++step_count_;
  if (share_) share_->begin_exchange(nodes_), exchange_pending_ = true;
}

void FdemSolver::exchange_now() {
  share_->begin_exchange(nodes_);
  share_->end_exchange();
}

void FdemSolver::reduce(double* values, int count, MPI_Op op) const {
  if (share_) MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, op, share_->comm);
}

// Broken elements (each booked by one rank) and the reactions on every support, over all ranks.
void FdemSolver::reduce_booked_totals() {
  const size_t conditions = constraints_.reaction_x.size();
  std::vector<double> sums = {static_cast<double>(fracture_.broken_count), fracture_.broken_length[0],
                              fracture_.broken_length[1], fracture_.broken_length[2]};
  sums.insert(sums.end(), constraints_.reaction_x.begin(), constraints_.reaction_x.end());
  sums.insert(sums.end(), constraints_.reaction_y.begin(), constraints_.reaction_y.end());
  reduce(sums.data(), static_cast<int>(sums.size()), MPI_SUM);
  booked_.broken_count = std::lround(sums[0]);
  for (int mode = 0; mode < 3; ++mode) booked_.broken_length[mode] = sums[1 + mode];
  booked_.reaction_x.assign(sums.begin() + 4, sums.begin() + 4 + conditions);
  booked_.reaction_y.assign(sums.begin() + 4 + conditions, sums.end());
}

void FdemSolver::check_stability() {
  const double t = time_;
  const bool above_limit = options_.dt_allow_unstable && options_.dt_safety > 1.0;
  auto fail = [&](const std::string& what, const std::string& remedy) {
    const std::string hint = above_limit ? "-mech_dt_safety " + format_number(options_.dt_safety) +
                                               " is above the stable limit: lower it to 1 or less"
                                         : remedy;
    throw InstabilityError("mechanics became unstable at step " + std::to_string(step_count_) + " (t = " +
                           format_number(t) + " s): " + what + "; dt = " + format_number(dt_) + " s; try: " + hint);
  };
  const std::string integration = "lower -mech_dt_safety, refine or repair sliver triangles, or lower the penalty";
  if (!std::isfinite(last_.kinetic) || !std::isfinite(last_.elastic))
    fail("the kinetic or elastic energy is NaN/Inf", integration);
  // The conserved energy 1/2 v- M v+ + U stays balanced even for an unstable mode (v+ = -2.4 v-),
  // so the guard watches the positive 1/2 v+ M v+ and U instead. Stable runs keep them within a
  // few times the energy put in (1/(1 - (omega dt/2)^2) ~ 5 at safety 0.9).
  // The work through the end of this step counts too: a load applied at once puts its energy into v+.
  const double input = std::max({std::abs(initial_energy_), max_abs_work_, energy_floor_, std::abs(guard_work_)});
  const double grown = std::max(kinetic_plus_, last_.elastic);
  if (!std::isfinite(kinetic_plus_) || grown > 100.0 * input)
    fail("energy grew to " + format_number(grown) + " J/m with " + format_number(input) +
             " J/m put in (energy blow-up)",
         integration);
  // A slow instability (a mode that gains a little each step) can take many coupling steps to reach
  // the blow-up above while it already rules the results: stop once the scheme has made half the
  // energy put in. Stable runs stay far below (the suite's scenes 1e-7 to 1e-2; the kgd scene at 100 x
  // its coupling step, the coarsest that is accepted, 1.4e-2).
  if (options_.max_energy_error > 0.0 && last_.balance_error > options_.max_energy_error)
    fail("the energy balance is off by " + format_number(last_.balance_error) +
             " of the energy put in (energy created; -mech_max_energy_error " +
             format_number(options_.max_energy_error) + "), kinetic energy " + format_number(kinetic_plus_) +
             " J/m, largest speed " + format_number(last_.max_velocity) + " m/s",
         energy_hint_);
}

void FdemSolver::internal_forces(bool triangles, bool cracks, std::vector<double>& fx,
                                     std::vector<double>& fy) const {
  settled();
  fx.assign(topology_.node_count(), 0.0);
  fy.assign(topology_.node_count(), 0.0);
  if (triangles) triangle_forces<false>(nodes_.x.data(), nodes_.y.data(), fx.data(), fy.data(), true);
  if (cracks) crack_forces<false>(nodes_.x.data(), nodes_.y.data(), fx.data(), fy.data(), true);
}

CrackState FdemSolver::crack_state(int c) const {
  if (!options_.fracturing) return CrackState::Intact;
  if (fracture_.broken[2 * c] && fracture_.broken[2 * c + 1]) return CrackState::Broken;
  return fracture_.broken[2 * c] || fracture_.broken[2 * c + 1] || fracture_.damage[2 * c] > 0 ||
                 fracture_.damage[2 * c + 1] > 0
             ? CrackState::Yielded
             : CrackState::Intact;
}

double FdemSolver::crack_damage(int c) const {
  if (!options_.fracturing) return 0.0;
  const auto end_damage = [&](int k) { return fracture_.broken[k] ? 1.0 : fracture_.damage[k]; };
  return std::max(end_damage(2 * c), end_damage(2 * c + 1));
}

double FdemSolver::crack_aperture(int c) const {
  const CrackState state = crack_state(c);
  if (state == CrackState::Intact || (state == CrackState::Yielded && !options_.aperture_on_yield)) return 0.0;
  double opening, slip;
  crack_opening_slip(c, opening, slip);
  return std::max(opening, 0.0) + options_.residual_aperture;
}

void FdemSolver::boundary_reaction(int condition, double& rx, double& ry) const {
  rx = (share_ ? booked_.reaction_x : constraints_.reaction_x).at(condition);
  ry = (share_ ? booked_.reaction_y : constraints_.reaction_y).at(condition);
}

}  // namespace hydrofrac
