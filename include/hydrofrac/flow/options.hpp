// Options of the flow module (prefix flow_): fluid, matrix Darcy flow, fractures, leak-off, wells, boundaries.
#pragma once
#include <petscsys.h>

#include <cmath>
#include <string>
#include <vector>

#include "hydrofrac/core/expression.hpp"
#include "hydrofrac/mesh/mesh.hpp"

namespace hydrofrac {

// How fluid leaves the fractures into the rock (-effects_leakoff).
enum class Leakoff { None, Uniform, Carter, Darcy };
Leakoff parse_leakoff(const std::string& name);  // throws InputError naming -effects_leakoff
const char* leakoff_name(Leakoff kind);

// Matrix properties of one physical region; the defaults apply where a region sets nothing.
struct MatrixProperties {
  double permeability[3] = {0.0, 0.0, 0.0};  // kxx, kyy, kxy (m2)
  double storage = 0.0;                       // specific storage 1/M (1/Pa)
};

// A condition on a named curve (-flow_bc_<curve>).
struct FlowBoundary {
  enum class Kind { NoFlow, Pressure, Flux };
  std::string curve;
  int curve_group = -1;
  Kind kind = Kind::NoFlow;
  Expression value;  // Pa (pressure) or m2/s per m of curve, positive into the domain (flux)
};

// A well (-flow_well_<name>): a rate schedule or a pressure, at a point group, a curve group
// (a borehole wall) or a position inside the mesh.
struct FlowWell {
  enum class Kind { Rate, Pressure };
  std::string name;
  Kind kind = Kind::Rate;
  std::vector<double> schedule_time, schedule_rate;  // rate Q (m2/s per unit thickness) from each time on
  Expression pressure;                                // Pa
  bool at_position = false;
  double position[2] = {0.0, 0.0};                    // m
  int point_group = -1, curve_group = -1;             // resolved against the mesh
  // Rate wells: the points are perforations of one wellbore with no friction, at one pressure (one
  // unknown); the rate splits between them by what each fracture takes, not in fixed shares.
  bool shared = false;
  // Shared wells: the entry friction of each perforation, dp = K q|q| between the wellbore and the
  // fracture (Pa s2/m4, q in m2/s per unit thickness; limited entry). 0: none, one pressure.
  double perforation_friction = 0.0;
  // The well's curve is the wall of a hole that holds the fluid (shared): the hole stores V c_f per
  // unit pressure and gives up what it shrinks (the mechanics' volume, coupled), and its pressure
  // loads the wall. hole_area: the mesh's hole, m2 (resolved).
  bool borehole = false;
  double hole_area = 0.0;
  double rate(double t) const;                        // the schedule's value at t
  double volume(double t0, double t1) const;          // exact integral of the schedule over [t0, t1]
  double mean_rate(double t0, double t1) const;       // its average over [t0, t1]; the rate at t1 if empty
};

struct FlowOptions {
  Leakoff leakoff = Leakoff::None;
  double viscosity = 1e-3;               // Pa s
  double fluid_compressibility = 0.0;    // 1/Pa, fracture storage w c_f
  double fluid_density = 1000.0;         // kg/m3, for the gravity head
  double gravity[2] = {0.0, 0.0};        // m/s2
  bool gravity_on = false;
  MatrixProperties matrix;                              // defaults for every region
  std::vector<std::pair<std::string, MatrixProperties>> region_matrix;  // -flow_region_<r>_*
  std::vector<int> triangle_properties;                 // per triangle: index into region_matrix, or -1
  std::vector<std::string> fracture_curves;             // -flow_fractures: embedded or boundary curves
  Expression aperture;                   // m, of x, y, t
  double min_aperture = 0.0;             // m
  // Pa: the fluid does not pull below it; where an opening outruns the fluid, the void holds vapour at
  // this pressure until the fluid fills it (fluid lag). -inf: no limit.
  double cavitation_pressure = -INFINITY;
  double leakoff_rate = 0.0;             // m/s per face (uniform)
  double carter_coefficient = 0.0;       // m/s^0.5 per face (carter)
  Expression initial_pressure;           // Pa
  double dt = 0.0;                       // first time step (s); 0 = t_end / 100
  double reuse_pc_tolerance = 0.05;      // rebuild the preconditioner when the operator moved more than this
  std::vector<FlowBoundary> boundaries;
  std::vector<FlowWell> wells;
  const MatrixProperties& properties_of(int triangle) const;
};

// Reads the flow_ options in one PetscOptionsBegin block and checks them.
FlowOptions read_flow_options(MPI_Comm comm, Leakoff leakoff);
// Resolves names (curves, points, regions) against the mesh; throws InputError naming the option.
void resolve_flow_options(FlowOptions& options, const ContinuumMesh& mesh);
// The vertices a well acts on and the share of its rate each takes (by wall length on a borehole).
void well_vertices(const FlowWell& well, const ContinuumMesh& mesh, std::vector<int>& vertices,
                   std::vector<double>& shares);

}  // namespace hydrofrac
