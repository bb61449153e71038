#include "hydrofrac/core/archive.hpp"

#include "hydrofrac/core/error.hpp"

namespace hydrofrac {

void StateArchive::check_size(const std::string& name, std::size_t loaded, std::size_t expected) const {
  if (loaded != expected)
    throw InputError("checkpoint " + source() + ": '" + name + "' holds " + std::to_string(loaded) +
                     " values where this run has " + std::to_string(expected) +
                     ": it was written by another scene, mesh or set of options");
}

void StateArchive::item(const std::string& name, std::vector<double>& values, bool sized) {
  const std::size_t expected = values.size();
  doubles(name, values);
  if (loading_ && sized) check_size(name, values.size(), expected);
}

template <class T>
void StateArchive::integer_array(const std::string& name, std::vector<T>& values, bool sized) {
  std::vector<std::int64_t> wide(values.begin(), values.end());
  integers(name, wide);
  if (!loading_) return;
  if (sized) check_size(name, wide.size(), values.size());
  values.assign(wide.begin(), wide.end());
}

void StateArchive::item(const std::string& name, std::vector<int>& values, bool sized) {
  integer_array(name, values, sized);
}

void StateArchive::item(const std::string& name, std::vector<char>& values, bool sized) {
  std::vector<std::uint8_t> raw(values.begin(), values.end());
  item(name, raw, false);
  if (!loading_) return;
  if (sized) check_size(name, raw.size(), values.size());
  values.assign(raw.begin(), raw.end());
}

void StateArchive::item(const std::string& name, std::vector<std::uint8_t>& values, bool sized) {
  const std::size_t expected = values.size();
  bytes(name, values);
  if (loading_ && sized) check_size(name, values.size(), expected);
}

void StateArchive::item(const std::string& name, double& value) {
  std::vector<double> one{value};
  doubles(name, one);
  if (loading_) check_size(name, one.size(), 1), value = one[0];
}

void StateArchive::item(const std::string& name, long& value) {
  std::vector<std::int64_t> one{value};
  integers(name, one);
  if (loading_) check_size(name, one.size(), 1), value = static_cast<long>(one[0]);
}

void StateArchive::item(const std::string& name, int& value) {
  long wide = value;
  item(name, wide);
  value = static_cast<int>(wide);
}

void StateArchive::item(const std::string& name, bool& value) {
  long wide = value ? 1 : 0;
  item(name, wide);
  value = wide != 0;
}

void StateArchive::item(const std::string& name, std::string& text) {
  std::vector<std::uint8_t> raw(text.begin(), text.end());
  bytes(name, raw);
  if (loading_) text.assign(raw.begin(), raw.end());
}

void StateArchive::item(const std::string& name, double* values, int count) {
  std::vector<double> copy(values, values + count);
  doubles(name, copy);
  if (!loading_) return;
  check_size(name, copy.size(), static_cast<std::size_t>(count));
  std::copy(copy.begin(), copy.end(), values);
}

}  // namespace hydrofrac
