// A flat JSON object writer for summary.json: keys in the order added, values pre-rendered JSON.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace hydrofrac {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, const std::string& text);  // a JSON string
  JsonObject& add(const std::string& key, double number);
  JsonObject& add(const std::string& key, long number);
  JsonObject& add_raw(const std::string& key, const std::string& json);
  JsonObject& append(const JsonObject& other);  // its entries after these
  std::string str(int indent = 0) const;
  bool empty() const { return items_.empty(); }

 private:
  std::vector<std::pair<std::string, std::string>> items_;
};

std::string json_string(const std::string& text);

}  // namespace hydrofrac
