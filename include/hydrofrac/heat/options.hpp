// Options of the heat module (prefix heat_): conduction in the rock, the initial temperature and the
// conditions on named curves. Temperatures in K, heat in J per metre of thickness.
#pragma once
#include <petscsys.h>

#include <string>
#include <vector>

#include "hydrofrac/core/expression.hpp"
#include "hydrofrac/mesh/mesh.hpp"

namespace hydrofrac {

// Thermal properties of one physical region; the defaults apply where a region sets nothing.
struct ThermalProperties {
  double conductivity = 2.5;     // W/(m K)
  double heat_capacity = 2.5e6;  // volumetric, rho c (J/(m3 K))
  double thermal_expansion = 2.4e-5;  // cubical alpha_s (1/K), three times the linear (granite: 8e-6)
  // phi: with matrix flow, the pore fluid's share of the volume, whose thermal expansion beyond the pores'
  // own (beta_f - alpha_s) makes fluid in the matrix (thermal pressurisation); 0: none.
  double porosity = 0.0;
};

// A condition on a named curve (-heat_bc_<curve>), or a well's injection temperature on a named point
// or curve (-heat_well_<name> "temperature EXPR": its vertices held there, the fluid's inlet).
struct HeatBoundary {
  enum class Kind { Insulated, Temperature, Flux };
  std::string curve;
  bool well = false;
  int curve_group = -1, point_group = -1;
  Kind kind = Kind::Insulated;
  Expression value;  // K (temperature) or W/m2 into the domain (flux)
};

struct HeatOptions {
  ThermalProperties rock;                                               // every region's default
  std::vector<std::pair<std::string, ThermalProperties>> region_rock;  // -heat_region_<r>_*
  std::vector<int> triangle_properties;  // per triangle: index into region_rock, or -1 (resolved)
  Expression initial_temperature;        // K, of x, y
  // K, of x, y: where the rock is free of thermal strain (the in-situ stress holds there); the initial
  // field when not given (a field cooled before the run starts needs its own).
  Expression reference_temperature;
  bool reference_given = false;
  std::vector<HeatBoundary> boundaries;
  double dt = 0.0;  // s; 0: the coupling step, a flow clock's first step, or the end time / 100
  double fluid_heat_capacity = 4.18e6;  // rho_f c_f of the fluid (J/(m3 K)): what the flow carries
  // beta_f = -(1/rho) drho/dT of the fluid (1/K): a parcel that warms by dT swells by beta_f dT of its
  // volume, in the fractures and (with a porosity) in the matrix pores; 0: constant density.
  double fluid_thermal_expansion = 0.0;
  // The fluid's viscosity of temperature in the fractures: off (the flow's constant) or Vogel's law
  // mu = A 10^(B / (T - C)) (water: A = 2.414e-5 Pa s, B = 247.8 K, C = 140 K).
  bool vogel = false;
  double vogel_a = 2.414e-5, vogel_b = 247.8, vogel_c = 140.0;  // Pa s, K, K
  double viscosity(double temperature) const;  // Pa s; throws InputError at or below C
  const ThermalProperties& properties_of(int triangle) const;
};

HeatOptions read_heat_options(MPI_Comm comm);
// Against the mesh: regions and curves exist (InputError naming the option otherwise).
void resolve_heat_options(HeatOptions& options, const ContinuumMesh& mesh);

}  // namespace hydrofrac
