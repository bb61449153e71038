// Conforming grains cut into the open gmsh model (OpenCASCADE kernel).
#pragma once
#include <string>
#include <unordered_map>
#include <vector>

#include "hydrofrac/mesh/grains.hpp"

namespace hydrofrac {

struct GrainPieces {
  std::vector<int> surfaces;                    // the gmsh surfaces the grain surface became
  std::unordered_map<int, int> grain_of_surface;  // their grains, 0 .. count - 1
  int count = 0;                                // grains
  int joined = 0;                               // pieces cut off by the boundary that joined a neighbour
  double spacing = 0.0;                         // seed spacing, m
  double element_size = 0.0;                    // element size inside the grains, m
};

// Seeds the grains in the surface, fragments their Voronoi edges into it (the physical groups keep
// their fragments) and synchronises the model. InputError when the surface is not OpenCASCADE's.
GrainPieces add_grains(const GrainTessellationOptions& options, const std::string& file);

}  // namespace hydrofrac
