#include "hydrofrac/io/checkpoint.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "hydrofrac/core/error.hpp"

namespace hydrofrac {

namespace {
const char* kCompleteMarker = "checkpoint_complete";

void quiet_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }  // our messages, not HDF5's stack
}  // namespace

CheckpointWriter::CheckpointWriter(const std::string& path)
    : StateArchive(false), path_(path), temporary_(path + ".tmp") {
  quiet_hdf5();
  file_ = H5Fcreate(temporary_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw Error("cannot create the checkpoint " + temporary_);
}

CheckpointWriter::~CheckpointWriter() {
  if (file_ < 0) return;
  H5Fclose(file_);
  std::remove(temporary_.c_str());  // not committed: drop the partial file
}

void CheckpointWriter::write(const std::string& name, hid_t type, const void* data, std::size_t count) {
  hsize_t dims[1] = {static_cast<hsize_t>(count)};
  hid_t space = H5Screate_simple(1, dims, nullptr);
  hid_t set = H5Dcreate2(file_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  herr_t status = set < 0 ? -1 : (count > 0 ? H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0);
  if (set >= 0) H5Dclose(set);
  H5Sclose(space);
  if (status < 0) throw Error("cannot write '" + name + "' to the checkpoint " + temporary_);
}

void CheckpointWriter::doubles(const std::string& name, std::vector<double>& values) {
  write(name, H5T_NATIVE_DOUBLE, values.data(), values.size());
}
void CheckpointWriter::integers(const std::string& name, std::vector<std::int64_t>& values) {
  write(name, H5T_NATIVE_INT64, values.data(), values.size());
}
void CheckpointWriter::bytes(const std::string& name, std::vector<std::uint8_t>& values) {
  write(name, H5T_NATIVE_UINT8, values.data(), values.size());
}

void CheckpointWriter::commit() {
  std::vector<std::int64_t> one{1};
  integers(kCompleteMarker, one);
  const herr_t status = H5Fclose(file_);
  file_ = -1;
  std::error_code error;
  if (status >= 0) std::filesystem::rename(temporary_, path_, error);
  if (status < 0 || error)
    throw Error("cannot move the checkpoint " + temporary_ + " to " + path_ + (error ? ": " + error.message() : ""));
}

CheckpointReader::CheckpointReader(const std::string& path, const char* option)
    : StateArchive(true), path_(path), option_(option) {
  quiet_hdf5();
  if (!std::ifstream(path).good())
    throw InputError("option -" + option_ + " = " + path + ": file not found or not readable");
  if (H5Fis_hdf5(path.c_str()) <= 0 || (file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) < 0)
    throw InputError("option -" + option_ + " = " + path + ": not a readable HDF5 checkpoint (truncated or corrupt)");
  if (!has(kCompleteMarker))
    throw InputError("option -" + option_ + " = " + path +
                     ": the checkpoint is incomplete (its writer was stopped while writing it)");
}

CheckpointReader::~CheckpointReader() {
  if (file_ >= 0) H5Fclose(file_);
}

bool CheckpointReader::has(const std::string& name) const { return H5Lexists(file_, name.c_str(), H5P_DEFAULT) > 0; }

std::size_t CheckpointReader::open(const std::string& name, hid_t& set) const {
  if (!has(name))
    throw InputError("option -" + option_ + " = " + path_ + ": the checkpoint has no '" + name +
                     "': it was written by another scene or version");
  set = H5Dopen2(file_, name.c_str(), H5P_DEFAULT);
  hid_t space = set < 0 ? -1 : H5Dget_space(set);
  hssize_t count = space < 0 ? -1 : H5Sget_simple_extent_npoints(space);
  if (space >= 0) H5Sclose(space);
  if (count < 0)
    throw InputError("option -" + option_ + " = " + path_ + ": cannot read '" + name + "' (corrupt checkpoint)");
  return static_cast<std::size_t>(count);
}

template <class T>
void CheckpointReader::read(const std::string& name, hid_t type, std::vector<T>& values) const {
  hid_t set = -1;
  values.resize(open(name, set));
  const herr_t status = values.empty() ? 0 : H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Dclose(set);
  if (status < 0)
    throw InputError("option -" + option_ + " = " + path_ + ": cannot read '" + name + "' (corrupt checkpoint)");
}

void CheckpointReader::doubles(const std::string& name, std::vector<double>& values) {
  read(name, H5T_NATIVE_DOUBLE, values);
}
void CheckpointReader::integers(const std::string& name, std::vector<std::int64_t>& values) {
  read(name, H5T_NATIVE_INT64, values);
}
void CheckpointReader::bytes(const std::string& name, std::vector<std::uint8_t>& values) {
  read(name, H5T_NATIVE_UINT8, values);
}

}  // namespace hydrofrac
