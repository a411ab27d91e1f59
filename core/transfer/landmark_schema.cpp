#include "core/transfer/landmark_schema.h"

#include "core/base/errors.h"
#include "core/transfer/builtin_schema.h"  // generated: kBuiltinSchemaJson

#include <nlohmann/json.hpp>

#include <set>

namespace mien {

int LandmarkSchema::find(const std::string& landmark) const {
  for (size_t i = 0; i < entries.size(); ++i)
    if (entries[i].name == landmark) return static_cast<int>(i);
  return -1;
}

std::string LandmarkSchema::mirrorOf(const std::string& landmark) const {
  const int i = find(landmark);
  return i < 0 ? std::string() : entries[static_cast<size_t>(i)].mirror;
}

LandmarkSchema parseLandmarkSchema(const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(std::string("landmark schema: not JSON (") + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("schema") || !j["schema"].is_string() || !j.contains("landmarks") ||
      !j["landmarks"].is_array())
    throw InvalidInput("landmark schema: needs a \"schema\" name and a \"landmarks\" array");
  LandmarkSchema s;
  s.name = j["schema"].get<std::string>();
  if (j.contains("description") && j["description"].is_string()) s.description = j["description"].get<std::string>();
  std::set<std::string> names;
  for (const auto& e : j["landmarks"]) {
    if (!e.is_object() || !e.contains("name") || !e["name"].is_string() || e["name"].get<std::string>().empty())
      throw InvalidInput("landmark schema '" + s.name + "': every landmark needs a non-empty \"name\"");
    LandmarkSchemaEntry entry;
    entry.name = e["name"].get<std::string>();
    if (e.contains("mirror") && e["mirror"].is_string()) entry.mirror = e["mirror"].get<std::string>();
    if (e.contains("description") && e["description"].is_string()) entry.description = e["description"].get<std::string>();
    if (!names.insert(entry.name).second)
      throw InvalidInput("landmark schema '" + s.name + "': '" + entry.name + "' appears twice");
    s.entries.push_back(std::move(entry));
  }
  for (const auto& e : s.entries) {
    if (e.mirror.empty()) continue;
    if (s.mirrorOf(e.mirror) != e.name)
      throw InvalidInput("landmark schema '" + s.name + "': the mirror of '" + e.name + "' is '" + e.mirror +
                         "', which does not name it back");
  }
  return s;
}

const LandmarkSchema& builtinLandmarkSchema() {
  static const LandmarkSchema schema = parseLandmarkSchema(kBuiltinSchemaJson);
  return schema;
}

}  // namespace mien
