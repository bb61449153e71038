// Look-ups on the open gmsh model shared by the generators that add to it (DFN, grains).
#pragma once
#include <string>

#include "hydrofrac/mesh/grains.hpp"

namespace hydrofrac {

// The first surface of the physical surface `name` ("" = the model's first surface); InputError
// naming `option` when there is none.
int model_surface(const std::string& name, const std::string& option, const std::string& file);

// The surface's boundary curves (holes included), each sampled at 128 segments, and its points.
BoundaryPolyline sample_boundary(int surface);

}  // namespace hydrofrac
