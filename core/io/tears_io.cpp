#include "core/io/tears_io.h"

#include "core/base/errors.h"
#include "core/base/limits.h"
#include "core/io/atomic_file.h"
#include "core/io/json_reader.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace mien {

namespace {
using nlohmann::json;

using json_fields::Reader;

TearSpec readTear(const Reader& r, const json& o, size_t index, int vertexCount) {
  const std::string where = "tear " + std::to_string(index + 1);
  if (!o.is_object()) r.bad(where + " must be an object");
  TearSpec t;
  if (!o.contains("kind") || !o["kind"].is_string()) r.bad(where + ": needs a \"kind\", \"drip\" or \"shed\"");
  const std::string kind = o["kind"].get<std::string>();
  if (kind == "drip")
    t.kind = TearKind::Drip;
  else if (kind == "shed")
    t.kind = TearKind::Shed;
  else
    r.bad(where + ": unknown kind '" + kind + "' (drip or shed)");
  if (o.contains("name")) {
    if (!o["name"].is_string()) r.bad(where + ": \"name\" must be text");
    t.name = o["name"].get<std::string>();
  }
  if (o.contains("side")) {
    if (!o["side"].is_string() || o["side"].get<std::string>().empty()) r.bad(where + ": \"side\" must be text such as \"L\"");
    t.side = o["side"].get<std::string>();
  }
  if (!o.contains("start")) r.bad(where + ": needs a \"start\" vertex");
  t.start = r.integer(o, "start", -1, where);
  if (t.start < 0 || t.start >= vertexCount)
    r.bad(where + ": the start vertex " + std::to_string(t.start) + " is outside the mesh (" + std::to_string(vertexCount) +
          " vertices)");
  if (o.contains("painted")) {
    if (!o["painted"].is_array()) r.bad(where + ": \"painted\" must be an array of vertex indices");
    for (const json& v : o["painted"]) {
      if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() >= vertexCount)
        r.bad(where + ": a painted vertex is not a vertex of the mesh");
      t.painted.push_back(v.get<int>());
    }
  }
  if (o.contains("drop")) {
    const json& d = o["drop"];
    if (!d.is_object()) r.bad(where + ": \"drop\" must be an object");
    const std::string w = where + " drop";
    t.dripShape.alpha = r.number(d, "alpha", t.dripShape.alpha, w);
    t.dripShape.beta = r.number(d, "beta", t.dripShape.beta, w);
    t.dripShape.lambda = r.number(d, "lambda", t.dripShape.lambda, w);
    t.dropScale = r.number(d, "scale", t.dropScale, w);
    t.dropT0 = r.number(d, "t0", t.dropT0, w);
    t.dropRate = r.number(d, "rate", t.dropRate, w);
  }
  if (o.contains("shed")) {
    const json& s = o["shed"];
    if (!s.is_object()) r.bad(where + ": \"shed\" must be an object");
    const std::string w = where + " shed";
    ShedOptions& h = t.shedShape;
    h.length = r.number(s, "length", h.length, w);
    h.width = r.number(s, "width", h.width, w);
    h.taper = r.number(s, "taper", h.taper, w);
    h.thickness = r.number(s, "thickness", h.thickness, w);
    h.levels = r.integer(s, "levels", h.levels, w);
    h.clearance = r.number(s, "clearance", h.clearance, w);
    h.headLength = r.number(s, "head_length", h.headLength, w);
    h.headBulge = r.number(s, "head_bulge", h.headBulge, w);
    h.roughPercent = r.number(s, "rough_percent", h.roughPercent, w);
    h.roughHeight = r.number(s, "rough_height", h.roughHeight, w);
    h.mlsDegree = r.integer(s, "mls_degree", h.mlsDegree, w);
    h.mlsEpsilon = r.number(s, "mls_epsilon", h.mlsEpsilon, w);
    h.mlsNeighbours = r.integer(s, "mls_neighbours", h.mlsNeighbours, w);
    h.s = r.number(s, "s", h.s, w);
    h.c = r.number(s, "c", h.c, w);
    if (s.contains("seed")) {
      if (!s["seed"].is_number_unsigned()) r.bad(w + ": \"seed\" must be a whole number 0 or more");
      h.seed = s["seed"].get<std::uint64_t>();
    }
    if (s.contains("up")) {
      h.up = r.vec3(s["up"], w + ": \"up\"");
      if (h.up.norm() == 0.0) r.bad(w + ": \"up\" must be a non-zero direction");
    }
  }
  return t;
}
}  // namespace

std::vector<TearSpec> parseTearSpecs(const std::string& text, const std::string& source, const MeshPart& skin) {
  return parseTearSpecs(text, source, skin.vertexCount());
}

std::vector<TearSpec> parseTearSpecs(const std::string& text, const std::string& source, int vertexCount) {
  const Reader r{source};
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    r.bad(std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("tears") || !j["tears"].is_array()) r.bad("expected an object with a \"tears\" array");
  std::vector<TearSpec> out;
  if (j["tears"].size() > static_cast<size_t>(limits::kTears))
    r.bad(std::to_string(j["tears"].size()) + " tears are more than the limit of " + std::to_string(limits::kTears));
  for (size_t i = 0; i < j["tears"].size(); ++i) out.push_back(readTear(r, j["tears"][i], i, vertexCount));
  return out;
}

std::vector<TearSpec> loadTearSpecs(const std::string& path, const MeshPart& skin) {
  return parseTearSpecs(readFile(path, std::size_t{64} << 20), path, skin);
}

std::string tearSpecsJson(const std::vector<TearSpec>& tears) {
  json out = json::object();
  out["tears"] = json::array();
  for (const TearSpec& t : tears) {
    const ShedOptions& h = t.shedShape;
    json o = {{"name", t.name},
              {"kind", t.kind == TearKind::Drip ? "drip" : "shed"},
              {"side", t.side},
              {"start", t.start},
              {"drop",
               {{"alpha", t.dripShape.alpha},
                {"beta", t.dripShape.beta},
                {"lambda", t.dripShape.lambda},
                {"scale", t.dropScale},
                {"t0", t.dropT0},
                {"rate", t.dropRate}}},
              {"shed",
               {{"length", h.length},
                {"width", h.width},
                {"taper", h.taper},
                {"thickness", h.thickness},
                {"levels", h.levels},
                {"clearance", h.clearance},
                {"head_length", h.headLength},
                {"head_bulge", h.headBulge},
                {"rough_percent", h.roughPercent},
                {"rough_height", h.roughHeight},
                {"mls_degree", h.mlsDegree},
                {"mls_epsilon", h.mlsEpsilon},
                {"mls_neighbours", h.mlsNeighbours},
                {"s", h.s},
                {"c", h.c},
                {"seed", h.seed},
                {"up", {h.up.x(), h.up.y(), h.up.z()}}}}};
    if (!t.painted.empty()) o["painted"] = t.painted;
    out["tears"].push_back(std::move(o));
  }
  return out.dump(2);
}

}  // namespace mien
