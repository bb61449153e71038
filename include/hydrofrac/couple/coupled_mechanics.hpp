// The mechanics as the staggered loop sees it: its crack elements by the flow's fracture edges, its
// pore pressure and volumetric strain by the whole mesh's vertices and triangles, so that the loop is
// the same on one rank and on several.
//
// On one piece the reads go to the solver. Decomposed (issue 19), the rank's solver holds a piece of the
// mesh while the flow's fracture edges are the whole mesh's: what the loop reads between two mechanics
// advances (apertures, openings, states, the borehole's volume) is a snapshot of every fracture edge,
// each value given by the rank that books its crack element and summed over the ranks (the others give
// 0, so it is that rank's value bit for bit); what it reads within the explicit sub-steps (the wet
// volume, whether anything broke) is reduced at each. Loads go to every copy of a crack element (a
// crack element on a cut lies in both pieces); each solver books their work on its owned nodes.
#pragma once
#include <vector>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/flow/fractures.hpp"
#include "hydrofrac/mech/decomposition.hpp"
#include "hydrofrac/mech/solver.hpp"
#include "hydrofrac/mesh/mesh.hpp"
#include "hydrofrac/mesh/topology.hpp"

namespace hydrofrac {

class CoupledMechanics {
 public:
  // mesh and topology are the whole mesh's; pieces is null on one piece. The fracture edges must be
  // crack elements (embedded curves), else InputError.
  CoupledMechanics(FdemSolver& mechanics, const FractureEdges& edges, const ContinuumMesh& mesh,
                 const FdemTopology& topology, const DecomposedFdem* pieces);
  bool decomposed() const { return pieces_ != nullptr; }
  // The borehole wall: the boundary edges of curve group `group` (of the whole mesh and topology);
  // returns how many.
  int set_wall(const ContinuumMesh& mesh, const FdemTopology& topology, int group);
  int wall_vertex() const { return wall_vertex_; }  // a whole-mesh vertex on the wall (its pressure), -1: none

  // The snapshot of every fracture edge's crack element, and the solver's totals (collective when
  // decomposed; nothing on one piece, which reads the solver). Call it after the mechanics moved.
  void refresh();
  double aperture(int e) const { return pieces_ ? snapshot_[kFields * e] : mechanics_.crack_aperture(crack_[e]); }
  void opening_slip(int e, double& opening, double& slip) const;
  bool broken(int e) const;
  double length(int e) const { return length_[e]; }     // the crack element's reference length, m
  double face_modulus(int e) const { return modulus_[e]; }  // E' its faces open against, Pa
  double wall_volume() const;                              // the hole the wall encloses, m2 (0: no wall)

  // Within the sub-steps (collective when decomposed): the volume sum of aperture x length over the
  // given edges now, carried (core/carried_sum.hpp) so that it is the same on any ranks; and whether an
  // element broke since the last call (or since mark_breaks_seen).
  double volume_now(const std::vector<int>& edges) const;
  bool broke();
  void mark_breaks_seen();

  // The fluid on the faces of the given edges: two end pressures per edge, at its vertex0 and vertex1
  // (Pa); update_load gives new ones for the same edges.
  void load(const std::vector<int>& edges, const std::vector<double>& ends);
  void update_load(const std::vector<double>& ends);
  void load_wall(double pressure);
  // Poroelastic: the pore pressure change at every vertex of the whole mesh (Pa), and the rock's
  // volumetric strain of every triangle of the whole mesh (decomposed: each from its owner's piece).
  void set_pore_pressure(const std::vector<double>& vertex_pressure, double biot);
  void volumetric_strain(std::vector<double>& strain) const;
  void archive(StateArchive& a);  // the breaks seen

 private:
  static constexpr int kFields = 4;  // aperture, opening, slip, broken
  void ends_of_crack(const std::vector<double>& ends, std::vector<double>& crack_ends) const;
  // The breaks this solver has seen (decomposed: its piece's, ghosts included).
  long breaks_now() const { return pieces_ ? mechanics_.piece_breaks() : mechanics_.broken_count(); }

  FdemSolver& mechanics_;
  const DecomposedFdem* pieces_;
  std::vector<int> crack_;           // per fracture edge: the solver's crack element (-1: not in this piece)
  std::vector<char> booked_;         // per fracture edge: this rank gives its values
  std::vector<char> a0_at_vertex0_;  // per fracture edge: the crack's a0 end sits on the edge's vertex0
  std::vector<double> length_, modulus_;
  std::vector<double> snapshot_;     // decomposed: kFields per fracture edge
  std::vector<int> wall_;            // the solver's boundary edges of the wall
  int wall_vertex_ = -1;
  double wall_volume_ = 0.0;         // decomposed: at the snapshot
  std::vector<int> loaded_;          // positions in the last load's list whose crack is in this piece
  std::vector<int> loaded_edge_, loaded_cracks_;  // their fracture edges and the solver's elements
  std::vector<double> crack_ends_;   // scratch: the loads' ends in the solver's a0/a1 order
  long breaks_seen_ = 0;
};

}  // namespace hydrofrac
