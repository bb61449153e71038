#include "hydrofrac/mech/options.hpp"

#include "hydrofrac/mech/heterogeneity.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/mech/heterogeneity.hpp"

namespace hydrofrac {

double Material::lame_lambda() const {
  return youngs_modulus * poisson_ratio / ((1.0 + poisson_ratio) * (1.0 - 2.0 * poisson_ratio));
}
double Material::shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
double Material::p_wave_speed() const { return std::sqrt((lame_lambda() + 2.0 * shear_modulus()) / density); }

double BoundaryCondition::factor(double t) const {
  switch (shape) {
    case BcShape::Constant: return 1.0;
    case BcShape::Ramp: return t >= shape_time ? 1.0 : t / shape_time;
    case BcShape::Pulse: return t >= shape_time ? 0.0 : std::sin(M_PI * t / shape_time);
  }
  return 1.0;
}

bool BoundaryCondition::constrains_x() const {
  return kind == BcKind::Fixed || kind == BcKind::FixedX || kind == BcKind::Velocity || kind == BcKind::VelocityX ||
         kind == BcKind::StrainRate;
}
bool BoundaryCondition::constrains_y() const {
  return kind == BcKind::Fixed || kind == BcKind::FixedY || kind == BcKind::Velocity || kind == BcKind::VelocityY ||
         kind == BcKind::StrainRate;
}

// A strain rate moves the boundary with the affine field v = L x, L = [[exx, exy], [exy, eyy]] (no spin).
double BoundaryCondition::velocity(int axis, double x, double y) const {
  if (kind == BcKind::StrainRate) return axis == 0 ? value[0] * x + value[2] * y : value[2] * x + value[1] * y;
  return kind >= BcKind::Velocity && kind <= BcKind::VelocityY ? value[axis] : 0.0;
}

namespace {
const char* kBcGrammar =
    "allowed: free | fixed | fixed_x | fixed_y | velocity VX VY | velocity_x V | velocity_y V | "
    "strain_rate EXX EYY EXY | traction TX TY | pressure P, optionally followed by 'ramp T' or 'pulse T' "
    "(m/s, 1/s, Pa, s)";

struct BcKindInfo {
  const char* word;
  BcKind kind;
  int values;
};
const BcKindInfo kBcKinds[] = {{"free", BcKind::Free, 0},          {"fixed", BcKind::Fixed, 0},
                               {"fixed_x", BcKind::FixedX, 0},     {"fixed_y", BcKind::FixedY, 0},
                               {"velocity", BcKind::Velocity, 2},  {"velocity_x", BcKind::VelocityX, 1},
                               {"velocity_y", BcKind::VelocityY, 1}, {"strain_rate", BcKind::StrainRate, 3},
                               {"traction", BcKind::Traction, 2},
                               {"pressure", BcKind::Pressure, 1}};
}  // namespace

void resolve_boundary_condition(BoundaryCondition& bc, const ContinuumMesh& mesh) {
  const std::string option = "mech_bc_" + bc.boundary;
  bc.curve_group = mesh.curve_group_index(bc.boundary, option.c_str());
  const CurveGroup& group = mesh.curve_groups[bc.curve_group];
  // A rank's piece of a decomposed mesh (mech/decomposition.hpp) may hold none of the curve: nothing to hold.
  if (group.boundary_edge_count == 0 && group.embedded_edge_count > 0)
    throw InputError("option -" + option + ": curve '" + bc.boundary +
                     "' lies inside the mesh (an embedded fracture), not on its boundary");
}

BoundaryCondition parse_boundary_condition(const std::string& boundary, const std::string& text,
                                           const ContinuumMesh& mesh) {
  BoundaryCondition bc = parse_boundary_condition(boundary, text);
  resolve_boundary_condition(bc, mesh);
  return bc;
}

BoundaryCondition parse_boundary_condition(const std::string& boundary, const std::string& text) {
  const std::string option = "mech_bc_" + boundary;
  auto fail = [&](const std::string& why) -> BoundaryCondition {
    throw InputError("option -" + option + " = '" + text + "': " + why + "; " + kBcGrammar);
  };
  BoundaryCondition bc;
  bc.boundary = boundary;
  std::istringstream words(text);
  std::string word;
  if (!(words >> word)) return fail("empty condition");
  const BcKindInfo* info = nullptr;
  for (const auto& k : kBcKinds)
    if (word == k.word) info = &k;
  if (!info) return fail("unknown kind '" + word + "'");
  bc.kind = info->kind;
  for (int i = 0; i < info->values; ++i) {
    std::string number;
    if (!(words >> number)) return fail("'" + word + "' needs " + std::to_string(info->values) + " value(s)");
    char* end = nullptr;
    bc.value[i] = std::strtod(number.c_str(), &end);
    if (*end != '\0' || !std::isfinite(bc.value[i])) return fail("'" + number + "' is not a number");
  }
  if (bc.kind == BcKind::VelocityY) std::swap(bc.value[0], bc.value[1]);
  if (words >> word) {
    if (word == "ramp") bc.shape = BcShape::Ramp;
    else if (word == "pulse") bc.shape = BcShape::Pulse;
    else return fail("unexpected '" + word + "'");
    std::string number;
    if (!(words >> number)) return fail("'" + word + "' needs a duration in s");
    char* end = nullptr;
    bc.shape_time = std::strtod(number.c_str(), &end);
    if (*end != '\0' || !(bc.shape_time > 0)) return fail("duration '" + number + "' must be a number > 0 s");
    if (words >> word) return fail("unexpected '" + word + "'");
  }
  return bc;
}

namespace {
PetscErrorCode read_material(PetscOptionItems* PetscOptionsObject, const std::string& prefix, Material& m,
                             bool& any_set) {
  PetscBool set = PETSC_FALSE;
  PetscFunctionBeginUser;
  any_set = false;
  PetscCall(PetscOptionsReal(("-" + prefix + "youngs_modulus").c_str(), "Young's modulus (Pa)", "",
                             m.youngs_modulus, &m.youngs_modulus, &set));
  any_set |= set;
  PetscCall(PetscOptionsReal(("-" + prefix + "poisson_ratio").c_str(), "Poisson's ratio (-), in (-1, 0.5)", "",
                             m.poisson_ratio, &m.poisson_ratio, &set));
  any_set |= set;
  PetscCall(PetscOptionsReal(("-" + prefix + "density").c_str(), "Density (kg/m3)", "", m.density, &m.density, &set));
  any_set |= set;
  struct {
    const char* name;
    const char* help;
    double* value;
  } fracture[] = {
      {"tensile_strength", "Crack-element tensile strength ft (Pa)", &m.tensile_strength},
      {"cohesion", "Crack-element cohesion c of fs = c + sigma_n tan(phi_i) (Pa)", &m.cohesion},
      {"friction_angle", "Internal friction angle phi_i (degrees)", &m.friction_angle},
      {"residual_friction_angle", "Friction angle of a broken element (joint) phi_r (degrees)",
       &m.residual_friction_angle},
      {"residual_cohesion", "Cohesion of a broken element (joint) (Pa)", &m.residual_cohesion},
      {"fracture_energy_mode1", "Mode I fracture energy GIc (J/m2)", &m.fracture_energy_mode1},
      {"fracture_energy_mode2", "Mode II fracture energy GIIc (J/m2)", &m.fracture_energy_mode2},
  };
  for (auto& f : fracture) {
    PetscCall(PetscOptionsReal(("-" + prefix + f.name).c_str(), f.help, "", *f.value, f.value, &set));
    any_set |= set;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

const char* const kFractureProperties[] = {"tensile_strength",        "cohesion",          "friction_angle",
                                           "residual_friction_angle", "residual_cohesion", "fracture_energy_mode1",
                                           "fracture_energy_mode2"};
const char* const kElasticProperties[] = {"youngs_modulus", "poisson_ratio", "density"};

// "<prefix><name>_<property>" -> name and property. The longest property that ends the option wins:
// "residual_friction_angle" also ends in "friction_angle".
bool split_option(const std::string& option, const std::string& prefix, bool elastic_too, std::string& name,
                  std::string& property) {
  if (option.rfind(prefix, 0) != 0) return false;
  property.clear();
  auto consider = [&](const char* candidate) {
    const std::string tail = std::string("_") + candidate;
    if (option.size() > prefix.size() + tail.size() && tail.size() > property.size() + 1 &&
        option.compare(option.size() - tail.size(), tail.size(), tail) == 0) {
      property = candidate;
      name = option.substr(prefix.size(), option.size() - prefix.size() - tail.size());
    }
  };
  for (const char* p : kFractureProperties) consider(p);
  if (elastic_too)
    for (const char* p : kElasticProperties) consider(p);
  return !property.empty();
}

// Regions named by -mech_region_<name>_<property> options (the mesh is checked later).
std::vector<std::string> regions_in_options() {
  std::vector<std::string> regions;
  for (const std::string& name : all_option_names()) {
    std::string region, property;
    if (split_option(name, "mech_region_", true, region, property) &&
        std::find(regions.begin(), regions.end(), region) == regions.end())
      regions.push_back(region);
  }
  return regions;
}

double* pair_field(PairStrength& p, const std::string& property) {
  if (property == "tensile_strength") return &p.tensile_strength;
  if (property == "cohesion") return &p.cohesion;
  if (property == "friction_angle") return &p.friction_angle;
  if (property == "residual_friction_angle") return &p.residual_friction_angle;
  if (property == "residual_cohesion") return &p.residual_cohesion;
  if (property == "fracture_energy_mode1") return &p.fracture_energy_mode1;
  return &p.fracture_energy_mode2;
}

// -mech_pair_<a>_<b>_<property>: the names a and b are split where both are known materials.
// A malformed name is reported in `bad` (thrown after the options block has closed).
PetscErrorCode read_pairs(PetscOptionItems* PetscOptionsObject, const std::vector<std::string>& materials,
                          std::vector<PairStrength>& pairs, std::string& bad) {
  PetscFunctionBeginUser;
  for (const std::string& name : all_option_names()) {
    if (name.rfind("mech_pair_", 0) != 0) continue;
    std::string property, couple;
    split_option(name, "mech_pair_", false, couple, property);
    std::string first, second;
    for (size_t cut = couple.find('_'); cut != std::string::npos; cut = couple.find('_', cut + 1)) {
      const std::string a = couple.substr(0, cut), b = couple.substr(cut + 1);
      if (std::count(materials.begin(), materials.end(), a) && std::count(materials.begin(), materials.end(), b))
        first = a, second = b;
    }
    if (property.empty() || first.empty()) {
      bad = "option -" + name + ": expected -mech_pair_<material>_<material>_<property> with materials "
            "named by -mech_region_<name>_... or -mech_grain_minerals";
      continue;
    }
    auto it = std::find_if(pairs.begin(), pairs.end(), [&](const PairStrength& p) {
      return (p.first == first && p.second == second) || (p.first == second && p.second == first);
    });
    if (it == pairs.end()) it = pairs.insert(pairs.end(), PairStrength{first, second});
    double* value = pair_field(*it, property);
    PetscCall(PetscOptionsReal(("-" + name.substr(5)).c_str(), "Crack strength of an interface (SI)", "", *value, value,
                               nullptr));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// -mech_curve_<name>_<property>: the curve is looked up in the mesh later.
PetscErrorCode read_curve_strengths(PetscOptionItems* PetscOptionsObject, std::vector<PairStrength>& curves) {
  PetscFunctionBeginUser;
  for (const std::string& name : all_option_names()) {
    std::string curve, property;
    if (!split_option(name, "mech_curve_", false, curve, property)) continue;
    auto it = std::find_if(curves.begin(), curves.end(), [&](const PairStrength& c) { return c.first == curve; });
    if (it == curves.end()) it = curves.insert(curves.end(), PairStrength{curve, ""});
    double* value = pair_field(*it, property);
    PetscCall(PetscOptionsReal(("-" + name.substr(5)).c_str(), "Strength of an embedded curve (SI)", "", *value, value,
                               nullptr));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode read_options_block(MPI_Comm comm, MechOptions& o,
                                  std::vector<std::pair<std::string, std::string>>& bc_texts, std::string& bad_option) {
  PetscInt gravity_count = 2, stress_count = 3;
  PetscBool gravity_set = PETSC_FALSE, stress_set = PETSC_FALSE, unstable = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "mech_", "Explicit FDEM mechanics options", "mech");
  Material rock;
  bool unused;
  PetscCall(read_material(PetscOptionsObject, "", rock, unused));
  o.materials = {rock};
  char* minerals[32] = {nullptr};
  PetscInt mineral_count = 32, fraction_count = 32;
  PetscReal fractions[32];
  PetscBool have_minerals = PETSC_FALSE, have_fractions = PETSC_FALSE;
  PetscCall(PetscOptionsInt("-grains", "Grain-based heterogeneity: number of Voronoi grains; 0 = off (-)", "",
                            o.grains.count, &o.grains.count, nullptr));
  PetscCall(PetscOptionsStringArray("-grain_minerals", "Minerals of the grains (materials -mech_region_<name>_...)",
                                    "", minerals, &mineral_count, &have_minerals));
  PetscCall(PetscOptionsRealArray("-grain_fractions", "Area fraction of each mineral (-), summing to 1", "", fractions,
                                  &fraction_count, &have_fractions));
  PetscCall(PetscOptionsInt("-grain_seed", "Seed of the grain generator (-)", "", o.grains.seed, &o.grains.seed,
                            nullptr));
  if (have_minerals)
    for (PetscInt i = 0; i < mineral_count; ++i) {
      o.grains.minerals.emplace_back(minerals[i]);
      PetscCall(PetscFree(minerals[i]));
    }
  if (have_fractions) o.grains.fractions.assign(fractions, fractions + fraction_count);
  std::vector<std::string> named = regions_in_options();
  for (const std::string& mineral : o.grains.minerals)
    if (std::find(named.begin(), named.end(), mineral) == named.end()) named.push_back(mineral);
  for (const std::string& region : named) {
    Material m = rock;
    bool set = false;
    PetscCall(read_material(PetscOptionsObject, "region_" + region + "_", m, set));
    m.region = region;
    o.materials.push_back(m);
  }
  std::vector<std::string> material_names;
  for (const Material& m : o.materials) material_names.push_back(m.region);
  PetscCall(read_pairs(PetscOptionsObject, material_names, o.pairs, bad_option));
  PetscCall(read_curve_strengths(PetscOptionsObject, o.curve_strengths));
  PetscCall(PetscOptionsReal("-weibull_modulus", "Weibull modulus of the per-element strength scatter; 0 = off (-)",
                             "", o.weibull_modulus, &o.weibull_modulus, nullptr));
  PetscCall(PetscOptionsInt("-weibull_seed", "Seed of the strength scatter (-)", "", o.weibull_seed, &o.weibull_seed,
                            nullptr));
  PetscCall(PetscOptionsReal("-residual_aperture", "Hydraulic aperture of a closed broken element (m)", "",
                             o.residual_aperture, &o.residual_aperture, nullptr));
  PetscCall(PetscOptionsReal("-joint_aperture",
                             "Pre-existing joints start open by this gap (m): their faces touch only once it has "
                             "closed, and it counts in their aperture",
                             "", o.joint_aperture, &o.joint_aperture, nullptr));
  PetscBool on_yield = o.aperture_on_yield ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-aperture_on_yield", "Yielded (damaged) elements already have a hydraulic aperture", "",
                             on_yield, &on_yield, nullptr));
  o.aperture_on_yield = on_yield;
  PetscCall(PetscOptionsReal("-contact_penalty", "Contact penalty (Pa): a penetrating node feels penalty/2 x depth; 0 = 10 E", "",
                             o.contact_penalty, &o.contact_penalty, nullptr));
  PetscCall(PetscOptionsReal("-contact_friction_angle", "Friction angle between bodies in contact (degrees)", "",
                             o.contact_friction_angle, &o.contact_friction_angle, nullptr));
  PetscBool bedding = PETSC_FALSE;
  PetscCall(PetscOptionsReal("-bedding_angle", "Bedding direction, from the x axis (degrees)", "", o.bedding_angle,
                             &o.bedding_angle, &bedding));
  o.bedding_on = bedding;
  PetscCall(PetscOptionsReal("-bedding_strength_ratio",
                             "Strength and G parallel / perpendicular to the bedding, linear in between (-)", "",
                             o.bedding_ratio, &o.bedding_ratio, nullptr));
  PetscCall(PetscOptionsReal("-penalty_normal", "Crack-element normal penalty pn (Pa): sigma = pn opening / edge length; 0 = 100 E", "",
                             o.penalty_normal, &o.penalty_normal, nullptr));
  PetscCall(PetscOptionsReal("-penalty_tangential", "Crack-element tangential penalty (Pa); 0 = the normal one", "",
                             o.penalty_tangential, &o.penalty_tangential, nullptr));
  PetscCall(PetscOptionsReal("-damping",
                             "Viscous damping coefficient mu of C = mu I (kg/(m s)); unset in a dynamic coupled run: "
                             "max(rho h^2 / couple_dt, 0.01 x 2 h sqrt(rho E)), h the median fracture edge",
                             "", o.damping, &o.damping, nullptr));
  PetscCall(PetscOptionsReal("-damping_critical", "Damping as a fraction of 2 h sqrt(rho E), the critical value (-)",
                             "", o.damping_critical, &o.damping_critical, nullptr));
  PetscCall(PetscOptionsReal("-dt_safety", "Fraction of the computed stable time step (-), at most 1", "",
                             o.dt_safety, &o.dt_safety, nullptr));
  PetscCall(PetscOptionsBool("-dt_allow_unstable", "Allow -mech_dt_safety > 1 (stability studies only)", "",
                             unstable, &unstable, nullptr));
  PetscCall(PetscOptionsReal("-dt_max", "Upper bound on the time step (s); 0 = none", "", o.dt_max, &o.dt_max,
                             nullptr));
  PetscCall(PetscOptionsReal("-mass_scaling", "Mass scaling for quasi-static runs: all masses times this (-), >= 1",
                             "", o.mass_scaling, &o.mass_scaling, nullptr));
  PetscCall(PetscOptionsReal("-mass_scaling_dt",
                             "Selective mass scaling: each triangle heavy enough for this stable step (s); 0 = off", "",
                             o.mass_scaling_dt, &o.mass_scaling_dt, nullptr));
  PetscCall(PetscOptionsInt("-lanczos_iterations", "Lanczos iterations for the highest frequency (-)", "",
                            o.lanczos_iterations, &o.lanczos_iterations, nullptr));
  PetscCall(PetscOptionsInt("-guard_interval", "Steps between NaN/energy checks (-)", "", o.guard_interval,
                            &o.guard_interval, nullptr));
  PetscCall(PetscOptionsReal("-max_energy_error",
                             "Stop when the energy balance error (energy the scheme created, over the energy put in) "
                             "exceeds this (-); 0 = off", "", o.max_energy_error, &o.max_energy_error, nullptr));
  const std::pair<const char*, double*> letters[] = {{"a", &o.softening.a}, {"b", &o.softening.b}, {"c", &o.softening.c}};
  for (auto [name, value] : letters)
    PetscCall(PetscOptionsReal((std::string("-softening_") + name).c_str(),
                               (std::string("Evans-Marthe softening parameter ") + name + " (-)").c_str(), "", *value,
                               value, nullptr));
  PetscBool plastic = o.softening.plastic_shear ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-shear_plastic", "Crack-element shear linear to the Mohr-Coulomb envelope, plastic on it "
                             "(energy-conserving); else Y-Geo's curve", "", plastic, &plastic, nullptr));
  o.softening.plastic_shear = plastic;
  PetscBool joints = o.preexisting_joints ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-preexisting_joints", "Embedded curves start as frictional joints (else bonded)", "",
                             joints, &joints, nullptr));
  o.preexisting_joints = joints;
  PetscCall(PetscOptionsRealArray("-gravity", "Gravity vector gx,gy (m/s2)", "", o.gravity, &gravity_count,
                                  &gravity_set));
  PetscCall(PetscOptionsRealArray("-insitu_stress", "Initial stress sxx,syy,sxy (Pa, tension positive)", "",
                                  o.insitu_stress, &stress_count, &stress_set));
  for (const std::string& name : all_option_names()) {
    if (name.rfind("mech_bc_", 0) != 0) continue;
    char text[512] = "";
    std::string boundary = name.substr(8);
    PetscCall(PetscOptionsString(("-bc_" + boundary).c_str(), "Boundary condition on a named curve", "", text, text,
                                 sizeof text, nullptr));
    bc_texts.emplace_back(boundary, text);
  }
  PetscOptionsEnd();
  o.dt_allow_unstable = unstable;
  PetscCheck(!gravity_set || gravity_count == 2, comm, PETSC_ERR_USER_INPUT, "-mech_gravity needs gx,gy (m/s2)");
  PetscCheck(!stress_set || stress_count == 3, comm, PETSC_ERR_USER_INPUT,
             "-mech_insitu_stress needs sxx,syy,sxy (Pa)");
  o.gravity_on = gravity_set && (o.gravity[0] != 0.0 || o.gravity[1] != 0.0);
  o.insitu_on = stress_set && (o.insitu_stress[0] != 0.0 || o.insitu_stress[1] != 0.0 || o.insitu_stress[2] != 0.0);
  PetscFunctionReturn(PETSC_SUCCESS);
}

void validate_material(const Material& m, bool fracturing) {
  std::string p = m.region.empty() ? "mech_" : "mech_region_" + m.region + "_";
  require_positive((p + "youngs_modulus").c_str(), m.youngs_modulus, "Pa");
  require_range((p + "poisson_ratio").c_str(), m.poisson_ratio, -1.0, 0.5, false, false, "");
  require_positive((p + "density").c_str(), m.density, "kg/m3");
  if (!fracturing) return;
  require_positive((p + "tensile_strength").c_str(), m.tensile_strength, "Pa");
  require_positive((p + "cohesion").c_str(), m.cohesion, "Pa");
  require_range((p + "friction_angle").c_str(), m.friction_angle, 0.0, 90.0, true, false, "degrees");
  require_range((p + "residual_friction_angle").c_str(), m.residual_friction_angle, 0.0, 90.0, true, false, "degrees");
  require_nonnegative((p + "residual_cohesion").c_str(), m.residual_cohesion, "Pa");
  require_positive((p + "fracture_energy_mode1").c_str(), m.fracture_energy_mode1, "J/m2");
  require_positive((p + "fracture_energy_mode2").c_str(), m.fracture_energy_mode2, "J/m2");
}
}  // namespace

MechOptions read_mech_options(MPI_Comm comm, bool fracturing, bool contact_full) {
  MechOptions o;
  o.fracturing = fracturing;
  o.contact_full = contact_full;
  std::vector<std::pair<std::string, std::string>> bc_texts;
  std::string bad_option;
  HF_PETSC(read_options_block(comm, o, bc_texts, bad_option));
  if (!bad_option.empty()) throw InputError(bad_option);
  for (const Material& m : o.materials) validate_material(m, fracturing);
  validate_heterogeneity(o);
  require_nonnegative("mech_contact_penalty", o.contact_penalty, "Pa");
  require_nonnegative("mech_residual_aperture", o.residual_aperture, "m");
  require_nonnegative("mech_joint_aperture", o.joint_aperture, "m");
  if (o.joint_aperture > 0.0 && o.insitu_on)
    throw InputError("option -mech_joint_aperture = " + format_number(o.joint_aperture) +
                     " m with -mech_insitu_stress: an open joint carries no in-situ traction, so the initial state "
                     "would not be in equilibrium; use one or the other");
  if (o.joint_aperture > 0.0 && !o.preexisting_joints)
    throw InputError("option -mech_joint_aperture = " + format_number(o.joint_aperture) +
                     " m needs -mech_preexisting_joints (the embedded curves must start as joints)");
  require_range("mech_contact_friction_angle", o.contact_friction_angle, 0.0, 90.0, true, false, "degrees");
  if (fracturing) {
    require_positive("mech_softening_a", o.softening.a, "");
    require_positive("mech_softening_b", o.softening.b, "");
    require_positive("mech_softening_c", o.softening.c, "");
    o.softening.prepare();
    for (double d = 0.0; d < 1.0; d += 1e-3)
      if (!(o.softening(d) >= o.softening(d + 1e-3)) || o.softening(d) > 1.0 + 1e-12)
        throw InputError("options -mech_softening_a/b/c = " + format_number(o.softening.a) + ", " +
                         format_number(o.softening.b) + ", " + format_number(o.softening.c) +
                         ": f(D) must fall monotonically from 1 to 0 (the Evans-Marthe fit is 0.63, 1.8, 6.0)");
  }
  require_nonnegative("mech_penalty_normal", o.penalty_normal, "Pa");
  require_nonnegative("mech_penalty_tangential", o.penalty_tangential, "Pa");
  require_nonnegative("mech_damping", o.damping, "kg/(m s)");
  if (o.damping_critical >= 0.0 && o.damping > 0.0)
    throw InputError("options -mech_damping and -mech_damping_critical are exclusive: give one");
  if (o.damping_critical != -1.0) require_range("mech_damping_critical", o.damping_critical, 0.0, 10.0, true, true, "");
  if (o.dt_allow_unstable)
    require_range("mech_dt_safety", o.dt_safety, 0.0, 10.0, false, true, "");
  else if (!(o.dt_safety > 0.0 && o.dt_safety <= 1.0))
    throw InputError("option -mech_dt_safety = " + format_number(o.dt_safety) +
                     " is out of range: it must lie in (0, 1]; above 1 the explicit step is unstable "
                     "(add -mech_dt_allow_unstable only to study that)");
  require_nonnegative("mech_dt_max", o.dt_max, "s");
  if (!(o.mass_scaling >= 1.0) || !std::isfinite(o.mass_scaling))
    throw InputError("option -mech_mass_scaling = " + format_number(o.mass_scaling) +
                     ": must be >= 1 (a factor on the masses)");
  require_nonnegative("mech_mass_scaling_dt", o.mass_scaling_dt, "s");
  if (o.lanczos_iterations < 5 || o.lanczos_iterations > 1000)
    throw InputError("option -mech_lanczos_iterations = " + std::to_string(o.lanczos_iterations) +
                     " is out of range: it must lie in [5, 1000]");
  if (o.guard_interval < 1)
    throw InputError("option -mech_guard_interval = " + std::to_string(o.guard_interval) + " must be >= 1");
  require_nonnegative("mech_max_energy_error", o.max_energy_error, "");
  for (auto& [boundary, text] : bc_texts) o.boundary_conditions.push_back(parse_boundary_condition(boundary, text));
  return o;
}

void resolve_mech_options(MechOptions& options, const ContinuumMesh& mesh) {
  const auto& minerals = options.grains.minerals;
  check_grain_source(options, mesh);
  for (size_t k = 1; k < options.materials.size(); ++k) {
    if (std::find(minerals.begin(), minerals.end(), options.materials[k].region) != minerals.end()) continue;
    const std::string option = "mech_region_" + options.materials[k].region + "_...";
    mesh.region_index(options.materials[k].region, option.c_str());
  }
  for (BoundaryCondition& bc : options.boundary_conditions) resolve_boundary_condition(bc, mesh);
  options.curve_strength_group.clear();
  for (const PairStrength& c : options.curve_strengths) {
    const std::string option = "mech_curve_" + c.first + "_...";
    const int group = mesh.curve_group_index(c.first, option.c_str());
    if (mesh.curve_groups[group].embedded_edge_count == 0)
      throw InputError("option -" + option + ": curve '" + c.first +
                       "' is on the boundary; only curves inside the mesh (fractures, joints) take a strength");
    options.curve_strength_group.push_back(group);
  }
}

}  // namespace hydrofrac
