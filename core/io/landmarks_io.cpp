#include "core/io/landmarks_io.h"

#include "core/base/errors.h"
#include "core/io/atomic_file.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

namespace mien {

LandmarkSet loadLandmarks(const std::string& path) { return parseLandmarks(readFile(path, std::size_t{64} << 20), path); }

LandmarkSet parseLandmarks(const std::string& text, const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw IoError(path, std::string("not valid JSON (") + e.what() + ")");
  }
  auto bad = [&](const std::string& why) { throw IoError(path, why); };
  if (!j.is_object() || !j.contains("landmarks") || !j["landmarks"].is_array())
    bad("expected an object with a \"landmarks\" array");
  LandmarkSet set;
  if (j.contains("schema")) {
    if (!j["schema"].is_string()) bad("\"schema\" must be a string");
    set.schema = j["schema"].get<std::string>();
  }
  std::set<std::string> names;
  for (const auto& e : j["landmarks"]) {
    if (!e.is_object() || !e.contains("name") || !e["name"].is_string()) bad("every landmark needs a \"name\" string");
    Landmark l;
    l.name = e["name"].get<std::string>();
    if (l.name.empty()) bad("a landmark has an empty name");
    if (!names.insert(l.name).second) bad("landmark '" + l.name + "' appears twice");
    const bool hasVertex = e.contains("vertex"), hasPosition = e.contains("position");
    if (!hasVertex && !hasPosition) bad("landmark '" + l.name + "' has neither \"vertex\" nor \"position\"");
    if (hasVertex) {
      if (!e["vertex"].is_number_integer() || e["vertex"].get<long long>() < 0 || e["vertex"].get<long long>() > (1LL << 31) - 1)
        bad("landmark '" + l.name + "' has a vertex id that is not a non-negative integer");
      l.vertex = e["vertex"].get<int>();
    }
    if (hasPosition) {
      const auto& p = e["position"];
      if (!p.is_array() || p.size() != 3) bad("landmark '" + l.name + "' position must be [x, y, z]");
      for (int k = 0; k < 3; ++k) {
        if (!p[static_cast<size_t>(k)].is_number()) bad("landmark '" + l.name + "' position must hold numbers");
        l.position[k] = p[static_cast<size_t>(k)].get<double>();
      }
      if (!l.position.allFinite()) bad("landmark '" + l.name + "' position is not finite");
    }
    set.landmarks.push_back(l);
  }
  return set;
}

void saveLandmarks(const std::string& path, const LandmarkSet& set) {
  nlohmann::json j;
  j["schema"] = set.schema;
  j["landmarks"] = nlohmann::json::array();
  for (const auto& l : set.landmarks) {
    nlohmann::json e{{"name", l.name}};
    if (l.vertex >= 0)
      e["vertex"] = l.vertex;
    else
      e["position"] = {l.position.x(), l.position.y(), l.position.z()};
    j["landmarks"].push_back(e);
  }
  writeFileAtomic(path, j.dump(2) + "\n");
}

}  // namespace mien
