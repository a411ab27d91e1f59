#include "core/io/detail_io.h"

#include "core/base/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/json_reader.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace mien {

namespace {
using nlohmann::json;

using json_fields::Reader;

DetailPattern readPattern(const Reader& r, const json& o, const std::string& where) {
  if (!o.is_object()) r.bad(where + ": a pattern must be an object");
  DetailPattern p;
  if (!o.contains("pattern") || !o["pattern"].is_string()) r.bad(where + ": a pattern needs a \"pattern\" name");
  try {
    p.kind = patternKind(o["pattern"].get<std::string>());
  } catch (const InvalidInput& e) {
    r.bad(where + ": " + e.what());
  }
  p.params = defaultParams(p.kind);
  p.params.alpha = r.number(o, "alpha", p.params.alpha, where);
  p.params.beta = r.number(o, "beta", p.params.beta, where);
  p.params.gamma = r.number(o, "gamma", p.params.gamma, where);
  p.params.extent = r.number(o, "extent", p.params.extent, where);
  if (o.contains("params")) {
    if (!o["params"].is_object()) r.bad(where + ": \"params\" must be an object of numbers");
    for (const auto& [name, value] : o["params"].items()) {
      if (!value.is_number()) r.bad(where + ": parameter '" + name + "' must be a number");
      p.params.named[name] = value.get<double>();
    }
  }
  if (p.kind == PatternKind::Formula) {
    if (!o.contains("formula") || !o["formula"].is_string()) r.bad(where + ": a formula pattern needs a \"formula\" string");
    p.formula = o["formula"].get<std::string>();
  }
  p.amplitude = r.number(o, "amplitude", p.amplitude, where);
  p.t0 = r.number(o, "t0", p.t0, where);
  p.t1 = r.number(o, "t1", p.t1, where);
  if (o.contains("enabled")) {
    if (!o["enabled"].is_boolean()) r.bad(where + ": \"enabled\" must be true or false");
    p.enabled = o["enabled"].get<bool>();
  }
  if (o.contains("motion")) {
    const std::string m = o["motion"].is_string() ? o["motion"].get<std::string>() : "";
    if (m == "none")
      p.motion.kind = MotionKind::None;
    else if (m == "linear")
      p.motion.kind = MotionKind::Linear;
    else if (m == "radial")
      p.motion.kind = MotionKind::Radial;
    else
      r.bad(where + ": \"motion\" must be none, linear or radial");
  }
  p.motion.direction = r.number(o, "direction", p.motion.direction, where);
  p.motion.spread = r.number(o, "spread", p.motion.spread, where);
  if (o.contains("origin")) std::tie(p.motion.originX, p.motion.originY) = r.pair(o["origin"], where + ": \"origin\"");
  // Compile now, so a bad formula names this file.
  try {
    (void)PatternFunction(p.kind, p.params, p.formula);
  } catch (const InvalidInput& e) {
    r.bad(where + ": " + e.what());
  }
  return p;
}

// `mesh` may be null for regions by their vertices alone, checked against `vertexCount`.
DetailRegion readRegion(const Reader& r, const json& o, size_t index, const MeshPart* mesh, int vertexCount,
                        const std::vector<Landmark>& landmarks) {
  if (!o.is_object()) r.bad("region " + std::to_string(index) + " must be an object");
  DetailRegion d;
  d.region.name = o.contains("name") && o["name"].is_string() ? o["name"].get<std::string>() : "region_" + std::to_string(index);
  const std::string where = "region '" + d.region.name + "'";
  try {
    if (o.contains("vertices")) {
      if (!o["vertices"].is_array()) r.bad(where + ": \"vertices\" must be an array");
      for (const auto& v : o["vertices"]) {
        if (!v.is_number_integer()) r.bad(where + ": vertices must be integers");
        d.region.vertices.push_back(v.get<int>());
      }
      d.region = checkedRegion(vertexCount, d.region);
    } else if (o.contains("radius") && !mesh) {
      r.bad(where + ": a ball needs its mesh; kept regions are given by their vertices");
    } else if (o.contains("radius")) {
      const double radius = r.number(o, "radius", 0.0, where);
      Vec3 centre;
      if (o.contains("centre")) {
        centre = r.vec3(o["centre"], where + ": \"centre\"");
      } else if (o.contains("landmark") && o["landmark"].is_string()) {
        const std::string name = o["landmark"].get<std::string>();
        const Landmark* l = nullptr;
        for (const Landmark& k : landmarks)
          if (k.name == name) l = &k;
        if (!l)
          r.bad(where + ": no landmark '" + name + "'" +
                (landmarks.empty() ? std::string(" (give the landmarks file)")
                                   : " among the " + std::to_string(landmarks.size()) + " landmarks given"));
        centre =
            l->vertex >= 0 && l->vertex < mesh->vertexCount() ? Vec3(mesh->positions.row(l->vertex).transpose()) : l->position;
        if (o.contains("offset")) centre += r.vec3(o["offset"], where + ": \"offset\"");
      } else {
        r.bad(where + ": a ball needs \"centre\" or \"landmark\"");
      }
      d.region = regionAround(*mesh, centre, radius, d.region.name);
    } else {
      r.bad(where + ": needs \"vertices\", or \"radius\" with \"centre\" or \"landmark\"");
    }
  } catch (const InvalidInput& e) {
    r.bad(e.what());
  }
  d.options.dampingWidth = r.number(o, "damping", d.options.dampingWidth, where);
  d.options.validPercent = r.number(o, "valid_percent", d.options.validPercent, where);
  d.options.repeats = static_cast<int>(r.number(o, "repeats", d.options.repeats, where));
  d.options.period = r.number(o, "period", d.options.period, where);
  d.options.seed = static_cast<std::uint64_t>(r.number(o, "seed", static_cast<double>(d.options.seed), where));
  if (o.contains("layer")) {
    const json& l = o["layer"];
    if (!l.is_object()) r.bad(where + ": \"layer\" must be an object");
    d.layer.rotation = r.number(l, "rotation", 0.0, where);
    if (l.contains("offset")) std::tie(d.layer.offsetX, d.layer.offsetY) = r.pair(l["offset"], where + ": layer \"offset\"");
    if (l.contains("size")) std::tie(d.layer.sizeX, d.layer.sizeY) = r.pair(l["size"], where + ": layer \"size\"");
    d.layer.scale = r.number(l, "scale", 1.0, where);
    if (!(d.layer.scale > 0.0)) r.bad(where + ": layer \"scale\" must be greater than 0");
    if (l.contains("up")) d.layer.up = r.vec3(l["up"], where + ": layer \"up\"");
    if (l.contains("centre")) {
      d.layer.centre = r.vec3(l["centre"], where + ": layer \"centre\"");
      d.layer.autoCentre = false;
    }
  }
  if (o.contains("patterns")) {
    if (!o["patterns"].is_array()) r.bad(where + ": \"patterns\" must be an array");
    for (size_t k = 0; k < o["patterns"].size(); ++k)
      d.patterns.push_back(readPattern(r, o["patterns"][k], where + " pattern " + std::to_string(k)));
  }
  return d;
}
}  // namespace

namespace {
std::vector<DetailRegion> parseRegions(const std::string& text, const std::string& source, const MeshPart* mesh, int vertexCount,
                                       const std::vector<Landmark>& landmarks) {
  const Reader r{source};
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    r.bad(std::string("not valid JSON (") + e.what() + ")");
  }
  std::vector<DetailRegion> out;
  if (j.is_object() && j.contains("regions")) {
    if (!j["regions"].is_array() || j["regions"].empty()) r.bad("\"regions\" must be a non-empty array");
    for (size_t i = 0; i < j["regions"].size(); ++i)
      out.push_back(readRegion(r, j["regions"][i], i, mesh, vertexCount, landmarks));
  } else if (j.is_object()) {
    out.push_back(readRegion(r, j, 0, mesh, vertexCount, landmarks));
  } else {
    r.bad("expected an object with a \"regions\" array, or one region");
  }
  return out;
}
}  // namespace

std::vector<DetailRegion> parseDetailRegions(const std::string& text, const std::string& source, const MeshPart& mesh,
                                             const std::vector<Landmark>& landmarks) {
  return parseRegions(text, source, &mesh, mesh.vertexCount(), landmarks);
}

std::vector<DetailRegion> parseDetailRegions(const std::string& text, const std::string& source, int vertexCount) {
  return parseRegions(text, source, nullptr, vertexCount, {});
}

std::vector<DetailRegion> loadDetailRegions(const std::string& path, const MeshPart& mesh,
                                            const std::vector<Landmark>& landmarks) {
  return parseDetailRegions(readFile(path, std::size_t{256} << 20), path, mesh, landmarks);
}

std::string detailRegionsJson(const std::vector<DetailRegion>& regions) {
  json out = json::object();
  out["regions"] = json::array();
  for (const DetailRegion& d : regions) {
    json o;
    o["name"] = d.region.name;
    o["vertices"] = d.region.vertices;
    o["damping"] = d.options.dampingWidth;
    o["valid_percent"] = d.options.validPercent;
    o["repeats"] = d.options.repeats;
    o["period"] = d.options.period;
    o["seed"] = d.options.seed;
    json layer = {{"rotation", d.layer.rotation},
                  {"offset", {d.layer.offsetX, d.layer.offsetY}},
                  {"size", {d.layer.sizeX, d.layer.sizeY}},
                  {"scale", d.layer.scale},
                  {"up", {d.layer.up.x(), d.layer.up.y(), d.layer.up.z()}}};
    if (!d.layer.autoCentre) layer["centre"] = {d.layer.centre.x(), d.layer.centre.y(), d.layer.centre.z()};
    o["layer"] = layer;
    o["patterns"] = json::array();
    for (const DetailPattern& p : d.patterns) {
      json q = {{"pattern", patternName(p.kind)},
                {"alpha", p.params.alpha},
                {"beta", p.params.beta},
                {"gamma", p.params.gamma},
                {"extent", p.params.extent},
                {"amplitude", p.amplitude},
                {"t0", p.t0},
                {"t1", p.t1},
                {"enabled", p.enabled},
                {"motion", p.motion.kind == MotionKind::Linear   ? "linear"
                           : p.motion.kind == MotionKind::Radial ? "radial"
                                                                 : "none"},
                {"direction", p.motion.direction},
                {"origin", {p.motion.originX, p.motion.originY}},
                {"spread", p.motion.spread}};
      if (!p.params.named.empty()) q["params"] = p.params.named;
      if (p.kind == PatternKind::Formula) q["formula"] = p.formula;
      o["patterns"].push_back(q);
    }
    out["regions"].push_back(o);
  }
  return out.dump(2) + "\n";
}

void saveDetailRegions(const std::string& path, const std::vector<DetailRegion>& regions) {
  writeFileAtomic(path, detailRegionsJson(regions));
}

}  // namespace mien
