#include "hydrofrac/heat/options.hpp"

#include <algorithm>
#include <cmath>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"

namespace hydrofrac {

double HeatOptions::viscosity(double temperature) const {
  if (!(temperature > vogel_c))
    throw InputError("option -heat_vogel_c = " + format_number(vogel_c) + " K: the temperature reached " +
                     format_number(temperature) + " K, at or below it, where Vogel's law has no value");
  return vogel_a * std::pow(10.0, vogel_b / (temperature - vogel_c));
}

const ThermalProperties& HeatOptions::properties_of(int triangle) const {
  const int k = triangle_properties.empty() ? -1 : triangle_properties[triangle];
  return k < 0 ? rock : region_rock[k].second;
}

namespace {
const char* kBoundaryGrammar =
    "allowed: 'insulated', 'temperature EXPR' (K) or 'flux EXPR' (W/m2 into the domain); EXPR is a formula of "
    "x, y, t (m, s)";
const char* kProperties[] = {"_conductivity", "_heat_capacity", "_thermal_expansion", "_porosity"};

HeatBoundary parse_boundary(const std::string& curve, const std::string& text) {
  const std::string option = "heat_bc_" + curve;
  HeatBoundary bc;
  bc.curve = curve;
  const ConditionWords words = condition_words(text);
  if (words.kind == "insulated" && !words.has_value) return bc;
  if ((words.kind == "temperature" || words.kind == "flux") && words.has_value) {
    bc.kind = words.kind == "temperature" ? HeatBoundary::Kind::Temperature : HeatBoundary::Kind::Flux;
    bc.value = Expression::parse(words.rest, "-" + option);
    return bc;
  }
  throw InputError("option -" + option + " = '" + text + "': " + kBoundaryGrammar);
}

// Region names from -heat_region_<name>_<property> options.
std::vector<std::string> heat_regions_in_options() {
  std::vector<std::string> regions;
  const std::string head = "heat_region_";
  for (const std::string& name : all_option_names()) {
    if (name.rfind(head, 0) != 0) continue;
    for (const std::string tail : kProperties)
      if (name.size() > head.size() + tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0) {
        std::string region = name.substr(head.size(), name.size() - head.size() - tail.size());
        if (std::find(regions.begin(), regions.end(), region) == regions.end()) regions.push_back(region);
      }
  }
  return regions;
}

PetscErrorCode read_properties(PetscOptionItems* PetscOptionsObject, const std::string& prefix, ThermalProperties& p) {
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsReal(("-" + prefix + "conductivity").c_str(), "Thermal conductivity of the rock (W/(m K))",
                             "", p.conductivity, &p.conductivity, nullptr));
  PetscCall(PetscOptionsReal(("-" + prefix + "heat_capacity").c_str(),
                             "Volumetric heat capacity of the rock, rho c (J/(m3 K))", "", p.heat_capacity,
                             &p.heat_capacity, nullptr));
  PetscCall(PetscOptionsReal(("-" + prefix + "thermal_expansion").c_str(),
                             "Cubical thermal expansion alpha_s of the rock, 3 x the linear (1/K); with mechanics, "
                             "the strain (alpha_s / 3) (T - T0) I", "", p.thermal_expansion, &p.thermal_expansion,
                             nullptr));
  PetscCall(PetscOptionsReal(("-" + prefix + "porosity").c_str(),
                             "Porosity phi of the rock (-): with matrix flow, the pore fluid makes "
                             "phi (beta_f - alpha_s) dT of fluid per volume as it warms (thermal pressurisation); "
                             "0 = none", "", p.porosity, &p.porosity, nullptr));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode read_block(MPI_Comm comm, HeatOptions& o, std::string& initial, std::string& reference,
                          std::vector<std::pair<std::string, std::string>>& conditions) {
  char initial_text[1024] = "293.15", reference_text[1024] = "";
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "heat_", "Heat: conduction in the rock (the thermal effect)", "heat");
  PetscCall(read_properties(PetscOptionsObject, "", o.rock));
  for (const std::string& region : heat_regions_in_options()) {
    ThermalProperties p = o.rock;
    PetscCall(read_properties(PetscOptionsObject, "region_" + region + "_", p));
    o.region_rock.emplace_back(region, p);
  }
  PetscCall(PetscOptionsString("-initial_temperature", "Initial temperature T(x, y) (K)", "", initial_text,
                               initial_text, sizeof initial_text, nullptr));
  PetscCall(PetscOptionsString("-reference_temperature", "Temperature T0(x, y) at which the rock is free of thermal "
                               "strain (K); empty = the initial field", "", reference_text, reference_text,
                               sizeof reference_text, nullptr));
  PetscCall(PetscOptionsReal("-dt",
                             "Heat time step (s); 0 = the coupling step, a flow clock's first step, or the end time / 100",
                             "", o.dt, &o.dt, nullptr));
  PetscBool vogel = o.vogel ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-viscosity_vogel", "The fluid's viscosity in the fractures follows Vogel's law "
                             "A 10^(B / (T - C)) instead of -flow_viscosity", "", vogel, &vogel, nullptr));
  o.vogel = vogel == PETSC_TRUE;
  PetscCall(PetscOptionsReal("-vogel_a", "Vogel's A (Pa s)", "", o.vogel_a, &o.vogel_a, nullptr));
  PetscCall(PetscOptionsReal("-vogel_b", "Vogel's B (K)", "", o.vogel_b, &o.vogel_b, nullptr));
  PetscCall(PetscOptionsReal("-vogel_c", "Vogel's C (K), below every temperature of the run", "", o.vogel_c,
                             &o.vogel_c, nullptr));
  PetscCall(PetscOptionsReal("-fluid_heat_capacity", "Volumetric heat capacity of the fluid, rho_f c_f (J/(m3 K))",
                             "", o.fluid_heat_capacity, &o.fluid_heat_capacity, nullptr));
  PetscCall(PetscOptionsReal("-fluid_thermal_expansion", "Volumetric thermal expansion of the fluid, beta = "
                             "-(1/rho) drho/dT (1/K), constant: rho = rho0 exp(-beta (T - T0)); the fluid swells as it "
                             "warms (water: 2e-4 at 20 C, 1e-3 at 180 C), in the fractures and in the matrix pores "
                             "(-heat_porosity); 0 = constant density", "", o.fluid_thermal_expansion,
                             &o.fluid_thermal_expansion, nullptr));
  for (const std::string& name : all_option_names()) {
    if (name.rfind("heat_bc_", 0) != 0 || name.size() == 8) continue;
    char text[1024] = "";
    PetscCall(PetscOptionsString(("-" + name.substr(5)).c_str(), "Heat condition on a curve: insulated | temperature "
                                 "EXPR (K) | flux EXPR (W/m2 in)", "", text, text, sizeof text, nullptr));
    conditions.emplace_back(name.substr(8), text);
  }
  for (const std::string& name : all_option_names()) {
    if (name.rfind("heat_well_", 0) != 0 || name.size() == 10) continue;
    char text[1024] = "";
    PetscCall(PetscOptionsString(("-" + name.substr(5)).c_str(), "A well's injection temperature: temperature EXPR "
                                 "(K) on its point or curve", "", text, text, sizeof text, nullptr));
    conditions.emplace_back("well " + name.substr(10), text);
  }
  PetscOptionsEnd();
  initial = initial_text;
  reference = reference_text;
  PetscFunctionReturn(PETSC_SUCCESS);
}

void check_properties(const std::string& prefix, const ThermalProperties& p) {
  require_positive(("heat_" + prefix + "conductivity").c_str(), p.conductivity, "W/(m K)");
  require_positive(("heat_" + prefix + "heat_capacity").c_str(), p.heat_capacity, "J/(m3 K)");
  require_nonnegative(("heat_" + prefix + "thermal_expansion").c_str(), p.thermal_expansion, "1/K");
  require_range(("heat_" + prefix + "porosity").c_str(), p.porosity, 0.0, 1.0, true, false, "-");
}
}  // namespace

HeatOptions read_heat_options(MPI_Comm comm) {
  HeatOptions o;
  std::string initial, reference;
  std::vector<std::pair<std::string, std::string>> conditions;
  HF_PETSC(read_block(comm, o, initial, reference, conditions));
  check_properties("", o.rock);
  for (const auto& [region, p] : o.region_rock) check_properties("region_" + region + "_", p);
  o.initial_temperature = Expression::parse(initial, "-heat_initial_temperature");
  if (o.initial_temperature.depends_on_time())
    throw InputError("option -heat_initial_temperature = '" + initial + "': the initial field is of x and y only");
  o.reference_given = reference.find_first_not_of(' ') != std::string::npos;
  o.reference_temperature = Expression::parse(o.reference_given ? reference : initial, "-heat_reference_temperature");
  if (o.reference_temperature.depends_on_time())
    throw InputError("option -heat_reference_temperature = '" + reference + "': the reference field is of x and y "
                     "only");
  require_nonnegative("heat_dt", o.dt, "s");
  require_positive("heat_fluid_heat_capacity", o.fluid_heat_capacity, "J/(m3 K)");
  require_range("heat_fluid_thermal_expansion", o.fluid_thermal_expansion, 0.0, 1e-2, true, false, "1/K");
  require_positive("heat_vogel_a", o.vogel_a, "Pa s");
  require_nonnegative("heat_vogel_c", o.vogel_c, "K");
  for (const auto& [curve, text] : conditions) {
    if (curve.rfind("well ", 0) != 0) {
      o.boundaries.push_back(parse_boundary(curve, text));
      continue;
    }
    const std::string name = curve.substr(5), option = "-heat_well_" + name;
    const ConditionWords words = condition_words(text);
    if (words.kind != "temperature" || !words.has_value)
      throw InputError("option " + option + " = '" + text + "': allowed: 'temperature EXPR' (K), the injected "
                       "fluid's temperature; EXPR is a formula of x, y, t (m, s)");
    HeatBoundary well;
    well.curve = name, well.well = true, well.kind = HeatBoundary::Kind::Temperature;
    well.value = Expression::parse(words.rest, option);
    o.boundaries.push_back(well);
  }
  return o;
}

void resolve_heat_options(HeatOptions& o, const ContinuumMesh& mesh) {
  if (!o.region_rock.empty()) {
    o.triangle_properties.assign(mesh.triangle_count(), -1);
    for (size_t r = 0; r < o.region_rock.size(); ++r) {
      const std::string option = "heat_region_" + o.region_rock[r].first + "_conductivity";
      const int region = mesh.region_index(o.region_rock[r].first, option.c_str());
      for (int t = 0; t < mesh.triangle_count(); ++t)
        if (mesh.triangle_region[t] == region) o.triangle_properties[t] = static_cast<int>(r);
    }
  }
  for (HeatBoundary& bc : o.boundaries) {
    const std::string option = (bc.well ? "heat_well_" : "heat_bc_") + bc.curve;
    if (bc.well)
      for (size_t g = 0; g < mesh.point_groups.size(); ++g)
        if (mesh.point_groups[g].name == bc.curve) bc.point_group = static_cast<int>(g);
    if (bc.point_group < 0) bc.curve_group = mesh.curve_group_index(bc.curve, option.c_str());
  }
}

}  // namespace hydrofrac
