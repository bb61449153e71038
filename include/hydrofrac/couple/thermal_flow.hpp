// The fluid carries heat: the flow's cubic-law fluxes along the fracture edges, the fracture fluid's
// content and the matrix Darcy flux, handed to the heat before each of its steps; and, with Vogel's
// law, the fractures' viscosity of the temperature, handed to the flow before each of its steps; with
// -heat_fluid_thermal_expansion, the volume the fracture fluid makes as it warms (or loses as it cools),
// and with a porosity the matrix pore fluid's: phi (beta_f - alpha_s) dT/dt + beta_f q . grad T per volume.
#pragma once
#include "hydrofrac/core/physics.hpp"
#include "hydrofrac/flow/solver.hpp"
#include "hydrofrac/heat/solver.hpp"

namespace hydrofrac {

class ThermalFlowPhysics : public Physics, public AdvectionSource {
 public:
  ThermalFlowPhysics(FlowSolver& flow, HeatSolver& heat);
  void advection(Advection& into) const override;
  void before_step(double dt) override;
  void after_step(const Stepper& clock) override;
  void start_lines(const Stepper& clock, Lines& lines) const override;
  void series(const Stepper& clock, SeriesRow& row) const override;
  void archive(StateArchive& a) override;

 private:
  void pass_viscosity();
  void pass_expansion();
  std::vector<double> fracture_expansion(const std::vector<double>& now, double dt) const;
  std::vector<double> matrix_expansion(const std::vector<double>& now, double dt) const;
  bool expands() const { return heat_.options().fluid_thermal_expansion > 0.0 || !pore_expansion_.empty(); }

  FlowSolver& flow_;
  const HeatSolver& heat_;
  double fluid_capacity_;  // rho_f c_f, J/(m3 K)
  long heat_steps_seen_ = -1;      // the viscosity follows every heat step (and is made again on restart)
  long expansion_steps_seen_ = 0;  // the expansion follows each heat step after the first state
  std::vector<double> before_heat_step_;  // per vertex: the temperature before the heat's last step (K)
  // Per vertex: the lumped phi (beta_f - alpha_s) area of its triangles (m2/K); empty: no matrix pore term.
  std::vector<double> pore_expansion_;
};

}  // namespace hydrofrac
