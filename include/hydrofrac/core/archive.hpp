// The state of a run as named arrays, for checkpoints. One function per module lists its state and
// serves both ways: `archive(a)` stores each item when a.loading() is false and restores it when true,
// so saving and loading cannot drift apart. Scalars are arrays of one value.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace hydrofrac {

class StateArchive {
 public:
  explicit StateArchive(bool loading) : loading_(loading) {}
  virtual ~StateArchive() = default;
  bool loading() const { return loading_; }

  // sized: the array was sized by the setup (mesh, options); a loaded one must have the same length.
  void item(const std::string& name, std::vector<double>& values, bool sized = false);
  void item(const std::string& name, std::vector<int>& values, bool sized = false);
  void item(const std::string& name, std::vector<char>& values, bool sized = false);
  void item(const std::string& name, std::vector<std::uint8_t>& values, bool sized = false);
  void item(const std::string& name, double& value);
  void item(const std::string& name, long& value);
  void item(const std::string& name, int& value);
  void item(const std::string& name, bool& value);
  void item(const std::string& name, std::string& text);
  void item(const std::string& name, double* values, int count);  // a fixed C array

 protected:
  // The storage: write or read one array. A reader throws InputError when the name is missing.
  virtual void doubles(const std::string& name, std::vector<double>& values) = 0;
  virtual void integers(const std::string& name, std::vector<std::int64_t>& values) = 0;
  virtual void bytes(const std::string& name, std::vector<std::uint8_t>& values) = 0;
  virtual std::string source() const = 0;  // for messages: the file

 private:
  void check_size(const std::string& name, std::size_t loaded, std::size_t expected) const;
  template <class T>
  void integer_array(const std::string& name, std::vector<T>& values, bool sized);
  bool loading_;
};

// Stores nothing: the ranks that do not write a checkpoint still run the modules' archive functions.
class DiscardArchive : public StateArchive {
 public:
  DiscardArchive() : StateArchive(false) {}

 protected:
  void doubles(const std::string&, std::vector<double>&) override {}
  void integers(const std::string&, std::vector<std::int64_t>&) override {}
  void bytes(const std::string&, std::vector<std::uint8_t>&) override {}
  std::string source() const override { return "(none)"; }
};

}  // namespace hydrofrac
