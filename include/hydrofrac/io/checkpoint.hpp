// Checkpoint files: a flat HDF5 file of named 1-D arrays (StateArchive). A writer fills FILE.tmp and
// renames it over FILE on commit, so a run killed while writing keeps its previous checkpoint; the
// last dataset written marks the file complete, and a reader refuses a file without it.
#pragma once
#include <hdf5.h>

#include <string>

#include "hydrofrac/core/archive.hpp"

namespace hydrofrac {

class CheckpointWriter : public StateArchive {
 public:
  explicit CheckpointWriter(const std::string& path);
  ~CheckpointWriter() override;
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;
  void commit();  // marks the file complete, closes it and moves it into place

 protected:
  void doubles(const std::string& name, std::vector<double>& values) override;
  void integers(const std::string& name, std::vector<std::int64_t>& values) override;
  void bytes(const std::string& name, std::vector<std::uint8_t>& values) override;
  std::string source() const override { return path_; }

 private:
  void write(const std::string& name, hid_t type, const void* data, std::size_t count);
  std::string path_, temporary_;
  hid_t file_ = -1;
};

class CheckpointReader : public StateArchive {
 public:
  // Throws InputError naming `option` when the file is missing, not HDF5, or incomplete.
  CheckpointReader(const std::string& path, const char* option);
  ~CheckpointReader() override;
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;
  bool has(const std::string& name) const;

 protected:
  void doubles(const std::string& name, std::vector<double>& values) override;
  void integers(const std::string& name, std::vector<std::int64_t>& values) override;
  void bytes(const std::string& name, std::vector<std::uint8_t>& values) override;
  std::string source() const override { return path_; }

 private:
  std::size_t open(const std::string& name, hid_t& set) const;
  template <class T>
  void read(const std::string& name, hid_t type, std::vector<T>& values) const;
  std::string path_, option_;
  hid_t file_ = -1;
};

}  // namespace hydrofrac
