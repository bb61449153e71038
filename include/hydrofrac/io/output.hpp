// Output: HDF5 + XDMF fields, CSV time series, summary JSON. Physics modules hand over plain
// arrays (FieldFrame); io never includes them.
#pragma once
#include <hdf5.h>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace hydrofrac {

// A field on the FDEM nodes, the triangles or the crack elements. components: 1 (Scalar),
// 3 (Vector), 6 (Tensor6: xx yy zz xy yz xz). Values are stored row by row.
struct Field {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

struct FieldFrame {
  double time = 0.0;
  std::vector<Field> node_fields, triangle_fields, crack_fields;
};

// Static geometry of the FDEM mesh as io needs it.
struct OutputMesh {
  std::vector<double> node_xy;        // 2 per FDEM node (reference position)
  std::vector<int> triangle_nodes;    // 3 per triangle
  std::vector<int> crack_nodes;       // 2 per crack element (its A-side nodes)
  std::vector<int> triangle_region;
  std::vector<int> triangle_material;  // material (region override or grain mineral) index
  std::vector<int> crack_preexisting;
};

// Creates (or checks) the output folder; throws InputError naming the option when it cannot be written.
void prepare_output_dir(const std::string& dir, const char* option);

class FieldWriter {
 public:
  FieldWriter(const std::string& dir, const OutputMesh& mesh);
  ~FieldWriter();
  FieldWriter(const FieldWriter&) = delete;
  FieldWriter& operator=(const FieldWriter&) = delete;
  // Appends one frame to fields.h5 and rewrites fields.xmf atomically, so both stay readable.
  void write(const FieldFrame& frame);
  int frame_count() const { return static_cast<int>(times_.size()); }

 private:
  void write_xdmf() const;
  std::string dir_;
  hid_t file_ = -1;
  int node_count_, triangle_count_, crack_count_;
  std::vector<double> times_;
  std::vector<FieldFrame> layouts_;  // names/components of each frame (values dropped)
};

class SeriesWriter {
 public:
  SeriesWriter(const std::string& path, std::vector<std::string> columns);
  void row(const std::vector<double>& values);  // flushed at once: a killed run keeps its rows

 private:
  std::ofstream out_;
  size_t columns_;
};

// A flat JSON object writer for summary.json (values are pre-rendered JSON).
class JsonObject {
 public:
  JsonObject& add(const std::string& key, const std::string& text);  // a JSON string
  JsonObject& add(const std::string& key, double number);
  JsonObject& add(const std::string& key, long number);
  JsonObject& add_raw(const std::string& key, const std::string& json);
  std::string str(int indent = 0) const;

 private:
  std::vector<std::pair<std::string, std::string>> items_;
};

std::string json_string(const std::string& text);
// Writes via a temporary file and rename, so a reader never sees half a file.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace hydrofrac
