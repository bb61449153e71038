#include "hydrofrac/core/json.hpp"

#include <cmath>

#include "hydrofrac/core/options.hpp"

namespace hydrofrac {

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (c == '\n') out += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) out += ' ';
    else out += c;
  }
  return out + "\"";
}

JsonObject& JsonObject::add(const std::string& key, const std::string& text) { return add_raw(key, json_string(text)); }
JsonObject& JsonObject::add(const std::string& key, double number) {
  return add_raw(key, std::isfinite(number) ? format_number(number) : "null");
}
JsonObject& JsonObject::add(const std::string& key, long number) { return add_raw(key, std::to_string(number)); }
JsonObject& JsonObject::add_raw(const std::string& key, const std::string& json) {
  items_.emplace_back(key, json);
  return *this;
}

JsonObject& JsonObject::append(const JsonObject& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
  return *this;
}

std::string JsonObject::str(int indent) const {
  std::string pad(indent + 2, ' '), out = "{\n";
  for (size_t i = 0; i < items_.size(); ++i)
    out += pad + json_string(items_[i].first) + ": " + items_[i].second + (i + 1 < items_.size() ? ",\n" : "\n");
  return out + std::string(indent, ' ') + "}";
}

}  // namespace hydrofrac
