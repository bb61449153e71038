// The continuum mesh: shared vertices, 3-node triangles, unique edges, named physical groups.
#pragma once
#include <petscsys.h>

#include <string>
#include <vector>

#include "hydrofrac/core/report.hpp"
#include "hydrofrac/mesh/dfn.hpp"
#include "hydrofrac/mesh/grains.hpp"

namespace hydrofrac {

// A named physical curve. Its edges are boundary edges (one triangle) or embedded edges
// (two triangles: a pre-existing fracture, joint or notch).
struct CurveGroup {
  std::string name;
  std::vector<int> segment_vertices;  // input: 2 vertices per mesh segment (from gmsh)
  std::vector<int> edges;             // output of finish_mesh: the matching mesh edges
  int boundary_edge_count = 0;
  int embedded_edge_count = 0;
};

struct PointGroup {
  std::string name;
  std::vector<int> vertices;
};

struct ContinuumMesh {
  std::string source;                 // file it came from, for messages
  std::vector<double> vertex_x, vertex_y;  // m
  std::vector<int> triangle_vertices;      // 3 per triangle, counter-clockwise
  std::vector<int> triangle_region;        // index into region_names
  std::vector<std::string> region_names;   // physical surfaces (material regions)
  std::vector<int> edge_vertices;          // 2 per edge, v0 < v1 is not assumed
  std::vector<int> edge_triangles;         // 2 per edge; second is -1 on the boundary
  std::vector<int> triangle_edges;         // 3 per triangle: local edge k joins local vertices k, k+1
  std::vector<int> edge_curve_group;       // index into curve_groups, or -1
  std::vector<CurveGroup> curve_groups;
  std::vector<PointGroup> point_groups;
  std::vector<int> triangle_grain;         // conforming grain of each triangle (-mesh_grains), -1 outside; empty = none
  int grain_count = 0;

  int vertex_count() const { return static_cast<int>(vertex_x.size()); }
  int triangle_count() const { return static_cast<int>(triangle_region.size()); }
  int edge_count() const { return static_cast<int>(edge_triangles.size() / 2); }
  bool is_boundary_edge(int e) const { return edge_triangles[2 * e + 1] < 0; }

  // Look-ups that throw InputError naming the option and listing what exists.
  int curve_group_index(const std::string& name, const char* option) const;
  int point_group_index(const std::string& name, const char* option) const;
  int region_index(const std::string& name, const char* option) const;
  std::string curve_group_list() const;

  double min_edge_length() const;
  double mean_edge_length() const;
};

struct MeshOptions {
  std::string file;                  // -mesh_file: .geo (meshed here) or .msh (format 4.1)
  double size = 0.0;                 // -mesh_size: target element size, m
  std::vector<std::string> refine_groups;  // -mesh_refine: curve/point groups to refine near
  double refine_size = 0.0;          // -mesh_refine_size: size at those groups, m
  double refine_distance = 0.0;      // -mesh_refine_distance: distance over which size grows back, m
  int algorithm = 6;                 // -mesh_algorithm: gmsh 2D algorithm (5 Delaunay, 6 Frontal-Delaunay)
  std::string save_file;             // -mesh_save: write the generated mesh as .msh 4.1
  int verbosity = 1;                 // -mesh_verbosity: gmsh terminal output level
  double jitter = 0.0;               // -mesh_jitter: interior nodes moved up to this fraction of their shortest edge
  int jitter_seed = 1;               // -mesh_jitter_seed
  DfnOptions dfn;                    // -mesh_dfn_*: a generated fracture network (.geo only)
  GrainTessellationOptions grains;   // -mesh_grain*: conforming Voronoi grains (.geo, OpenCASCADE only)
};

// Reads the mesh_ options (one PetscOptionsBegin block) and validates them.
MeshOptions read_mesh_options(MPI_Comm comm);

// Meshes a .geo (or reads a .msh) through the gmsh API and builds the continuum mesh.
// Rejects inverted or degenerate triangles, non-triangle elements and missing files.
ContinuumMesh load_mesh(const MeshOptions& options);

// Builds edges and validates orientation/quality from raw vertices and triangles.
// Used by load_mesh and by tests that construct meshes directly.
void finish_mesh(ContinuumMesh& mesh, bool reorder = true);  // reorder: along a Hilbert curve (locality)

// Without mechanics the output is the continuum mesh itself: its vertices, triangles and regions, each
// output node its vertex (no cracks: a physics adds its own line elements).
void continuum_output_mesh(const ContinuumMesh& mesh, OutputMesh& out, OutputLayout& layout);

}  // namespace hydrofrac
