#include "tests/app/corpus.h"

#include "core/io/atomic_file.h"
#include "core/io/fbx_nodes.h"
#include "core/io/scene_io.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

namespace mien::test {

namespace {
using json = nlohmann::json;
using Rng = std::mt19937_64;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kFInf = std::numeric_limits<float>::infinity();

size_t pick(Rng& rng, size_t n, const char* what = "a field") {
  if (n == 0) throw std::logic_error(std::string("corpus: nothing to pick from (a base file lacks ") + what + ")");
  return std::uniform_int_distribution<size_t>(0, n - 1)(rng);
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}
std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}
std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}
std::string joinTokens(const std::vector<std::string>& t) {
  std::string out;
  for (size_t k = 0; k < t.size(); ++k) out += (k ? " " : "") + t[k];
  return out;
}

// Replaces token `first` + (0..count-1, picked) of a line picked among those `takes` accepts.
std::string mutateText(const std::string& text, const std::function<bool(size_t, const std::string&)>& takes, size_t first,
                       size_t count, const char* number, Rng& rng) {
  std::vector<std::string> lines = splitLines(text);
  std::vector<size_t> candidates;
  for (size_t i = 0; i < lines.size(); ++i)
    if (takes(i, lines[i]) && tokens(lines[i]).size() >= first + count) candidates.push_back(i);
  const size_t line = candidates[pick(rng, candidates.size(), "a line of the kind")];
  std::vector<std::string> t = tokens(lines[line]);
  t[first + pick(rng, count)] = number;
  lines[line] = joinTokens(t);
  return joinLines(lines);
}

// Every number leaf of a JSON document, as pointers.
void numberLeaves(const json& j, const json::json_pointer& at, std::vector<json::json_pointer>& out) {
  if (j.is_number()) out.push_back(at);
  if (j.is_object())
    for (const auto& [k, v] : j.items()) numberLeaves(v, at / k, out);
  if (j.is_array())
    for (size_t i = 0; i < j.size(); ++i) numberLeaves(j[i], at / i, out);
}

// The JSON text with one number leaf (picked among those `keep` accepts) written as `number`.
std::string mutateJson(const std::string& text, const char* number, Rng& rng,
                       const std::function<bool(const std::string&)>& keep = nullptr) {
  json j = json::parse(text);
  std::vector<json::json_pointer> leaves, kept;
  numberLeaves(j, json::json_pointer(), leaves);
  for (const auto& p : leaves)
    if (!keep || keep(p.to_string())) kept.push_back(p);
  j[kept[pick(rng, kept.size(), "a JSON number")]] = "@@NUMBER@@";
  std::string out = j.dump(1);
  out.replace(out.find("\"@@NUMBER@@\""), 12, number);
  return out;
}

struct Glb {
  std::string json, bin;
};
std::uint32_t u32(const std::string& s, size_t at) {
  std::uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}
Glb splitGlb(const std::string& bytes) {
  Glb g;
  const std::uint32_t jsonLength = u32(bytes, 12);
  g.json = bytes.substr(20, jsonLength);
  const size_t binAt = 20 + jsonLength;
  if (binAt + 8 <= bytes.size()) g.bin = bytes.substr(binAt + 8, u32(bytes, binAt));
  return g;
}
std::string packGlb(Glb g) {
  while (g.json.size() % 4) g.json += ' ';
  while (g.bin.size() % 4) g.bin += '\0';
  std::string out;
  const auto put = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  out += "glTF";
  put(2);
  put(static_cast<std::uint32_t>(12 + 8 + g.json.size() + (g.bin.empty() ? 0 : 8 + g.bin.size())));
  put(static_cast<std::uint32_t>(g.json.size()));
  out += "JSON";
  out += g.json;
  if (!g.bin.empty()) {
    put(static_cast<std::uint32_t>(g.bin.size()));
    out.append("BIN\0", 4);
    out += g.bin;
  }
  return out;
}

// One float of a float accessor of the GLB's buffer, picked, set to `value`; says which in `what`.
std::string mutateGlbFloat(const std::string& bytes, float value, Rng& rng, std::string& what) {
  Glb g = splitGlb(bytes);
  const json j = json::parse(g.json);
  std::vector<size_t> floats;
  for (size_t a = 0; a < j["accessors"].size(); ++a)
    if (j["accessors"][a].value("componentType", 0) == 5126 && j["accessors"][a].contains("bufferView")) floats.push_back(a);
  const size_t a = floats[pick(rng, floats.size(), "a float accessor")];
  const json& acc = j["accessors"][a];
  const json& view = j["bufferViews"][acc["bufferView"].get<size_t>()];
  const std::string type = acc["type"];
  const size_t comps = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
  const size_t stride = view.value("byteStride", comps * 4);
  const size_t element = pick(rng, acc["count"].get<size_t>()), comp = pick(rng, comps);
  const size_t at = view.value("byteOffset", size_t{0}) + acc.value("byteOffset", size_t{0}) + element * stride + comp * 4;
  std::memcpy(g.bin.data() + at, &value, 4);
  what = "accessor " + std::to_string(a) + " (" + type + "), element " + std::to_string(element);
  return packGlb(g);
}

using detail::fbx::Node;

void allNodes(std::list<Node>& nodes, std::vector<Node*>& out) {
  for (Node& n : nodes) {
    out.push_back(&n);
    allNodes(n.children, out);
  }
}

// A number field of an FBX file: a numeric array (the first property of a record named `record`)
// or the values of a Properties70 entry named `property`.
std::string mutateFbx(const std::string& bytes, const NumberClass& c, Rng& rng, std::string& what) {
  int version = 0;
  std::list<Node> top = detail::fbx::parseBinary("corpus.fbx", bytes, version);
  std::vector<Node*> nodes;
  allNodes(top, nodes);
  struct Field {
    Node* node;
    size_t prop;  // SIZE_MAX: the array in props[0]
  };
  static const std::vector<std::string> arrays = {"Vertices",  "Normals",       "UV",    "Weights", "TransformLink",
                                                  "Transform", "KeyValueFloat", "Matrix"};
  static const std::vector<std::string> properties = {"Lcl Translation", "Lcl Rotation", "Lcl Scaling",
                                                      "DiffuseColor",    "Opacity",      "ShininessExponent"};
  std::vector<Field> fields;
  for (Node* n : nodes) {
    if (std::find(arrays.begin(), arrays.end(), n->name) != arrays.end() && !n->props.empty() &&
        std::holds_alternative<Node::Array>(n->props[0]))
      fields.push_back({n, SIZE_MAX});
    if (n->name == "P" && std::find(properties.begin(), properties.end(), n->text(0)) != properties.end())
      for (size_t k = 4; k < n->props.size(); ++k) fields.push_back({n, k});
  }
  const Field f = fields[pick(rng, fields.size(), "an FBX number field")];
  if (f.prop == SIZE_MAX) {
    std::visit(
        [&](auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          if (v.empty()) return;
          const size_t k = pick(rng, v.size());
          if constexpr (std::is_same_v<T, float>)
            v[k] = c.single;
          else if constexpr (std::is_same_v<T, double>)
            v[k] = c.value;
          what = f.node->name + " [" + std::to_string(k) + "]";
        },
        std::get<Node::Array>(f.node->props[0]));
  } else {
    f.node->props[f.prop] = c.value;
    what = "property '" + f.node->text(0) + "' value " + std::to_string(f.prop - 4);
  }
  return detail::fbx::encodeBinary(top);
}

// The float at `offset` within each of `count` records of `stride` bytes from `begin`: one picked.
std::string mutateRecords(std::string bytes, size_t begin, size_t count, size_t stride, size_t floatsPerRecord, size_t skip,
                          float value, Rng& rng) {
  const size_t r = pick(rng, count), f = pick(rng, floatsPerRecord);
  std::memcpy(bytes.data() + begin + r * stride + skip + 4 * f, &value, 4);
  return bytes;
}

// The OBJ with normals: one vn line per vertex, every face corner naming its vertex's.
std::string withNormals(const std::string& obj) {
  std::vector<std::string> lines = splitLines(obj), out;
  for (const std::string& l : lines)
    if (l.rfind("v ", 0) == 0) out.push_back("vn 0 1 0");
  for (std::string l : lines) {
    if (l.rfind("f ", 0) == 0) {
      std::vector<std::string> t = tokens(l);
      for (size_t k = 1; k < t.size(); ++k) {
        const std::string v = t[k].substr(0, t[k].find('/'));
        const size_t slash = t[k].find('/');
        t[k] =
            v + "/" + (slash == std::string::npos ? "" : t[k].substr(slash + 1, t[k].find('/', slash + 1) - slash - 1)) + "/" + v;
      }
      l = joinTokens(t);
    }
    out.push_back(l);
  }
  return joinLines(out);
}

std::string off(const Scene& s) {
  const MeshPart& m = s.meshes.at(0);
  std::ostringstream o;
  o.precision(9);
  o << "OFF\n" << m.vertexCount() << " " << m.faces.size() << " 0\n";
  for (int v = 0; v < m.vertexCount(); ++v)
    o << m.positions(v, 0) << " " << m.positions(v, 1) << " " << m.positions(v, 2) << "\n";
  for (int f = 0; f < m.faces.size(); ++f) {
    const auto face = m.faces.face(f);
    o << face.size();
    for (int v : face) o << " " << v;
    o << "\n";
  }
  return o.str();
}
}  // namespace

const std::vector<NumberClass>& numberClasses() {
  static const std::vector<NumberClass> classes = {
      {"inf", "inf", kInf, kFInf},
      {"-inf", "-inf", -kInf, -kFInf},
      {"nan", "nan", std::nan(""), std::nanf("")},
      {"1e400", "1e400", kInf, kFInf},
      {"-1e400", "-1e400", -kInf, -kFInf},
      {"1e39", "1e39", 1e39, std::numeric_limits<float>::max()},
      {"-1e39", "-1e39", -1e39, -std::numeric_limits<float>::max()},
      {"denormal", "4.9e-324", 4.9e-324, 1e-45f},
      {"-0", "-0", -0.0, -0.0f},
  };
  return classes;
}

std::vector<CorpusFile> writeCorpus(const std::string& dir, const CorpusBase& base, std::uint64_t seed) {
  std::filesystem::create_directories(dir);
  Rng rng(seed);
  std::vector<CorpusFile> out;
  const auto add = [&](const std::string& name, const std::string& bytes, InputKind kind, const std::string& what) {
    const std::string path = dir + "/" + name;
    writeFileAtomic(path, bytes);
    out.push_back({path, kind, what});
  };
  const Scene head = importScene(base.scene).scene;
  exportScene(head, dir + "/base.obj");
  exportScene(head, dir + "/base.fbx");
  exportScene(head, dir + "/base.stl");
  exportScene(head, dir + "/base.ply");
  const std::string obj = withNormals(readFile(dir + "/base.obj")), fbx = readFile(dir + "/base.fbx"), glb = readFile(base.scene);
  const std::string stl = readFile(dir + "/base.stl"), ply = readFile(dir + "/base.ply"), offText = off(head);
  const std::string landmarks = readFile(base.landmarks), regions = readFile(base.regions), tears = readFile(base.tears);
  const std::string take = readFile(base.take), job = readFile(base.job);
  for (const std::filesystem::path p : {"base.obj", "base.fbx", "base.stl", "base.ply"}) std::filesystem::remove(dir / p);

  int n = 0;
  const auto name = [&](const std::string& stem, const char* ext) { return stem + "_" + std::to_string(n++) + "." + ext; };
  const auto prefix = [](const char* p) { return [p](size_t, const std::string& l) { return l.rfind(p, 0) == 0; }; };
  std::vector<float> singles;  // binary float fields: each distinct value once
  std::vector<const NumberClass*> binary;
  for (const NumberClass& c : numberClasses()) {
    bool seen = false;
    for (float s : singles) seen |= std::memcmp(&s, &c.single, 4) == 0;
    if (!seen) {
      singles.push_back(c.single);
      binary.push_back(&c);
    }
  }
  for (const NumberClass& c : numberClasses()) {
    const std::string cls = std::string(" = ") + c.name;
    add(name("obj_v", "obj"), mutateText(obj, prefix("v "), 1, 3, c.text, rng), InputKind::Scene, "obj v" + cls);
    add(name("obj_vt", "obj"), mutateText(obj, prefix("vt "), 1, 2, c.text, rng), InputKind::Scene, "obj vt" + cls);
    add(name("obj_vn", "obj"), mutateText(obj, prefix("vn "), 1, 3, c.text, rng), InputKind::Scene, "obj vn" + cls);
    const size_t nv = static_cast<size_t>(head.meshes[0].vertexCount());
    add(name("off", "off"),
        mutateText(
            offText, [nv](size_t i, const std::string&) { return i >= 2 && i < 2 + nv; }, 0, 3, c.text, rng),
        InputKind::Scene, "off vertex" + cls);
    add(name("glb_json", "glb"), packGlb({mutateJson(splitGlb(glb).json, c.text, rng), splitGlb(glb).bin}), InputKind::Scene,
        "glb JSON number" + cls);
    add(name("glb_node", "glb"),
        packGlb({mutateJson(splitGlb(glb).json, c.text, rng,
                            [](const std::string& p) { return p.rfind("/nodes/", 0) == 0 || p.rfind("/materials/", 0) == 0; }),
                 splitGlb(glb).bin}),
        InputKind::Scene, "glb node or material number" + cls);
    for (int k = 0; k < 2; ++k) {
      std::string what;
      const std::string bytes = mutateFbx(fbx, c, rng, what);
      add(name("fbx", "fbx"), bytes, InputKind::Scene, "fbx " + what + cls);
    }
    add(name("landmarks", "json"), mutateJson(landmarks, c.text, rng), InputKind::Landmarks, "landmarks number" + cls);
    add(name("regions", "json"), mutateJson(regions, c.text, rng), InputKind::Regions, "regions number" + cls);
    add(name("tears", "json"), mutateJson(tears, c.text, rng), InputKind::Tears, "tears number" + cls);
    add(name("job", "json"), mutateJson(job, c.text, rng), InputKind::Job, "batch job number" + cls);
    for (const bool time : {true, false}) {  // a key time (the first column) or a weight
      std::vector<std::string> rows = splitLines(take);
      const size_t r = 1 + pick(rng, rows.size() - 1, "a take row");
      std::vector<std::string> cells;
      std::stringstream row(rows[r]);
      for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
      cells[time ? 0 : 1 + pick(rng, cells.size() - 1, "a weight")] = c.text;
      rows[r].clear();
      for (size_t k = 0; k < cells.size(); ++k) rows[r] += (k ? "," : "") + cells[k];
      add(name("take", "csv"), joinLines(rows), InputKind::Take, std::string(time ? "take time" : "take weight") + cls);
    }
  }
  // Valid files in unusual forms.
  const auto valid = [&](const std::string& file, const std::string& bytes, const std::string& what) {
    add(file, bytes, InputKind::Scene, what);
    out.back().valid = true;
  };
  {
    std::string crlf = "\xEF\xBB\xBF";
    for (const std::string& l : splitLines(obj)) crlf += l + "\r\n";
    valid("valid_bom_crlf.obj", crlf, "obj with a byte-order mark and CRLF line ends");
    std::vector<std::string> lines = splitLines(obj);
    for (std::string& l : lines)
      if (l.rfind("v ", 0) == 0 || l.rfind("f ", 0) == 0) l.insert(l.find(' ', 2), " \\\n ");
    valid("valid_continued.obj", joinLines(lines), "obj with every v and f line continued");
    std::string offComments = "# a comment\n" + offText;
    offComments.insert(offComments.find('\n', offComments.find("OFF")) + 1, "\n# counts next\n");
    valid("valid_comments.off", offComments, "off with comments and blank lines");
    Glb g = splitGlb(glb);
    json j = json::parse(g.json);
    j["buffers"][0]["uri"] = "valid_separate.bin";
    writeFileAtomic(dir + "/valid_separate.bin", g.bin);
    valid("valid_separate.gltf", j.dump(1), "gltf with its buffer in a .bin beside it");
  }
  // Each way a small file multiplies what Mien would hold, pushed past its limit.
  const auto past = [&](const std::string& file, const std::string& bytes, InputKind kind, const std::string& what) {
    add(file, bytes, kind, what);
    out.back().pastLimit = true;
  };
  {
    Glb g = splitGlb(glb);
    json j = json::parse(g.json);
    const long long nv = j["accessors"][j["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<size_t>()]["count"];
    json instanced = j;
    for (long long k = 0; k <= 20'000'000 / nv; ++k) {  // a node per instance, each in the scene
      instanced["scenes"][0]["nodes"].push_back(instanced["nodes"].size());
      instanced["nodes"].push_back({{"mesh", 0}});
    }
    past("limit_instances.glb", packGlb({instanced.dump(), g.bin}), InputKind::Scene, "glb mesh instances past 20 M vertices");
    json shapes = j;
    json& prim = shapes["meshes"][0]["primitives"][0];
    const json one = {{"POSITION", prim["attributes"]["POSITION"]}};
    prim["targets"] = json::array();
    for (long long k = 0; k <= 250'000'000 / nv; ++k) prim["targets"].push_back(one);
    shapes["meshes"][0].erase("weights");
    past("limit_shapes.glb", packGlb({shapes.dump(), g.bin}), InputKind::Scene, "glb shapes on one accessor past 250 M offsets");
  }
  {
    int version = 0;
    std::list<Node> top = detail::fbx::parseBinary("corpus.fbx", fbx, version);
    Node *objects = nullptr, *connections = nullptr, *geometry = nullptr;
    for (Node& n : top) {
      if (n.name == "Objects") objects = &n;
      if (n.name == "Connections") connections = &n;
    }
    for (Node& o : objects->children)
      if (o.name == "Geometry" && o.text(2) == "Mesh" && !geometry) geometry = &o;
    const auto nv = static_cast<long long>(head.meshes[0].vertexCount());
    const std::int64_t id = geometry->id(0);
    for (long long k = 0; k <= 20'000'000 / nv; ++k) {
      objects->add("Model", std::int64_t{7'000'000'000} + k, std::string("copy\x00\x01Model", 12), std::string("Mesh"));
      connections->add("C", std::string("OO"), id, std::int64_t{7'000'000'000} + k);
    }
    past("limit_models.fbx", detail::fbx::encodeBinary(top), InputKind::Scene, "fbx models of one geometry past 20 M vertices");
  }
  {
    json t = json::parse(tears);
    const json first = t["tears"][0];
    t["tears"] = json::array();
    for (int k = 0; k <= 1000; ++k) {
      json one = first;
      one["name"] = "tear" + std::to_string(k);
      t["tears"].push_back(one);
    }
    past("limit_tears.json", t.dump(), InputKind::Tears, "1001 tears");
    std::vector<std::string> rows = splitLines(take);
    past("limit_keys.csv", joinLines({rows[0], rows[1], "400000" + rows[1].substr(rows[1].find(','))}), InputKind::Take,
         "a take resampled past 10 M keys");
    std::string wide = "time_s";
    for (int k = 0; k <= 4096; ++k) wide += ",channel" + std::to_string(k);
    wide += "\n0";
    for (int k = 0; k <= 4096; ++k) wide += ",0";
    past("limit_channels.csv", wide + "\n", InputKind::Take, "a take of 4097 channels");
  }
  for (const NumberClass* c : binary) {
    const std::string cls = std::string(" = ") + c->name + " (float)";
    std::string what;
    const std::string bytes = mutateGlbFloat(glb, c->single, rng, what);
    add(name("glb_bin", "glb"), bytes, InputKind::Scene, "glb " + what + cls);
    const size_t triangles = u32(stl, 80);
    add(name("stl", "stl"), mutateRecords(stl, 84, triangles, 50, 12, 0, c->single, rng), InputKind::Scene, "stl float" + cls);
    const size_t header = ply.find("end_header\n") + 11;
    const size_t vertices = std::stoul(ply.substr(ply.find("element vertex ") + 15));
    const std::string vertexElement =
        ply.substr(ply.find("element vertex "), ply.find("element face") - ply.find("element vertex "));
    size_t properties = 0;
    for (size_t at = vertexElement.find("property float"); at != std::string::npos;
         at = vertexElement.find("property float", at + 1))
      ++properties;
    add(name("ply", "ply"), mutateRecords(ply, header, vertices, 4 * properties, properties, 0, c->single, rng), InputKind::Scene,
        "ply vertex float" + cls);
  }
  return out;
}

}  // namespace mien::test
