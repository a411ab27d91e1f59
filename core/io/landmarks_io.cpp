#include "core/io/landmarks_io.h"

#include "core/base/errors.h"
#include "core/io/atomic_file.h"

#include "core/mesh/landmark_names.h"

#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

namespace mien {

namespace {
constexpr int kIctPoints = 68;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n\"");
  if (a == std::string::npos) return {};
  const size_t b = s.find_last_not_of(" \t\r\n\"");
  return s.substr(a, b - a + 1);
}

// A whole cell as a finite number, or nothing.
bool number(const std::string& cell, double& out) {
  const std::string t = trim(cell);
  if (t.empty()) return false;
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && std::isfinite(out);
}

bool vertexId(const std::string& cell, int& out) {
  const std::string t = trim(cell);
  long long v = -1;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || v < 0 || v > (1LL << 31) - 1) return false;
  out = static_cast<int>(v);
  return true;
}

void addUnique(LandmarkSet& set, std::set<std::string>& names, Landmark l, const std::string& path) {
  if (l.name.empty()) throw IoError(path, "a landmark has an empty name");
  if (!names.insert(l.name).second) throw IoError(path, "landmark '" + l.name + "' appears twice");
  set.landmarks.push_back(std::move(l));
}

LandmarkSet parseIct(const nlohmann::json& j, const std::string& path) {
  const auto& ids = j["idx_to_landmark_verts"];
  if (!ids.is_array() || ids.size() != kIctPoints)
    throw IoError(path, "\"idx_to_landmark_verts\" must list the 68 landmark vertex ids (it has " +
                            std::to_string(ids.is_array() ? ids.size() : 0) + ")");
  LandmarkSet set{"multi-pie-68", {}};
  for (size_t k = 0; k < ids.size(); ++k) {
    if (!ids[k].is_number_integer() || ids[k].get<long long>() < 0 || ids[k].get<long long>() > (1LL << 31) - 1)
      throw IoError(path, "\"idx_to_landmark_verts\" entry " + std::to_string(k) + " is not a non-negative vertex id");
    set.landmarks.push_back({"ict_" + std::to_string(k), ids[k].get<int>(), Vec3::Zero()});
  }
  return set;
}

LandmarkSet parsePp(const std::string& text, const std::string& path) {
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_buffer(text.data(), text.size());
  if (!ok) throw IoError(path, std::string("not valid XML (") + ok.description() + " at byte " + std::to_string(ok.offset) + ")");
  const pugi::xml_node root = doc.child("PickedPoints");
  if (!root) throw IoError(path, "not a MeshLab picked-points file (no <PickedPoints> element)");
  LandmarkSet set;
  if (const pugi::xml_node d = root.child("DocumentData").child("templateName")) set.schema = d.attribute("name").value();
  std::set<std::string> names;
  int index = 0;
  for (const pugi::xml_node pt : root.children("point")) {
    ++index;
    if (const pugi::xml_attribute active = pt.attribute("active"); active && std::string(active.value()) == "0") continue;
    Landmark l;
    l.name = pt.attribute("name") ? std::string(pt.attribute("name").value()) : std::to_string(index - 1);
    for (int k = 0; k < 3; ++k) {
      const char* axis = k == 0 ? "x" : k == 1 ? "y" : "z";
      const pugi::xml_attribute a = pt.attribute(axis);
      if (!a || !number(a.value(), l.position[k]))
        throw IoError(path, "point '" + l.name + "' needs a finite " + axis + " coordinate");
    }
    addUnique(set, names, std::move(l), path);
  }
  if (set.landmarks.empty()) throw IoError(path, "the file holds no picked point");
  return set;
}

std::vector<std::string> splitRow(const std::string& line, char sep) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) cells.push_back(cell);
  if (!line.empty() && line.back() == sep) cells.emplace_back();
  return cells;
}

LandmarkSet parseCsv(const std::string& text, const std::string& path) {
  // Columns by header (any order), else by count: name,vertex or name,x,y,z.
  std::map<std::string, int> column;
  LandmarkSet set;
  std::set<std::string> names;
  std::istringstream in(text);
  std::string line;
  int row = 0;
  bool first = true;
  char sep = ',';
  while (std::getline(in, line)) {
    ++row;
    if (row == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a byte-order mark
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (first) sep = t.find(',') != std::string::npos ? ',' : t.find(';') != std::string::npos ? ';' : '\t';
    std::vector<std::string> cells = splitRow(t, sep);
    const std::string where = "row " + std::to_string(row);
    if (first) {
      first = false;
      double unused = 0.0;
      if (cells.size() >= 2 && !number(cells[1], unused)) {  // a header
        for (size_t k = 0; k < cells.size(); ++k) column[lower(trim(cells[k]))] = static_cast<int>(k);
        const bool position = column.count("x") && column.count("y") && column.count("z");
        if (!column.count("name") || (!column.count("vertex") && !position))
          throw IoError(path, "the header must name a \"name\" column and \"vertex\" or \"x\", \"y\", \"z\" columns");
        continue;
      }
      if (cells.size() == 2)
        column = {{"name", 0}, {"vertex", 1}};
      else if (cells.size() == 4)
        column = {{"name", 0}, {"x", 1}, {"y", 2}, {"z", 3}};
      else
        throw IoError(path, where + ": expected name,vertex or name,x,y,z (or a header naming the columns)");
    }
    auto cell = [&](const char* name) -> std::string {
      const auto it = column.find(name);
      if (it == column.end() || it->second >= static_cast<int>(cells.size())) return {};
      return cells[static_cast<size_t>(it->second)];
    };
    Landmark l;
    l.name = trim(cell("name"));
    if (!trim(cell("vertex")).empty() && !vertexId(cell("vertex"), l.vertex))
      throw IoError(path, where + ": the vertex '" + trim(cell("vertex")) + "' is not a non-negative integer");
    const bool hasPosition = !trim(cell("x")).empty() || !trim(cell("y")).empty() || !trim(cell("z")).empty();
    if (hasPosition || l.vertex < 0)
      for (int k = 0; k < 3; ++k) {
        const char* axis = k == 0 ? "x" : k == 1 ? "y" : "z";
        if (!number(cell(axis), l.position[k]))
          throw IoError(path, where + ": landmark '" + l.name + "' needs a vertex or a finite " + axis + " coordinate");
      }
    addUnique(set, names, std::move(l), path + " " + where);
  }
  if (set.landmarks.empty()) throw IoError(path, "the file holds no landmark");
  return set;
}

LandmarkSet parseMienJson(const std::string& text, const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw IoError(path, std::string("not valid JSON (") + e.what() + ")");
  }
  auto bad = [&](const std::string& why) { throw IoError(path, why); };
  if (j.is_object() && !j.contains("landmarks") && j.contains("idx_to_landmark_verts")) return parseIct(j, path);
  if (!j.is_object() || !j.contains("landmarks") || !j["landmarks"].is_array())
    bad("expected an object with a \"landmarks\" array (Mien's) or an \"idx_to_landmark_verts\" array (ICT-FaceKit's)");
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
    if (e.contains("confidence")) {
      const auto& c = e["confidence"];
      if (!c.is_number() || !(c.get<double>() >= 0.0 && c.get<double>() <= 1.0))
        bad("landmark '" + l.name + "' has a confidence that is not a number from 0 to 1");
      set.confidence.resize(set.landmarks.size(), 1.0);
      set.confidence.push_back(c.get<double>());
    }
    set.landmarks.push_back(l);
  }
  if (!set.confidence.empty()) set.confidence.resize(set.landmarks.size(), 1.0);
  return set;
}

std::string mienJson(const LandmarkSet& set) {
  nlohmann::json j;
  j["schema"] = set.schema;
  j["landmarks"] = nlohmann::json::array();
  for (const auto& l : set.landmarks) {
    nlohmann::json e{{"name", l.name}};
    if (l.vertex >= 0)
      e["vertex"] = l.vertex;
    else
      e["position"] = {l.position.x(), l.position.y(), l.position.z()};
    if (set.confidence.size() == set.landmarks.size()) e["confidence"] = set.confidence[j["landmarks"].size()];
    j["landmarks"].push_back(e);
  }
  return j.dump(2) + "\n";
}

std::string ictJson(const LandmarkSet& set, const std::string& path) {
  std::vector<int> ids(kIctPoints, -1);
  for (const Landmark& l : set.landmarks) {
    const auto p = parsePoint68(l.name);
    if (!p || l.vertex < 0) continue;
    ids[static_cast<size_t>(p->index)] = l.vertex;
  }
  const auto missing = std::count(ids.begin(), ids.end(), -1);
  if (missing > 0)
    throw IoError(path, "ICT-FaceKit's vertex_indices form holds the 68 numbered points by vertex (ict_0 ... ict_67); " +
                            std::to_string(missing) + " of them are not in this set");
  nlohmann::json j;
  j["idx_to_landmark_verts"] = ids;
  return j.dump(2) + "\n";
}

std::string ppXml(const LandmarkSet& set) {
  pugi::xml_document doc;
  doc.append_child(pugi::node_doctype).set_value("PickedPoints");
  pugi::xml_node root = doc.append_child("PickedPoints");
  pugi::xml_node data = root.append_child("DocumentData");
  data.append_child("DataFileName").append_attribute("name") = "";
  data.append_child("templateName").append_attribute("name") = set.schema.c_str();
  for (const Landmark& l : set.landmarks) {
    pugi::xml_node pt = root.append_child("point");
    pt.append_attribute("x") = l.position.x();
    pt.append_attribute("y") = l.position.y();
    pt.append_attribute("z") = l.position.z();
    pt.append_attribute("active") = 1;
    pt.append_attribute("name") = l.name.c_str();
  }
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default | pugi::format_no_declaration);
  return out.str();
}

std::string csvText(const LandmarkSet& set, const std::string& path) {
  std::ostringstream out;
  out.precision(17);
  out << "name,vertex,x,y,z\n";
  for (const Landmark& l : set.landmarks) {
    if (l.name.find_first_of(",\"\n\r") != std::string::npos)
      throw IoError(path, "landmark '" + l.name + "' has a comma, quote or line break in its name, which CSV here cannot hold");
    out << l.name << ',';
    if (l.vertex >= 0) out << l.vertex;
    out << ',' << l.position.x() << ',' << l.position.y() << ',' << l.position.z() << '\n';
  }
  return out.str();
}
}  // namespace

LandmarkFormat landmarkFormatOf(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const std::string ext = dot == std::string::npos ? std::string() : lower(path.substr(dot));
  if (ext == ".pp") return LandmarkFormat::MeshLabPp;
  if (ext == ".csv") return LandmarkFormat::Csv;
  return LandmarkFormat::Mien;
}

LandmarkSet loadLandmarks(const std::string& path) {
  return parseLandmarks(readFile(path, std::size_t{64} << 20), path, landmarkFormatOf(path));
}

LandmarkSet parseLandmarks(const std::string& text, const std::string& path, LandmarkFormat format) {
  switch (format) {
    case LandmarkFormat::MeshLabPp:
      return parsePp(text, path);
    case LandmarkFormat::Csv:
      return parseCsv(text, path);
    case LandmarkFormat::Mien:
    case LandmarkFormat::IctIndices:
      break;
  }
  return parseMienJson(text, path);
}

void saveLandmarks(const std::string& path, const LandmarkSet& set) { saveLandmarks(path, set, landmarkFormatOf(path)); }

void saveLandmarks(const std::string& path, const LandmarkSet& set, LandmarkFormat format) {
  for (const Landmark& l : set.landmarks)
    if (!l.position.allFinite()) throw IoError(path, "landmark '" + l.name + "' has a position that is not finite");
  std::string text;
  switch (format) {
    case LandmarkFormat::Mien:
      text = mienJson(set);
      break;
    case LandmarkFormat::IctIndices:
      text = ictJson(set, path);
      break;
    case LandmarkFormat::MeshLabPp:
      text = ppXml(set);
      break;
    case LandmarkFormat::Csv:
      text = csvText(set, path);
      break;
  }
  writeFileAtomic(path, text);
}

}  // namespace mien
