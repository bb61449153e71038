// Random displacement of the interior mesh nodes (inside gmsh's model, before extraction).
#pragma once

namespace hydrofrac {

// Moves every node that gmsh classifies on a surface's interior (not on a curve or a point: boundaries,
// notches, wells and joints keep their nodes) by a random vector uniform in a disc of radius
// fraction x the shortest edge at that node. A move that leaves a triangle with less than a third of
// its area (or inverts it) is halved, up to four times, then dropped. Deterministic for a seed.
// Returns the number of nodes moved.
int jitter_surface_nodes(double fraction, int seed);

}  // namespace hydrofrac
