// The Y-Geo cavity (pump) model (Abuaisha et al. 2015, Eqs. 7.20-7.24): an impermeable, inviscid fluid fills the
// borehole and every broken crack element connected to it; its pressure follows from the injected
// mass and the cavity volume, p = p0 + Kf ln(m / (V rho0)), and acts on every wet edge.
#pragma once
#include <petscsys.h>

#include <string>
#include <vector>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/mech/solver.hpp"
#include "hydrofrac/mesh/mesh.hpp"
#include "hydrofrac/mesh/topology.hpp"

namespace hydrofrac {

struct CavityOptions {
  std::string borehole;            // -cavity_borehole: the physical curve of the borehole wall
  double mass_rate = 0.0;          // -cavity_mass_rate: kg/s per unit thickness
  double bulk_modulus = 2.2e9;     // -cavity_bulk_modulus: Kf, Pa
  double density = 1000.0;         // -cavity_density: rho0 at p0, kg/m3
  double initial_pressure = 0.0;   // -cavity_initial_pressure: p0, Pa (the borehole starts full at p0)
  double cavitation_pressure = 0.0;  // -cavity_cavitation_pressure: the fluid cannot pull below it, Pa
};

CavityOptions read_cavity_options(MPI_Comm comm);

// A decomposed run's cavity: the rank's piece (mesh and topology are the piece's), its share, and the
// piece's vertices in the whole mesh's numbering (the wet vertices are kept in that numbering on every
// rank, so that the wet region grows across ranks).
struct CavityPiece {
  const PieceShare* share = nullptr;
  const std::vector<int>* global_vertex = nullptr;
  int global_vertex_count = 0;
};

class CavityModel {
 public:
  CavityModel(FdemSolver& mechanics, const ContinuumMesh& mesh, const FdemTopology& topology, CavityOptions options,
              CavityPiece piece = {});
  // Before each mechanics step: grow the wet region, update mass, volume and pressure, load the wet edges.
  void update(double dt);
  double pressure() const { return pressure_; }
  double volume() const { return volume_; }           // m2 per unit thickness
  double mass() const { return mass_; }               // kg per unit thickness
  int wet_cracks() const { return wet_count_; }
  double wet_length() const { return wet_length_; }   // m, broken elements filled by the fluid
  void archive(StateArchive& a);  // checkpoints: mass, wet region, pressure

 private:
  void grow_wet_region();
  bool grow_here();  // one pass to a fixed point on this piece; true when it grew
  void count_wet();
  double current_volume() const;
  int vertex(int local) const { return piece_.share ? (*piece_.global_vertex)[local] : local; }
  bool booked(int crack) const { return !piece_.share || piece_.share->crack_booked[crack]; }
  bool owned_edge(int boundary_edge) const {
    return !piece_.share || piece_.share->owns_node(topology_.boundary_node0[boundary_edge]);
  }
  double reduced(double value) const;

  FdemSolver& mechanics_;
  const ContinuumMesh& mesh_;
  const FdemTopology& topology_;
  CavityOptions options_;
  CavityPiece piece_;
  std::vector<int> wall_;           // boundary edges of the borehole
  std::vector<char> wet_vertex_;    // continuum vertices the fluid reaches (the whole mesh's numbering)
  std::vector<char> is_wet_;        // per crack element
  std::vector<int> wet_;            // wet crack elements, in element order
  long broken_seen_ = -1;           // breaks seen (decomposed: the piece's, its ghosts' included)
  int wet_count_ = 0;               // over all ranks
  double mass_ = 0.0, volume_ = 0.0, pressure_ = 0.0, wet_length_ = 0.0;
};

}  // namespace hydrofrac
