// What a physics module hands to the output: fields of a frame, one series row, lines for the
// console. Plain data: the modules fill it, io writes it, neither includes the other.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace hydrofrac {

// A field on the output nodes, the triangles or the cracks. components: 1 (Scalar), 3 (Vector),
// 6 (Tensor6: xx yy zz xy yz xz). Values are stored row by row.
struct Field {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

struct FieldFrame {
  double time = 0.0;
  std::vector<Field> node_fields, triangle_fields, crack_fields;
};

// Static geometry of the output mesh as io needs it.
struct OutputMesh {
  std::vector<double> node_xy;         // 2 per node (reference position)
  std::vector<int> triangle_nodes;     // 3 per triangle
  std::vector<int> crack_nodes;        // 2 per crack (the A-side nodes of a crack element, or an edge's ends)
  std::vector<int> triangle_region;
  std::vector<int> triangle_material;  // material (region override or grain mineral) index
  std::vector<int> triangle_grain;     // grain, -1 outside the grains; empty = no grains (not written)
  std::vector<int> crack_preexisting;
};

// How the continuum mesh reaches the output mesh: with mechanics the output is the FDEM mesh (a node
// per triangle corner, a crack per crack element); without, the continuum mesh and its fracture edges.
struct OutputLayout {
  bool fdem = false;
  std::vector<int> node_vertex;    // the mesh vertex of each output node
  std::vector<int> crack_of_edge;  // per mesh edge: the output crack on it, or -1 (fdem)
};

// One series row: every column's name is added with its value, so the two cannot drift apart.
class SeriesRow {
 public:
  void add(std::string column, double value) { columns_.push_back(std::move(column)), values_.push_back(value); }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<double>& values() const { return values_; }

 private:
  std::vector<std::string> columns_;
  std::vector<double> values_;
};

using Lines = std::vector<std::string>;  // console lines, without their newline

// printf into a string, for console lines.
std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace hydrofrac
