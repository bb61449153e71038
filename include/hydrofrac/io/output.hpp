// Output: HDF5 + XDMF fields, CSV time series, summary JSON. Physics modules hand over plain
// arrays (FieldFrame); io never includes them.
#pragma once
#include <hdf5.h>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/core/json.hpp"
#include "hydrofrac/core/report.hpp"

namespace hydrofrac {

// Creates (or checks) the output folder; throws InputError naming the option when it cannot be written.
void prepare_output_dir(const std::string& dir, const char* option);

class FieldWriter {
 public:
  // restart: continue the fields.h5 in dir that the checkpoint's run wrote, keeping the frames it lists
  // and dropping later ones; when dir holds no such file, a new one is begun (resumed() is false).
  FieldWriter(const std::string& dir, const OutputMesh& mesh, StateArchive* restart = nullptr);
  ~FieldWriter();
  FieldWriter(const FieldWriter&) = delete;
  FieldWriter& operator=(const FieldWriter&) = delete;
  // Appends one frame to fields.h5 and rewrites fields.xmf atomically, so both stay readable.
  void write(const FieldFrame& frame);
  int frame_count() const { return static_cast<int>(times_.size()); }
  double last_time() const { return times_.empty() ? -1e300 : times_.back(); }
  bool resumed() const { return resumed_; }
  void archive(StateArchive& a);  // checkpoints: the frames written so far (times and field layouts)

 private:
  void write_xdmf() const;
  void create(const OutputMesh& mesh);
  bool reopen();  // the existing file matches this mesh and holds every listed frame
  bool resumed_ = false;
  std::string dir_;
  hid_t file_ = -1;
  int node_count_, triangle_count_, crack_count_;
  bool has_grains_;  // /mesh/grain written
  std::vector<double> times_;
  std::vector<FieldFrame> layouts_;  // names/components of each frame (values dropped)
};

class SeriesWriter {
 public:
  // restart_text: the series a checkpoint kept (header and rows); it replaces the file, and rows follow.
  SeriesWriter(const std::string& path, std::vector<std::string> columns, const std::string* restart_text = nullptr);
  void row(const std::vector<double>& values);  // flushed at once: a killed run keeps its rows

 private:
  std::ofstream out_;
  size_t columns_;
};

// Writes via a temporary file and rename, so a reader never sees half a file.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace hydrofrac
