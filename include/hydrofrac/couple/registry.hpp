// The physics a scene can call for, each registered once with a builder. The driver runs every
// builder whose effects the scene asks for through the same phases, in registry order; a new physics
// adds its builder to physics_builders() and nothing else.
#pragma once
#include <memory>
#include <vector>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/physics.hpp"
#include "hydrofrac/couple/effects.hpp"
#include "hydrofrac/mesh/mesh.hpp"
#include "hydrofrac/mesh/topology.hpp"

namespace hydrofrac {

// What the builders share while a scene is set up.
struct SceneSetup {
  MPI_Comm comm;
  Effects& effects;  // the physics note what their own options switched on
  double time_end;   // s
  std::vector<std::unique_ptr<Physics>>& built;  // in registry order, so far
  const ContinuumMesh* mesh = nullptr;           // once meshed
  const FdemTopology* topology = nullptr;        // once meshed, when a builder needs it
  double coupling_step = 0.0;                    // s: a coupling steps every solver with it (0: none)
  template <class T>
  T* find() const {  // a physics built earlier, or nullptr
    for (const auto& p : built)
      if (auto* found = dynamic_cast<T*>(p.get())) return found;
    return nullptr;
  }
};

class PhysicsBuilder {
 public:
  virtual ~PhysicsBuilder() = default;
  virtual bool wanted(const Effects& effects) const = 0;
  virtual void help(MPI_Comm comm) = 0;  // reads its options (with their defaults) so that -help lists them
  virtual void read_options(SceneSetup& scene) = 0;  // before meshing: bad input stops the run before any work
  virtual bool needs_topology() const { return false; }
  virtual void resolve(SceneSetup& /*scene*/) {}  // against the mesh (curves, regions); notes effects
  // nullptr: its options ask for nothing (an effect that is off costs nothing).
  virtual std::unique_ptr<Physics> build(SceneSetup& scene) = 0;
};

// Runs an option reader for -help: the listing shows the defaults, and an unset value is no error there.
template <class Read>
void read_for_help(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
  }
}

// The registry, in build order: what a physics needs of another is built before it.
std::vector<std::unique_ptr<PhysicsBuilder>> physics_builders();

}  // namespace hydrofrac
