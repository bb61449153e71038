#include "hydrofrac/io/output.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <utility>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/core/options.hpp"

namespace hydrofrac {

namespace fs = std::filesystem;

void prepare_output_dir(const std::string& dir, const char* option) {
  std::error_code error;
  fs::create_directories(dir, error);
  const std::string probe = dir + "/.hydrofrac_write_test";
  std::ofstream test(probe);
  if (error || !test.good())
    throw InputError("option -" + std::string(option) + " = " + dir + ": cannot create or write this folder" +
                     (error ? " (" + error.message() + ")" : ""));
  test.close();
  fs::remove(probe, error);
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << content;
    if (!out.good()) throw Error("cannot write " + temporary);
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) throw Error("cannot rename " + temporary + " to " + path + ": " + error.message());
}

namespace {
void check_h5(herr_t status, const std::string& what) {
  if (status < 0) throw Error("HDF5 failed to " + what);
}

template <class T>
void write_dataset(hid_t parent, const std::string& name, const std::vector<T>& data, hsize_t rows, hsize_t cols) {
  hsize_t dims[2] = {rows, cols};
  hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
  hid_t type = std::is_same<T, double>::value ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT;
  hid_t set = H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) throw Error("HDF5 failed to create dataset " + name);
  herr_t status = (rows > 0 && cols > 0) ? H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) : 0;
  H5Dclose(set);
  H5Sclose(space);
  check_h5(status, "write dataset " + name);
}

std::string frame_group(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%06d", index);
  return name;
}

const char* attribute_type(int components) {
  return components == 1 ? "Scalar" : components == 3 ? "Vector" : components == 6 ? "Tensor6" : "Matrix";
}
}  // namespace

FieldWriter::FieldWriter(const std::string& dir, const OutputMesh& mesh, StateArchive* restart)
    : dir_(dir),
      node_count_(static_cast<int>(mesh.node_xy.size() / 2)),
      triangle_count_(static_cast<int>(mesh.triangle_nodes.size() / 3)),
      crack_count_(static_cast<int>(mesh.crack_nodes.size() / 2)),
      has_grains_(!mesh.triangle_grain.empty()) {
  if (restart) {
    archive(*restart);
    if (reopen()) {
      resumed_ = true;
      write_xdmf();
      return;
    }
    times_.clear();
    layouts_.clear();
  }
  create(mesh);
}

void FieldWriter::create(const OutputMesh& mesh) {
  file_ = H5Fcreate((dir_ + "/fields.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw Error("cannot create " + dir_ + "/fields.h5");
  hid_t group = H5Gcreate2(file_, "/mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  write_dataset(group, "xy", mesh.node_xy, node_count_, 2);
  write_dataset(group, "triangles", mesh.triangle_nodes, triangle_count_, 3);
  write_dataset(group, "cracks", mesh.crack_nodes, crack_count_, 2);
  write_dataset(group, "region", mesh.triangle_region, triangle_count_, 1);
  write_dataset(group, "material", mesh.triangle_material, triangle_count_, 1);
  if (!mesh.triangle_grain.empty()) write_dataset(group, "grain", mesh.triangle_grain, triangle_count_, 1);
  write_dataset(group, "crack_preexisting", mesh.crack_preexisting, crack_count_, 1);
  H5Gclose(group);
  check_h5(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush fields.h5");
}

bool FieldWriter::reopen() {
  const std::string path = dir_ + "/fields.h5";
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!std::ifstream(path).good() || H5Fis_hdf5(path.c_str()) <= 0) return false;
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file_ < 0) return false;
  bool matches = H5Lexists(file_, "/mesh", H5P_DEFAULT) > 0 && H5Lexists(file_, "/mesh/xy", H5P_DEFAULT) > 0;
  if (matches) {
    hid_t set = H5Dopen2(file_, "/mesh/xy", H5P_DEFAULT);
    hid_t space = H5Dget_space(set);
    hsize_t dims[2] = {0, 0};
    matches = H5Sget_simple_extent_ndims(space) == 2 && H5Sget_simple_extent_dims(space, dims, nullptr) == 2 &&
              dims[0] == static_cast<hsize_t>(node_count_);
    H5Sclose(space);
    H5Dclose(set);
  }
  for (int i = 0; matches && i < frame_count(); ++i) matches = H5Lexists(file_, frame_group(i).c_str(), H5P_DEFAULT) > 0;
  if (!matches) {
    H5Fclose(file_);
    file_ = -1;
    return false;
  }
  for (int i = frame_count(); H5Lexists(file_, frame_group(i).c_str(), H5P_DEFAULT) > 0; ++i)
    H5Ldelete(file_, frame_group(i).c_str(), H5P_DEFAULT);  // frames written after the checkpoint
  check_h5(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush fields.h5");
  return true;
}

// The layouts as text, a line per field: frame, place (n node, t triangle, c crack), components, name.
void FieldWriter::archive(StateArchive& a) {
  a.item("fields.times", times_);
  std::string text;
  for (size_t i = 0; i < layouts_.size() && !a.loading(); ++i) {
    const FieldFrame& f = layouts_[i];
    for (auto [place, list] : {std::pair{'n', &f.node_fields}, std::pair{'t', &f.triangle_fields},
                               std::pair{'c', &f.crack_fields}})
      for (const Field& field : *list) text += std::to_string(i) + " " + place + " " + std::to_string(field.components) + " " + field.name + "\n";
  }
  a.item("fields.layouts", text);
  if (!a.loading()) return;
  layouts_.assign(times_.size(), FieldFrame{});
  for (size_t i = 0; i < times_.size(); ++i) layouts_[i].time = times_[i];
  std::istringstream lines(text);
  size_t frame;
  char place;
  int components;
  std::string name;
  while (lines >> frame >> place >> components >> name) {
    if (frame >= layouts_.size()) throw InputError("checkpoint: the field layouts list frame " + std::to_string(frame) +
                                                   " of " + std::to_string(layouts_.size()));
    FieldFrame& f = layouts_[frame];
    (place == 'n' ? f.node_fields : place == 't' ? f.triangle_fields : f.crack_fields).push_back({name, components, {}});
  }
}

FieldWriter::~FieldWriter() {
  if (file_ >= 0) H5Fclose(file_);
}

void FieldWriter::write(const FieldFrame& frame) {
  LogEventScope scope(log_events().io_fields);
  const int index = frame_count();
  hid_t group = H5Gcreate2(file_, frame_group(index).c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (group < 0) throw Error("HDF5 failed to create " + frame_group(index));
  auto write_all = [&](const std::vector<Field>& fields, int rows) {
    for (const Field& f : fields) {
      if (f.values.size() != static_cast<size_t>(rows) * f.components)
        throw Error("output field " + f.name + " has " + std::to_string(f.values.size()) + " values, expected " +
                    std::to_string(rows * f.components));
      for (double v : f.values)
        if (!std::isfinite(v)) throw InstabilityError("output field " + f.name + " holds NaN/Inf; not written");
      write_dataset(group, f.name, f.values, rows, f.components);
    }
  };
  try {
    write_all(frame.node_fields, node_count_);
    write_all(frame.triangle_fields, triangle_count_);
    write_all(frame.crack_fields, crack_count_);
  } catch (...) {
    H5Gclose(group);
    H5Ldelete(file_, frame_group(index).c_str(), H5P_DEFAULT);
    H5Fflush(file_, H5F_SCOPE_GLOBAL);
    throw;
  }
  hsize_t one = 1;
  hid_t space = H5Screate_simple(1, &one, nullptr);
  hid_t attribute = H5Acreate2(group, "time", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attribute, H5T_NATIVE_DOUBLE, &frame.time);
  H5Aclose(attribute);
  H5Sclose(space);
  H5Gclose(group);
  check_h5(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush fields.h5");
  times_.push_back(frame.time);
  FieldFrame layout = frame;
  for (auto* list : {&layout.node_fields, &layout.triangle_fields, &layout.crack_fields})
    for (Field& f : *list) f.values.clear();
  layouts_.push_back(std::move(layout));
  write_xdmf();
}

void FieldWriter::write_xdmf() const {
  std::ostringstream x;
  x.precision(17);
  auto item = [&](const std::string& path, long rows, int cols, bool integer) {
    x << "<DataItem Dimensions=\"" << rows << (cols > 1 ? " " + std::to_string(cols) : "") << "\" NumberType=\""
      << (integer ? "Int" : "Float") << "\" Precision=\"" << (integer ? 4 : 8) << "\" Format=\"HDF\">fields.h5:"
      << path << "</DataItem>";
  };
  auto attributes = [&](const std::vector<Field>& fields, int index, const char* center, long rows) {
    for (const Field& f : fields) {
      x << "      <Attribute Name=\"" << f.name << "\" AttributeType=\"" << attribute_type(f.components)
        << "\" Center=\"" << center << "\">";
      item(frame_group(index) + "/" + f.name, rows, f.components, false);
      x << "</Attribute>\n";
    }
  };
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n";
  for (int grid = 0; grid < 2; ++grid) {
    const char* name = grid == 0 ? "rock" : "cracks";
    x << "  <Grid Name=\"" << name << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (size_t i = 0; i < times_.size(); ++i) {
      x << "    <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n      <Time Value=\"" << times_[i] << "\"/>\n";
      if (grid == 0) {
        x << "      <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << triangle_count_ << "\">";
        item("/mesh/triangles", triangle_count_, 3, true);
      } else {
        x << "      <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"" << crack_count_
          << "\">";
        item("/mesh/cracks", crack_count_, 2, true);
      }
      x << "</Topology>\n      <Geometry GeometryType=\"XY\">";
      item("/mesh/xy", node_count_, 2, false);
      x << "</Geometry>\n";
      const FieldFrame& layout = layouts_[i];
      attributes(layout.node_fields, static_cast<int>(i), "Node", node_count_);
      if (grid == 0) {
        for (const char* cell_field : {"region", "material", "grain"}) {
          if (!has_grains_ && std::string(cell_field) == "grain") continue;
          x << "      <Attribute Name=\"" << cell_field << "\" AttributeType=\"Scalar\" Center=\"Cell\">";
          item(std::string("/mesh/") + cell_field, triangle_count_, 1, true);
          x << "</Attribute>\n";
        }
        attributes(layout.triangle_fields, static_cast<int>(i), "Cell", triangle_count_);
      } else {
        x << "      <Attribute Name=\"preexisting\" AttributeType=\"Scalar\" Center=\"Cell\">";
        item("/mesh/crack_preexisting", crack_count_, 1, true);
        x << "</Attribute>\n";
        attributes(layout.crack_fields, static_cast<int>(i), "Cell", crack_count_);
      }
      x << "    </Grid>\n";
    }
    x << "  </Grid>\n";
  }
  x << " </Domain>\n</Xdmf>\n";
  write_file_atomically(dir_ + "/fields.xmf", x.str());
}

SeriesWriter::SeriesWriter(const std::string& path, std::vector<std::string> columns, const std::string* restart_text)
    : out_(path, std::ios::trunc), columns_(columns.size()) {
  if (!out_.good()) throw Error("cannot create " + path);
  std::string header;
  for (size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  if (restart_text && restart_text->compare(0, header.size() + 1, header + "\n") != 0)
    throw InputError("checkpoint: its series.csv has other columns than this run (" + header + ")");
  out_ << (restart_text ? *restart_text : header + "\n") << std::flush;
  out_.precision(12);
}

void SeriesWriter::row(const std::vector<double>& values) {
  LogEventScope scope(log_events().io_series);
  if (values.size() != columns_) throw Error("series row has the wrong number of columns");
  for (size_t i = 0; i < values.size(); ++i) out_ << (i ? "," : "") << values[i];
  out_ << '\n' << std::flush;
}

}  // namespace hydrofrac
