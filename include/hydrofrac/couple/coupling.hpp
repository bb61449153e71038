// The staggered hydro-mechanical loop: each coupling step runs flow -> mechanics -> apertures.
#pragma once
#include <petscsys.h>

#include <cmath>
#include <string>
#include <vector>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/couple/fixed_stress.hpp"
#include "hydrofrac/couple/coupled_mechanics.hpp"
#include "hydrofrac/flow/solver.hpp"
#include "hydrofrac/mech/solver.hpp"
#include "hydrofrac/mesh/mesh.hpp"
#include "hydrofrac/mesh/topology.hpp"

namespace hydrofrac {

enum class CouplingMode { Quasistatic, Dynamic };
const char* coupling_mode_name(CouplingMode mode);

struct CouplingOptions {
  double dt = 0.0;                    // -couple_dt: coupling step, s
  CouplingMode mode = CouplingMode::Quasistatic;  // -couple_mode: quasistatic (implicit solve) | dynamic (explicit sub-steps)
  bool stabilise = true;              // -couple_stabilise: fixed-stress-style fracture storage
  double stabilisation_factor = 1.0;  // -couple_stabilisation_factor: times the estimated dw/dp
  int iterations = 1;                 // -couple_iterations: fixed-point passes per step (quasistatic), at most
  double tolerance = 1e-6;            // -couple_tolerance: stop when the pressure moves less (relative)
  bool adapt = false;                 // -couple_adapt: the step follows the pressure change and crack growth
  double pressure_change = 0.05;      // -couple_pressure_change: target relative change per step (adaptive)
  double dt_min = 0.0, dt_max = 0.0;  // -couple_dt_min, -couple_dt_max: bounds of the adaptive step, s
  double max_volume_mismatch = 1.0;   // -couple_max_volume_mismatch: stop when solid and fluid volumes part more
                                      // (relative to the smaller)
  bool substep_pressure = true;       // -couple_substep_pressure: the pressure follows the volume in the sub-steps
  bool wet_on_break = true;           // -couple_wet_on_break: a break next to the fluid is wetted at once (dynamic)
  bool face_pressure = true;          // -couple_face_pressure: the fracture pressure loads the crack faces
  bool poroelastic = false;           // -effects_poroelastic on: Biot coupling of the matrix pressure and the rock
  double biot = 1.0;                  // -couple_biot_coefficient: Biot's alpha (-)
};

CouplingOptions read_coupling_options(MPI_Comm comm);

class CoupledLoop {
 public:
  // The flow's fracture edges must be crack elements of the mechanics' topology (embedded curves). mesh
  // and topology are the whole mesh's; decomposed (pieces), the mechanics is the rank's piece.
  CoupledLoop(FdemSolver& mechanics, FlowSolver& flow, const ContinuumMesh& mesh, const FdemTopology& topology,
              CouplingOptions options, const DecomposedFdem* pieces = nullptr);
  void step();  // flow over [t, t + dt] with the current apertures, then the mechanics under that pressure
  double time() const { return time_; }
  long step_count() const { return steps_; }
  int last_iterations() const { return last_iterations_; }  // fixed-point passes of the last step
  struct Timings {  // wall seconds spent so far
    double flow = 0.0, mechanics = 0.0, exchange = 0.0;
  };
  const Timings& timings() const { return timings_; }
  // dw/dp used by the stabilisation, m/Pa (0 when off): the largest over the fracture edges.
  double compliance() const { return split_.max_compliance(); }
  double derived_damping_length() const { return derived_damping_length_; }  // m; 0: the user's damping
  double dt() const { return dt_; }  // the next coupling step, s
  void set_end_time(double t) { end_time_ = t; }  // no step goes past it
  // Fluid volume the mechanics' apertures hold now: sum of aperture x length over the fracture edges,
  // and the hole of a borehole well, m2.
  double crack_volume() const;
  // Length of the wet fracture edges (open and joined to the fluid's source), m.
  double wet_length() const { return wet_length_; }
  // The fracture's length to sub-element precision, m: the wet length plus, at each wet tip, how far the
  // near-tip opening profile reaches into the intact element ahead; and its extent, the largest distance
  // between two such sharp-crack tips: tip to tip for a fracture that zig-zags through the mesh, which
  // its length overstates.
  struct FractureSize {
    double length, extent;  // m
  };
  FractureSize fracture_size() const;
  // Mean opening of the wet fracture edges that meet at a vertex (the well; all of them while none is wet), m.
  double vertex_opening(int vertex) const;
  // Checkpoints: stores (or restores) the loop's own state; the mechanics and the flow archive theirs.
  void archive(StateArchive& a);

 private:
  class MechanicsApertures : public ApertureSource {
   public:
    MechanicsApertures(const CoupledMechanics& cracks, const int& wall_well) : solid_(cracks), wall_well_(wall_well) {}
    void apertures(double t, const FractureEdges& edges, double* w) const override;
    double hole_volume(int well) const override;

   private:
    const CoupledMechanics& solid_;
    const int& wall_well_;  // the flow's borehole well, or -1
  };
  void find_borehole_walls();
  void load_borehole_walls();
  struct WetTip {
    int vertex, behind;  // the tip vertex, and the other vertex of its last wet edge
    double extension;    // m beyond the tip vertex to the equivalent sharp crack's tip (negative: short of it)
  };
  std::vector<WetTip> wet_tips() const;
  void apply_pressure();
  void update_compliance();
  void derive_damping();
  void advance_mechanics(double t_end);
  void wet_new_breaks();
  double wet_volume() const;
  double shut_share() const;  // of the wet length, what the mechanics holds in contact (opening <= 0)
  std::string split_hint(bool fluid_ahead = false) const;  // what helps a failed split (fluid_ahead: held > opened)
  void correct_substep_pressure(double t0, double t1);
  void load_faces();
  void load_pore_pressure();
  // Clipped at the flow's cavitation pressure (its hold is a penalty, a little below): the faces never
  // feel a suction the fluid cannot pull; one held on opening faces pumps energy into the rock.
  void felt_pressure(std::vector<double>& ends) const;
  void check_volumes();
  void pass_strain();  // the rock's volumetric strain to the matrix storage (poroelastic)

  FdemSolver& mechanics_;
  FlowSolver& flow_;
  const ContinuumMesh& mesh_;
  const FdemTopology& topology_;
  CouplingOptions options_;
  CoupledMechanics solid_;  // the mechanics as the loop sees it (by fracture edge, whole-mesh vertex and triangle)
  int wall_well_ = -1;     // the flow's borehole well (at most one: the mechanics holds one wall pressure)
  MechanicsApertures apertures_;
  FixedStressSplit split_;  // b = dw/dp per open edge, alpha^2/K_dr, and what the flow already stored
  double time_ = 0.0, dt_ = 0.0, end_time_ = 1e300;
  double derived_damping_length_ = 0.0;
  void adapt_step(const std::vector<double>& before, long broken_before);
  std::vector<char> wet_;
  double wet_length_ = 0.0;
  // The load passed to the mechanics (wet fracture edges, their pressures at vertex0 and vertex1), and the
  // pressure at the vertices of the wet edges (per mesh vertex).
  std::vector<int> loaded_edges_;
  std::vector<double> loaded_ends_, front_pressure_;
  std::vector<char> wet_vertex_;
  // Per fracture edge: open when the step's pressure was applied. Only an element that opens later (a
  // new break) fills within the sub-steps; one already open and dry (a closed joint at its residual
  // aperture, a lagging tip) waits for the flow, which knows how much fluid reaches it.
  std::vector<char> open_at_load_;
  double initial_volume_ = 0.0;  // crack volume at the start, m2
  std::vector<double> initial_pore_pressure_;  // per mesh vertex (poroelastic): the in-situ state carries it
  // Within the explicit sub-steps the pressure follows the volume: p = p_flow + (V_expected - V) / B,
  // V_expected going from the volume at the exchange to the one the flow anticipated, B = sum b L.
  std::vector<double> substep_ends_;
  std::vector<double> applied_pressure_;  // per fracture edge: mean pressure the mechanics answers
  double volume_start_ = 0.0, volume_expected_ = 0.0, substep_compliance_ = 0.0;
  long steps_ = 0;
  double last_mismatch_ = INFINITY;  // check_volumes' at the step before
  int last_iterations_ = 0;
  Timings timings_;
};

}  // namespace hydrofrac
