#include "hydrofrac/mech/solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/mech/heterogeneity.hpp"

namespace hydrofrac {

namespace {
// pn = 100 E: the intact crack elements slow the P wave by 1.7 % (10 E: 10.8 %), tests/verification.
constexpr double kDefaultPenaltyFactor = 100.0;

template <class T>
std::size_t vector_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
}  // namespace

FdemSolver::FdemSolver(MPI_Comm comm, const ContinuumMesh& mesh, const FdemTopology& topology, MechOptions options,
                       const PieceShare* share)
    : comm_(comm), mesh_(mesh), topology_(topology), options_(std::move(options)), share_(share),
      events_(log_events()) {
  LogEventScope scope(events_.mech_setup);
  if (!share_) {
    triangle_runs_.push_back({0, topology_.triangle_count});
  } else {
    for (int t = 0; t < topology_.triangle_count; ++t)
      if (share_->owned[t] && (triangle_runs_.empty() || triangle_runs_.back().second != t))
        triangle_runs_.push_back({t, t + 1});
      else if (share_->owned[t])
        triangle_runs_.back().second = t + 1;
  }
  setup_triangles();
  setup_cracks();
  if (options_.fracturing) setup_fracture();
  setup_loads();
  setup_constraints();
  scale_masses(options_.mass_scaling_dt);
  compute_stable_step();
  if (options_.mass_scaling_dt > 0.0) rescale_to_target();
  setup_damping();
  if (options_.contact_full) {
    double longest = 0.0;
    for (int e = 0; e < mesh_.edge_count(); ++e) {
      const int a = mesh_.edge_vertices[2 * e], b = mesh_.edge_vertices[2 * e + 1];
      longest = std::max(longest, std::hypot(mesh_.vertex_x[b] - mesh_.vertex_x[a], mesh_.vertex_y[b] - mesh_.vertex_y[a]));
    }
    // Several nodes may press on one edge at once (every FDEM copy of a vertex), so the contact
    // default is 10 E, a tenth of the crack penalty, to stay inside the stable step.
    double e_max = 0.0;
    for (const Material& m : options_.materials) e_max = std::max(e_max, m.youngs_modulus);
    const double penalty = options_.contact_penalty > 0 ? options_.contact_penalty : 10.0 * e_max;
    contact_ = std::make_unique<Contact>(topology_, penalty, std::tan(options_.contact_friction_angle * M_PI / 180.0),
                                         1.25 * longest);  // 25 % room for deformation
  }
}

void FdemSolver::setup_triangles() {
  const int n_tri = topology_.triangle_count, n_node = topology_.node_count();
  for (auto* v : {&nodes_.x, &nodes_.y, &nodes_.ref_x, &nodes_.ref_y, &nodes_.vx, &nodes_.vy, &nodes_.fx, &nodes_.fy,
                  &nodes_.inv_mass})
    v->assign(n_node, 0.0);
  for (auto* v : {&tri_.dinv00, &tri_.dinv01, &tri_.dinv10, &tri_.dinv11, &tri_.area}) v->resize(n_tri);
  tri_.material.assign(n_tri, 0);
  for (const Material& m : options_.materials) {
    constants_.lambda.push_back(m.lame_lambda());
    constants_.shear.push_back(m.shear_modulus());
  }
  std::vector<int> region_material(mesh_.region_names.size(), 0);
  const auto& minerals = options_.grains.minerals;  // grain minerals are materials but not mesh regions
  for (size_t k = 1; k < options_.materials.size(); ++k)
    if (std::find(minerals.begin(), minerals.end(), options_.materials[k].region) == minerals.end())
      region_material[mesh_.region_index(options_.materials[k].region, "mech_region_")] = static_cast<int>(k);
  for (int t = 0; t < n_tri; ++t) {
    for (int k = 0; k < 3; ++k) {
      int n = 3 * t + k, v = topology_.node_vertex[n];
      nodes_.x[n] = nodes_.ref_x[n] = mesh_.vertex_x[v];
      nodes_.y[n] = nodes_.ref_y[n] = mesh_.vertex_y[v];
    }
    const int i = 3 * t;
    double e1x = nodes_.ref_x[i + 1] - nodes_.ref_x[i], e1y = nodes_.ref_y[i + 1] - nodes_.ref_y[i];
    double e2x = nodes_.ref_x[i + 2] - nodes_.ref_x[i], e2y = nodes_.ref_y[i + 2] - nodes_.ref_y[i];
    double det = e1x * e2y - e2x * e1y;  // twice the area, > 0 (checked by the mesh)
    tri_.dinv00[t] = e2y / det;
    tri_.dinv01[t] = -e2x / det;
    tri_.dinv10[t] = -e1y / det;
    tri_.dinv11[t] = e1x / det;
    tri_.area[t] = 0.5 * det;
    tri_.material[t] = region_material[mesh_.triangle_region[t]];
    double node_mass = options_.materials[tri_.material[t]].density * tri_.area[t] / 3.0;
    for (int k = 0; k < 3; ++k) nodes_.inv_mass[i + k] = 1.0 / node_mass;
  }
  if (options_.grains.count > 0 || mesh_.grain_count > 0) {
    // Decomposed: drawn on the whole mesh (the seeds fill its box, minerals go by its grains' areas).
    const GrainSample grains = make_grains(share_ ? *share_->whole_mesh : mesh_, options_);
    triangle_grain_.resize(n_tri);
    for (int t = 0; t < n_tri; ++t) {
      const int whole = share_ ? share_->global_triangle[t] : t;
      triangle_grain_[t] = grains.triangle_grain[whole];
      if (grains.triangle_material[whole] < 0) continue;  // outside the grains' surface: its region's material
      tri_.material[t] = grains.triangle_material[whole];
      const double node_mass = options_.materials[tri_.material[t]].density * tri_.area[t] / 3.0;
      for (int k = 0; k < 3; ++k) nodes_.inv_mass[3 * t + k] = 1.0 / node_mass;
    }
  }
  if (options_.insitu_on) {
    tri_.s0xx.assign(n_tri, options_.insitu_stress[0]);
    tri_.s0yy.assign(n_tri, options_.insitu_stress[1]);
    tri_.s0xy.assign(n_tri, options_.insitu_stress[2]);
  }
}

void FdemSolver::setup_cracks() {
  double e_max = 0.0;
  for (const Material& m : options_.materials) e_max = std::max(e_max, m.youngs_modulus);
  penalty_normal_ = options_.penalty_normal > 0 ? options_.penalty_normal : kDefaultPenaltyFactor * e_max;
  penalty_tangential_ = options_.penalty_tangential > 0 ? options_.penalty_tangential : penalty_normal_;
  if (options_.softening.plastic_shear) pristine_shear_reach_ = 1.0, pristine_shear_curvature_ = 0.0;
  const int n = topology_.crack_count();
  crack_.length.resize(n);
  if (options_.insitu_on) {
    crack_.t0n.resize(n);
    crack_.t0t.resize(n);
  }
  const double* s = options_.insitu_stress;
  for (int c = 0; c < n; ++c) {
    int a0 = topology_.crack_a0[c], a1 = topology_.crack_a1[c];
    double tx = nodes_.ref_x[a1] - nodes_.ref_x[a0], ty = nodes_.ref_y[a1] - nodes_.ref_y[a0];
    double length = std::hypot(tx, ty);
    crack_.length[c] = length;
    if (!options_.insitu_on) continue;
    tx /= length;
    ty /= length;
    double nx = ty, ny = -tx;  // from triangle A into triangle B
    double trx = s[0] * nx + s[2] * ny, try_ = s[2] * nx + s[1] * ny;  // traction sigma0 . n
    crack_.t0n[c] = trx * nx + try_ * ny;
    crack_.t0t[c] = trx * tx + try_ * ty;
  }
}

// Strength per crack element (the weaker side of an interface), softening lengths from G, the
// gap that carries the in-situ traction, and embedded curves as joints.
void FdemSolver::setup_fracture() {
  const int n = topology_.crack_count();
  Fracture& f = fracture_;
  for (auto* v : {&f.tensile, &f.cohesion, &f.tan_internal, &f.tan_residual, &f.residual_cohesion,
                  &f.opening_softening, &f.slip_softening, &f.inv_length, &f.inv_8_tensile_length,
                  &f.cohesion_length})
    v->resize(n);
  for (int c = 0; c < n; ++c) f.inv_length[c] = 1.0 / crack_.length[c];
  f.damage.assign(2 * n, 0.0);
  f.plastic_slip.assign(2 * n, 0.0);
  f.broken.assign(2 * n, 0);
  f.pristine.assign(n, 1);
  f.active.assign(n, 0);
  if (options_.curve_strength_group.size() != options_.curve_strengths.size())
    throw Error("curve strengths were not resolved against the mesh (call resolve_mech_options)");
  const SofteningCurve& curve = options_.softening;
  // The scatter is drawn for the whole mesh's crack elements, so that every piece draws the same.
  const std::vector<double> scatter =
      options_.weibull_modulus > 0
          ? weibull_factors(share_ ? share_->global_crack_count : n, options_.weibull_modulus, options_.weibull_seed)
          : std::vector<double>();
  for (int c = 0; c < n; ++c) {
    const bool weak_plane = assign_crack_strength(c, scatter.empty() ? 1.0 : scatter[share_ ? share_->global_crack[c] : c]);
    if (topology_.crack_preexisting[c] && options_.preexisting_joints && !weak_plane) {
      f.broken[2 * c] = f.broken[2 * c + 1] = 1;
      f.pristine[c] = 0;
      f.active[f.active_count++] = c;
    }
  }
  if (options_.insitu_on) setup_fracture_prestress();
  if (options_.joint_aperture > 0.0) setup_joint_gap();
  f.initial_energy = 0.0;
  for (int c = 0; c < n; ++c)
    for (int end = 0; end < 2; ++end) {
      CrackPointState point{f.damage[2 * c + end], f.plastic_slip[2 * c + end], f.broken[2 * c + end] != 0};
      f.initial_energy += booked_weight(c) * 0.5 * crack_.length[c] *
                          cohesive_energy(curve, crack_strength(c), penalty_normal_ / crack_.length[c],
                                          penalty_tangential_ / crack_.length[c],
                                          f.opening0.empty() ? 0.0 : f.opening0[c], f.slip0.empty() ? 0.0 : f.slip0[c],
                                          point);
    }
}

// The strength of crack element c: an embedded curve's own (a weak plane when it sets an intact
// property: returns true; a joint of its own friction when it sets only residual ones), else its
// material pair's (with conforming grains only between two grains: inside one it is the mineral's
// own), else the weaker side's; times the scatter and bedding factors.
bool FdemSolver::assign_crack_strength(int c, double scatter) {
  Fracture& f = fracture_;
  const int ta = topology_.crack_a0[c] / 3, tb = topology_.crack_b0[c] / 3;
  const Material& ma = options_.materials[tri_.material[ta]];
  const Material& mb = options_.materials[tri_.material[tb]];
  const bool intragranular = mesh_.grain_count > 0 && triangle_grain_[ta] >= 0 && triangle_grain_[ta] == triangle_grain_[tb];
  const PairStrength* pair = nullptr;
  for (const PairStrength& p : options_.pairs)
    if (!intragranular &&
        ((p.first == ma.region && p.second == mb.region) || (p.first == mb.region && p.second == ma.region)))
      pair = &p;
  bool weak_plane = false, own_curve = false;
  if (topology_.crack_preexisting[c]) {
    const int group = mesh_.edge_curve_group[topology_.crack_edge[c]];
    for (size_t k = 0; k < options_.curve_strengths.size(); ++k)
      if (options_.curve_strength_group[k] == group)
        pair = &options_.curve_strengths[k], own_curve = true, weak_plane = sets_intact_strength(*pair);
  }
  auto pick = [&](double PairStrength::*field, double Material::*property) {
    return pair && !std::isnan(pair->*field) ? pair->*field : std::min(ma.*property, mb.*property);
  };
  const double degrees = M_PI / 180.0;
  double factor = scatter;
  if (options_.bedding_on) {
    const double dx = nodes_.ref_x[topology_.crack_a1[c]] - nodes_.ref_x[topology_.crack_a0[c]];
    const double dy = nodes_.ref_y[topology_.crack_a1[c]] - nodes_.ref_y[topology_.crack_a0[c]];
    factor *= bedding_factor(std::atan2(dy, dx), options_.bedding_angle * degrees, options_.bedding_ratio);
  }
  f.tensile[c] = factor * pick(&PairStrength::tensile_strength, &Material::tensile_strength);
  f.cohesion[c] = factor * pick(&PairStrength::cohesion, &Material::cohesion);
  f.tan_internal[c] = std::tan(pick(&PairStrength::friction_angle, &Material::friction_angle) * degrees);
  f.tan_residual[c] =
      std::tan(pick(&PairStrength::residual_friction_angle, &Material::residual_friction_angle) * degrees);
  f.residual_cohesion[c] = pick(&PairStrength::residual_cohesion, &Material::residual_cohesion);
  f.inv_8_tensile_length[c] = 1.0 / (8.0 * f.tensile[c] * crack_.length[c]);
  f.cohesion_length[c] = f.cohesion[c] * crack_.length[c];
  // G scales with the strength so that scatter and bedding keep the critical openings.
  const double length = crack_.length[c], kn = penalty_normal_ / length, kt = penalty_tangential_ / length;
  const double gi = factor * pick(&PairStrength::fracture_energy_mode1, &Material::fracture_energy_mode1);
  const double gii = factor * pick(&PairStrength::fracture_energy_mode2, &Material::fracture_energy_mode2);
  f.opening_softening[c] = softening_length(options_.softening, gi, f.tensile[c], 2.0 * f.tensile[c] / kn);
  f.slip_softening[c] = options_.softening.plastic_shear
                            ? plastic_slip_softening(options_.softening, gii, f.cohesion[c])
                            : softening_length(options_.softening, gii, f.cohesion[c], 2.0 * f.cohesion[c] / kt);
  if (f.opening_softening[c] > 0.0 && f.slip_softening[c] > 0.0) return weak_plane;
  const Material& weak = ma.tensile_strength <= mb.tensile_strength ? ma : mb;
  const std::string prefix = weak_plane            ? "mech_curve_" + pair->first + "_"
                             : pair && !own_curve ? "mech_pair_" + pair->first + "_" + pair->second + "_"
                             : weak.region.empty() ? "mech_"
                                                   : "mech_region_" + weak.region + "_";
  throw InputError("option -" + prefix + "fracture_energy_mode" + (f.opening_softening[c] <= 0.0 ? "1" : "2") +
                   " is too small for the pre-peak branch of this penalty on a " + format_number(length) +
                   " m element: G must exceed (4/3) f^2 L / pn; raise G or -mech_penalty_normal");
}

// The gap at which the crack law gives the in-situ traction (inverse of the pre-peak branches).
void FdemSolver::setup_fracture_prestress() {
  Fracture& f = fracture_;
  const int n = topology_.crack_count();
  f.opening0.assign(n, 0.0);
  f.slip0.assign(n, 0.0);
  for (int c = 0; c < n; ++c) {
    const double length = crack_.length[c], kn = penalty_normal_ / length, kt = penalty_tangential_ / length;
    const double sigma = crack_.t0n[c], tau = crack_.t0t[c];
    if (f.broken[2 * c]) {
      f.opening0[c] = std::min(sigma, 0.0) / kn;
      f.slip0[c] = tau / kt;
      continue;
    }
    if (sigma >= f.tensile[c] || std::abs(tau) >= f.cohesion[c] + std::max(0.0, -sigma) * f.tan_internal[c])
      throw InputError("option -mech_insitu_stress: the initial stress exceeds the crack-element strength "
                       "(tension >= ft or shear >= c + sigma_n tan(phi_i)); the rock would fail before t = 0");
    const double delta_p = 2.0 * f.tensile[c] / kn;
    f.opening0[c] = sigma < 0.0 ? sigma / kn : delta_p * (1.0 - std::sqrt(1.0 - sigma / f.tensile[c]));
    const double fs = f.cohesion[c] + std::max(0.0, -sigma) * f.tan_internal[c], slip_p = 2.0 * fs / kt;
    const double ygeo = std::copysign(slip_p * (1.0 - std::sqrt(1.0 - std::abs(tau) / fs)), tau);
    f.slip0[c] = options_.softening.plastic_shear ? tau / kt : ygeo;  // plastic: linear up to fs
  }
}

// Pre-existing joints open by -mech_joint_aperture: the gap enters the crack law as an offset of the
// opening (as the in-situ gap does), so the faces carry nothing until it has closed.
void FdemSolver::setup_joint_gap() {
  Fracture& f = fracture_;
  const int n = topology_.crack_count();
  f.joint_gap.assign(n, 0.0);
  if (f.opening0.empty()) f.opening0.assign(n, 0.0), f.slip0.assign(n, 0.0);
  for (int c = 0; c < n; ++c)
    if (topology_.crack_preexisting[c] && f.broken[2 * c]) {
      f.joint_gap[c] = options_.joint_aperture;
      f.opening0[c] += options_.joint_aperture;
    }
}

void FdemSolver::process_zone(double h, double& short_crack, double& long_crack) const {
  // What breaks first (lowest ft: a material, or an embedded curve with its own strength) sets the
  // zone; a strong platen or inclusion does not.
  const Material* weakest = &options_.materials[0];
  for (const Material& m : options_.materials)
    if (m.tensile_strength < weakest->tensile_strength) weakest = &m;
  double tensile = weakest->tensile_strength, energy = weakest->fracture_energy_mode1;
  for (const PairStrength& c : options_.curve_strengths) {
    const double ft = std::isnan(c.tensile_strength) ? options_.materials[0].tensile_strength : c.tensile_strength;
    if (ft < tensile)
      tensile = ft, energy = std::isnan(c.fracture_energy_mode1) ? options_.materials[0].fracture_energy_mode1
                                                                 : c.fracture_energy_mode1;
  }
  const double E = weakest->youngs_modulus;
  const double delta_p = 2.0 * tensile * h / penalty_normal_;
  const double delta_c = delta_p + softening_length(options_.softening, energy, tensile, delta_p);
  short_crack = E * delta_c / (4.0 * tensile);
  long_crack = M_PI * E * delta_c / (32.0 * tensile);
}

CrackStrength FdemSolver::crack_strength(int c) const {
  const Fracture& f = fracture_;
  return {f.tensile[c],          f.cohesion[c],          f.tan_internal[c],  f.tan_residual[c],
          f.residual_cohesion[c], f.opening_softening[c], f.slip_softening[c]};
}

void FdemSolver::setup_loads() {
  std::vector<int> group_condition(mesh_.curve_groups.size(), -1);
  for (size_t k = 0; k < options_.boundary_conditions.size(); ++k) {
    int& slot = group_condition[options_.boundary_conditions[k].curve_group];
    if (slot >= 0)
      throw InputError("boundary '" + options_.boundary_conditions[k].boundary + "' has two conditions");
    slot = static_cast<int>(k);
  }
  for (int b = 0; b < topology_.boundary_edge_count(); ++b) {
    int group = topology_.boundary_group[b];
    int condition = group >= 0 ? group_condition[group] : -1;
    BcKind kind = condition >= 0 ? options_.boundary_conditions[condition].kind : BcKind::Free;
    bool loaded = kind == BcKind::Traction || kind == BcKind::Pressure;
    bool insitu = options_.insitu_on && !(condition >= 0 && kind == BcKind::Free);
    if (!loaded && !insitu) continue;
    int n0 = topology_.boundary_node0[b], n1 = topology_.boundary_node1[b];
    if (!node_owned(n0)) continue;  // a ghost's edge: its owner loads it
    double dx = nodes_.ref_x[n1] - nodes_.ref_x[n0], dy = nodes_.ref_y[n1] - nodes_.ref_y[n0];
    double length = std::hypot(dx, dy);
    loads_.node0.push_back(n0);
    loads_.node1.push_back(n1);
    loads_.condition.push_back(loaded ? condition : -1);
    loads_.length.push_back(length);
    loads_.nx.push_back(dy / length);
    loads_.ny.push_back(-dx / length);
  }
  loads_.force.assign(4 * loads_.node0.size(), 0.0);
}

void FdemSolver::setup_constraints() {
  const auto& bcs = options_.boundary_conditions;
  // Per boundary node and component: the condition that prescribes it, or -1 (a map: two arrays over
  // every node cost 24 bytes a triangle that the allocator keeps after set-up).
  std::map<int, std::array<int, 2>> owners_of;
  auto claim = [&](int& owner, int k) {
    bool both_fixed = owner >= 0 && !(bcs[owner].kind >= BcKind::Velocity) && !(bcs[k].kind >= BcKind::Velocity);
    if (owner >= 0 && owner != k && !both_fixed)
      throw InputError("boundaries '" + bcs[owner].boundary + "' and '" + bcs[k].boundary +
                       "' prescribe different motions of the same component at a common vertex");
    owner = k;
  };
  // A condition moves the FDEM nodes of its boundary edges (in the triangles that own them). A node
  // of a triangle that only touches the boundary at a vertex stays free, held by its crack elements:
  // so the two sides of a joint that reaches the boundary can follow different conditions.
  std::vector<int> group_condition(mesh_.curve_groups.size(), -1);
  for (int k = 0; k < static_cast<int>(bcs.size()); ++k)
    if (bcs[k].is_displacement()) group_condition[bcs[k].curve_group] = k;
  for (int e = 0; e < topology_.boundary_edge_count(); ++e) {
    const int group = topology_.boundary_group[e];
    const int k = group >= 0 ? group_condition[group] : -1;
    if (k < 0 || !node_owned(topology_.boundary_node0[e])) continue;  // a ghost's edge: its owner's
    for (int node : {topology_.boundary_node0[e], topology_.boundary_node1[e]}) {
      auto& owners = owners_of.try_emplace(node, std::array<int, 2>{-1, -1}).first->second;
      if (bcs[k].constrains_x()) claim(owners[0], k);
      if (bcs[k].constrains_y()) claim(owners[1], k);
    }
  }
  for (const auto& [node, owners] : owners_of)  // in node order
    if (owners[0] >= 0 || owners[1] >= 0) {
      constraints_.node.push_back(node);
      constraints_.condition_x.push_back(owners[0]);
      constraints_.condition_y.push_back(owners[1]);
    }
  constraints_.v_prev_x.assign(constraints_.node.size(), 0.0);
  constraints_.v_prev_y.assign(constraints_.node.size(), 0.0);
  constraints_.reaction_x.assign(bcs.size(), 0.0);
  constraints_.reaction_y.assign(bcs.size(), 0.0);
  booked_.reaction_x.assign(bcs.size(), 0.0);
  booked_.reaction_y.assign(bcs.size(), 0.0);
}

// Mass scaling for quasi-static runs: uniform (-mech_mass_scaling), then selective: each triangle whose
// own stable step (CST h/c_p, or its penalty spring 2 sqrt(m/pn)) is below -mech_mass_scaling_dt gets
// the mass that reaches it. Both estimates grow as sqrt(m). Gravity keeps the true masses.
void FdemSolver::scale_masses(double target) {
  if (options_.mass_scaling == 1.0 && options_.mass_scaling_dt <= 0.0) return;
  const int n_node = topology_.node_count();
  true_mass_.resize(n_node);
  double true_total = 0.0, scaled_total = 0.0;
  for (int i = 0; i < n_node; ++i) true_mass_[i] = 1.0 / nodes_.inv_mass[i];
  mass_factor_.assign(topology_.triangle_count, 1.0);
  for (int t = 0; t < topology_.triangle_count; ++t) {
    const int i = 3 * t;
    double factor = options_.mass_scaling;
    if (target > 0.0) {
      double longest = 0.0;
      for (int k = 0; k < 3; ++k) {
        const int a = i + k, b = i + (k + 1) % 3;
        longest = std::max(longest, std::hypot(nodes_.ref_x[b] - nodes_.ref_x[a], nodes_.ref_y[b] - nodes_.ref_y[a]));
      }
      const double mass = factor * true_mass_[i];
      const double cfl = 2.0 * tri_.area[t] / longest / options_.materials[tri_.material[t]].p_wave_speed() *
                         std::sqrt(factor);
      const double spring = 2.0 * std::sqrt(mass / std::max(penalty_normal_, penalty_tangential_));
      const double own = std::min(cfl, spring);
      if (own < target) factor *= (target / own) * (target / own);
    }
    for (int k = 0; k < 3; ++k) nodes_.inv_mass[i + k] = 1.0 / (factor * true_mass_[i + k]);
    mass_factor_[t] = factor;
    if (!node_owned(i)) continue;  // a decomposed run's ghosts are another rank's
    true_total += 3.0 * true_mass_[i];
    scaled_total += 3.0 * factor * true_mass_[i];
  }
  double totals[2] = {true_total, scaled_total};
  reduce(totals, 2, MPI_SUM);
  added_mass_fraction_ = totals[1] / totals[0] - 1.0;
  if (!options_.gravity_on) true_mass_.clear(), true_mass_.shrink_to_fit();
}

// The element estimates miss the assembled spectrum (by 0.7 on a graded bar, and the highest mode may
// sit in a triangle the estimates left alone): scale again to a target raised by the shortfall, twice
// at most, so the assembled (Lanczos) step reaches -mech_mass_scaling_dt.
void FdemSolver::rescale_to_target() {
  double element_target = options_.mass_scaling_dt;
  for (int pass = 0; pass < 3 && stable_.lanczos < 0.999 * options_.mass_scaling_dt; ++pass) {
    element_target *= options_.mass_scaling_dt / stable_.lanczos;
    for (int t = 0; t < topology_.triangle_count; ++t)  // back to the true masses
      for (int k = 0; k < 3; ++k) nodes_.inv_mass[3 * t + k] *= mass_factor_[t];
    scale_masses(element_target);
    compute_stable_step();
  }
}

void FdemSolver::set_damping(double mu) {
  options_.damping = mu;
  options_.damping_critical = -1.0;
  setup_damping();
}

double FdemSolver::stiffest_impedance() const {
  double stiffest = 0.0;
  for (const Material& m : options_.materials) stiffest = std::max(stiffest, std::sqrt(m.density * m.youngs_modulus));
  return stiffest;
}

void FdemSolver::use_time_step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw Error("internal: a time step of " + format_number(dt) + " s");
  dt_ = stable_.used = dt;
  setup_damping();  // its factor holds dt
}

void FdemSolver::setup_damping() {
  damping_ = options_.damping;
  if (options_.damping_critical > 0)
    damping_ = options_.damping_critical * 2.0 * (share_ ? share_->mean_edge_length : mesh_.mean_edge_length()) *
               stiffest_impedance();
  if (damping_ > 0) {
    damping_factor_.resize(topology_.node_count());
    for (int n = 0; n < topology_.node_count(); ++n) damping_factor_[n] = 0.5 * damping_ * dt_ * nodes_.inv_mass[n];
  }
}

std::size_t FdemSolver::state_bytes() const {
  std::size_t bytes = 0;
  for (const auto* v : {&nodes_.x, &nodes_.y, &nodes_.ref_x, &nodes_.ref_y, &nodes_.vx, &nodes_.vy, &nodes_.fx,
                        &nodes_.fy, &nodes_.inv_mass, &tri_.dinv00, &tri_.dinv01, &tri_.dinv10, &tri_.dinv11,
                        &tri_.area, &tri_.s0xx, &tri_.s0yy, &tri_.s0xy, &crack_.length, &crack_.t0n, &crack_.t0t,
                        &fracture_.tensile, &fracture_.cohesion, &fracture_.tan_internal, &fracture_.tan_residual,
                        &fracture_.residual_cohesion, &fracture_.opening_softening, &fracture_.slip_softening, &fracture_.inv_length,
                        &fracture_.inv_8_tensile_length, &fracture_.cohesion_length,
                        &fracture_.damage, &fracture_.plastic_slip, &fracture_.opening0, &fracture_.slip0,
                        &loads_.length, &loads_.nx, &loads_.ny, &loads_.force, &damping_factor_, &true_mass_, &mass_factor_})
    bytes += vector_bytes(*v);
  bytes += vector_bytes(fracture_.broken) + vector_bytes(fracture_.pristine) + vector_bytes(fracture_.active) + vector_bytes(tri_.material) + vector_bytes(loads_.node0) + vector_bytes(loads_.node1) +
           vector_bytes(loads_.condition) + vector_bytes(constraints_.node) + vector_bytes(constraints_.condition_x) +
           vector_bytes(constraints_.condition_y);
  return bytes + topology_.bytes();
}

}  // namespace hydrofrac
