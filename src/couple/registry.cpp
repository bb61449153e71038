// The registry of physics: one builder each, in build order.
#include "hydrofrac/couple/registry.hpp"

#include <cmath>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/couple/coupled_physics.hpp"
#include "hydrofrac/couple/thermal_flow.hpp"
#include "hydrofrac/couple/thermal_stress.hpp"
#include "hydrofrac/flow/physics.hpp"
#include "hydrofrac/heat/physics.hpp"
#include "hydrofrac/mech/physics.hpp"
#include "hydrofrac/probe/probe.hpp"

namespace hydrofrac {

namespace {
class MechanicsBuilder : public PhysicsBuilder {
 public:
  bool wanted(const Effects& e) const override { return e.has_mechanics(); }
  void help(MPI_Comm comm) override {
    read_for_help([&] { read_mech_options(comm, true, true); });
    PetscPrintf(comm, "Boundary conditions: -mech_bc_<curve> \"free | fixed | fixed_x | fixed_y | velocity VX VY | "
                "velocity_x V | velocity_y V | strain_rate EXX EYY EXY | traction TX TY | pressure P [ramp T | pulse T]\" "
                "(m/s, 1/s, Pa, s; strain_rate moves the curve with v = L x, L = [[EXX, EXY], [EXY, EYY]])\n"
                "Per-region materials: -mech_region_<surface>_youngs_modulus|poisson_ratio|density\n");
  }
  void read_options(SceneSetup& scene) override {
    options_ = read_mech_options(scene.comm, scene.effects.mechanics == Mechanics::Fdem,
                                 scene.effects.contact == ContactModel::Full);
    int size = 1;
    MPI_Comm_size(scene.comm, &size);
    if (size > 1) refuse_on_several_ranks(scene.effects);
  }
  bool needs_topology() const override { return true; }
  void resolve(SceneSetup& scene) override {
    resolve_mech_options(options_, *scene.mesh);
    if (options_.gravity_on) scene.effects.note("gravity", "on", "-mech_gravity");
    if (options_.insitu_on) scene.effects.note("in-situ stress", "on", "-mech_insitu_stress");
  }
  std::unique_ptr<Physics> build(SceneSetup& scene) override {
    return std::make_unique<MechanicsPhysics>(scene.comm, *scene.mesh, *scene.topology, std::move(options_),
                                              scene.time_end);
  }

 private:
  // On several ranks this version runs the FDEM mechanics alone; what it does not yet do there is named.
  void refuse_on_several_ranks(const Effects& e) const {
    std::string what;
    if (e.contact == ContactModel::Full) what = "-effects_contact full";
    if (!what.empty())
      throw InputError("on several MPI ranks this version runs the FDEM mechanics alone, with the cavity or coupled "
                       "to the flow, and the flow alone; " + what + " is on: run it on one rank");
  }
  MechOptions options_;
};

class FlowBuilder : public PhysicsBuilder {
 public:
  bool wanted(const Effects& e) const override { return e.fluid == Fluid::Lubrication; }
  void help(MPI_Comm comm) override {
    read_for_help([&] { read_flow_options(comm, Leakoff::Darcy); });
    PetscPrintf(comm, "Flow wells: -flow_well_<point|curve> \"rate Q [T1 Q1 ...] [shared [friction K] | borehole] "
                "[at X Y] | pressure EXPR [at X Y]\" (m2/s, Pa; K in Pa s2/m4)\n"
                "Flow conditions: -flow_bc_<curve> \"noflow | pressure EXPR | flux EXPR\" (Pa, m2/s per m); EXPR is "
                "a formula of x, y, t (m, s)\n"
                "Per-region matrix: -flow_region_<surface>_permeability|storage|biot_modulus\n"
                "Flow time stepping and solvers: -flow_ts_type beuler|bdf|cn, -flow_ksp_type, -flow_pc_type "
                "(PETSc TS/KSP)\n");
  }
  void read_options(SceneSetup& scene) override { options_ = read_flow_options(scene.comm, scene.effects.leakoff); }
  void resolve(SceneSetup& scene) override {
    if (scene.coupling_step > 0.0) options_.dt = scene.coupling_step;  // one flow step per coupling step
    resolve_flow_options(options_, *scene.mesh);
    if (options_.gravity_on && !scene.effects.noted("gravity")) scene.effects.note("gravity", "on", "-mech_gravity");
    if (std::isfinite(options_.cavitation_pressure))
      scene.effects.note("cavitation", "on (the void holds vapour)", "-flow_cavitation_pressure");
    for (const FlowWell& well : options_.wells)
      if (well.borehole || well.perforation_friction > 0.0)
        scene.effects.note(well.borehole ? "borehole well" : "perforation friction", "", "-flow_well_" + well.name);
  }
  // With a decomposed mechanics, a vertex's unknown goes to the rank of its lowest-numbered triangle, so
  // that each rank's pressures are on its piece.
  std::unique_ptr<Physics> build(SceneSetup& scene) override {
    std::vector<int> vertex_part;
    const MechanicsPhysics* mechanics = scene.find<MechanicsPhysics>();
    if (const DecomposedFdem* pieces = mechanics ? mechanics->decomposed() : nullptr) {
      vertex_part.assign(scene.mesh->vertex_count(), -1);
      for (int t = scene.mesh->triangle_count() - 1; t >= 0; --t)
        for (int k = 0; k < 3; ++k) vertex_part[scene.mesh->triangle_vertices[3 * t + k]] = pieces->partition().part[t];
    }
    return std::make_unique<FlowPhysics>(scene.comm, *scene.mesh, options_, scene.time_end, std::move(vertex_part));
  }

 private:
  FlowOptions options_;
};

class CouplingBuilder : public PhysicsBuilder {
 public:
  bool wanted(const Effects& e) const override { return e.fluid == Fluid::Lubrication && e.has_mechanics(); }
  void help(MPI_Comm comm) override { read_for_help([&] { read_coupling_options(comm); }); }
  void read_options(SceneSetup& scene) override {
    options_ = read_coupling_options(scene.comm);
    options_.poroelastic = scene.effects.poroelastic;
    scene.coupling_step = options_.dt;
  }
  std::unique_ptr<Physics> build(SceneSetup& scene) override {
    auto* mechanics = scene.find<MechanicsPhysics>();
    auto* flow = scene.find<FlowPhysics>();
    return std::make_unique<CoupledPhysics>(mechanics->solver(), flow->solver(), *scene.mesh, *scene.topology,
                                            options_, flow->injection_vertex(), scene.time_end,
                                            mechanics->decomposed());
  }

 private:
  CouplingOptions options_;
};

class CavityBuilder : public PhysicsBuilder {
 public:
  bool wanted(const Effects& e) const override { return e.fluid == Fluid::Cavity; }
  void help(MPI_Comm comm) override { read_for_help([&] { read_cavity_options(comm); }); }
  void read_options(SceneSetup& scene) override { options_ = read_cavity_options(scene.comm); }
  std::unique_ptr<Physics> build(SceneSetup& scene) override {
    MechanicsPhysics* mechanics = scene.find<MechanicsPhysics>();
    if (const DecomposedFdem* pieces = mechanics->decomposed())  // the rank's piece
      return std::make_unique<CavityPhysics>(
          mechanics->solver(), pieces->piece().mesh, pieces->topology(), options_,
          CavityPiece{&pieces->share(), &pieces->piece().global_vertex, scene.mesh->vertex_count()});
    return std::make_unique<CavityPhysics>(mechanics->solver(), *scene.mesh, *scene.topology, options_);
  }

 private:
  CavityOptions options_;
};
// Heat after the physics that keep a clock: it keeps the run's only where none of them is built.
class HeatBuilder : public PhysicsBuilder {
 public:
  bool wanted(const Effects& e) const override { return e.thermal; }
  void help(MPI_Comm comm) override {
    read_for_help([&] { read_heat_options(comm); });
    PetscPrintf(comm, "Heat conditions: -heat_bc_<curve> \"insulated | temperature EXPR | flux EXPR\" (K, W/m2 into "
                "the domain); per-region rock: -heat_region_<surface>_conductivity|heat_capacity; time stepping "
                "and solvers: -heat_ts_type beuler|cn, -heat_ksp_type, -heat_pc_type (PETSc TS/KSP)\n");
  }
  void read_options(SceneSetup& scene) override { options_ = read_heat_options(scene.comm); }
  void resolve(SceneSetup& scene) override { resolve_heat_options(options_, *scene.mesh); }
  std::unique_ptr<Physics> build(SceneSetup& scene) override {
    bool alone = true;
    for (const auto& physics : scene.built) alone = alone && physics->stepper() == nullptr;
    // Its step: the user's, else the coupling's, else a flow clock's first step, else the end time / 100.
    const FlowPhysics* flow = scene.find<FlowPhysics>();
    double dt = options_.dt > 0.0 ? options_.dt : scene.coupling_step;
    if (!(dt > 0.0) && flow) dt = flow->solver().options().dt;
    if (!(dt > 0.0)) dt = scene.time_end / 100.0;
    return std::make_unique<HeatPhysics>(scene.comm, *scene.mesh, std::move(options_), alone, dt, scene.time_end);
  }

 private:
  HeatOptions options_;
};
// The heat the fluid carries, where both are built.
class ThermalFlowBuilder : public PhysicsBuilder {
 public:
  bool wanted(const Effects& e) const override { return e.thermal && e.fluid == Fluid::Lubrication; }
  void help(MPI_Comm /*comm*/) override {}
  void read_options(SceneSetup& /*scene*/) override {}
  std::unique_ptr<Physics> build(SceneSetup& scene) override {
    return std::make_unique<ThermalFlowPhysics>(scene.find<FlowPhysics>()->solver(),
                                                scene.find<HeatPhysics>()->solver());
  }
};

// The heat's strain on the rock, where both are built.
class ThermalStressBuilder : public PhysicsBuilder {
 public:
  bool wanted(const Effects& e) const override { return e.thermal && e.has_mechanics(); }
  void help(MPI_Comm /*comm*/) override {}
  void read_options(SceneSetup& /*scene*/) override {}
  std::unique_ptr<Physics> build(SceneSetup& scene) override {
    MechanicsPhysics* mechanics = scene.find<MechanicsPhysics>();
    const DecomposedFdem* pieces = mechanics->decomposed();
    return std::make_unique<ThermalStressPhysics>(mechanics->solver(), scene.find<HeatPhysics>()->solver(),
                                                  *scene.mesh, pieces ? &pieces->piece() : nullptr);
  }
};
}  // namespace

std::vector<std::unique_ptr<PhysicsBuilder>> physics_builders() {
  std::vector<std::unique_ptr<PhysicsBuilder>> registry;
  registry.push_back(std::make_unique<MechanicsBuilder>());
  registry.push_back(std::make_unique<FlowBuilder>());
  registry.push_back(std::make_unique<CouplingBuilder>());
  registry.push_back(std::make_unique<CavityBuilder>());
  registry.push_back(std::make_unique<HeatBuilder>());
  registry.push_back(std::make_unique<ThermalFlowBuilder>());
  registry.push_back(std::make_unique<ThermalStressBuilder>());
  registry.push_back(make_probe_builder());
  return registry;
}

}  // namespace hydrofrac
