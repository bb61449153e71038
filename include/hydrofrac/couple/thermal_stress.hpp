// The rock feels the heat: the thermal strain (alpha_s / 3) (T - T0) I of each triangle, passed to the
// mechanics as its stress K alpha_s (T - T0) whenever the heat has stepped (Abuaisha et al. 2015,
// section 7.7.1, name the missing thermal strain as the first limitation of the FDEM model).
#pragma once
#include "hydrofrac/core/physics.hpp"
#include "hydrofrac/heat/solver.hpp"
#include "hydrofrac/mech/decomposition.hpp"
#include "hydrofrac/mech/solver.hpp"

namespace hydrofrac {

class ThermalStressPhysics : public Physics {
 public:
  // mesh: the whole mesh (the heat's); piece: the rank's piece of a decomposed mechanics, or null.
  ThermalStressPhysics(FdemSolver& mechanics, const HeatSolver& heat, const ContinuumMesh& mesh,
                       const FdemPiece* piece = nullptr);
  void before_step(double dt) override;
  void start_lines(const Stepper& clock, Lines& lines) const override;

 private:
  FdemSolver& mechanics_;
  const HeatSolver& heat_;
  const ContinuumMesh& mesh_;
  const FdemPiece* piece_;
  std::vector<double> modulus_;  // per mechanics triangle: K alpha_s (Pa/K), K = E / (3 (1 - 2 nu)) the bulk modulus
  std::vector<double> reference_;  // per vertex: T0 (K), free of thermal strain
  long heat_steps_seen_ = -1;
};

}  // namespace hydrofrac
