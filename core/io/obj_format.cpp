// Wavefront OBJ, read and written by Mien rather than Assimp: Assimp's reader splits vertices per
// face corner and renumbers them, while riggers' per-vertex data (landmark ids, ground-truth meshes,
// ICT-FaceKit's vertex ranges) refer to the file's `v` lines. Here vertex i is the i-th `v` line,
// polygons stay polygons, and `vt`/`vn` are kept per face corner.
#include "core/base/errors.h"
#include "core/io/formats.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <utility>

namespace mien::detail {

namespace {

struct Cursor {
  const char* p;
  const char* end;
  void skipSpace() {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
  }
  bool atEnd() {
    skipSpace();
    return p >= end;
  }
};

// A number as written; one too small for a normal double (a denormal, or below even that: 1e-400) is
// read as its nearest value, one too large as infinity (the caller refuses non-finite numbers).
bool parseDouble(Cursor& c, double& out) {
  c.skipSpace();
  if (c.p < c.end && *c.p == '+') ++c.p;  // from_chars refuses a leading '+'
  const auto r = std::from_chars(c.p, c.end, out);
  if (r.ec == std::errc::result_out_of_range) {
    const std::string text(c.p, r.ptr);
    out = std::strtod(text.c_str(), nullptr);  // the nearest double: 0, a denormal or +-HUGE_VAL
    c.p = r.ptr;
    return true;
  }
  if (r.ec != std::errc()) return false;
  c.p = r.ptr;
  return true;
}

// Where a line ends when its last character (before spaces and a CR) is a backslash, which continues
// it on the next line; null when it does not.
const char* continuation(const char* begin, const char* end) {
  while (end > begin && (end[-1] == '\r' || end[-1] == ' ' || end[-1] == '\t')) --end;
  return end > begin && end[-1] == '\\' ? end - 1 : nullptr;
}

bool parseInt(Cursor& c, long& out) {
  const auto r = std::from_chars(c.p, c.end, out);
  if (r.ec != std::errc()) return false;
  c.p = r.ptr;
  return true;
}

// Resolves a 1-based (or negative, relative) OBJ index against `count` elements seen so far.
bool resolve(long idx, long count, long& out) {
  if (idx > 0)
    out = idx - 1;
  else if (idx < 0)
    out = count + idx;
  else
    return false;
  return out >= 0 && out < count;
}

}  // namespace

namespace {

// What the lines of an OBJ file give, as they are read.
struct ObjData {
  MeshPart mesh;
  std::vector<double> pos, uv, nrm;
  std::vector<long> cornerUv, cornerNrm;
  bool anyUv = false, anyNrm = false;
  std::vector<int> face;
  int ignored = 0;
};

// One "f" line: each corner's vertex, and its texture coordinate and normal when given.
template <class Bad>
void readFace(Cursor& c, ObjData& d, const Bad& bad) {
  d.face.clear();
  while (!c.atEnd()) {
    long vi = 0, ti = 0, ni = 0, r = 0;
    if (!parseInt(c, vi)) bad("face corner is not an index");
    if (!resolve(vi, static_cast<long>(d.pos.size() / 3), r))
      bad("face refers to vertex " + std::to_string(vi) + " which does not exist");
    d.face.push_back(static_cast<int>(r));
    long tr = -1, nr = -1;
    if (c.p < c.end && *c.p == '/') {
      ++c.p;
      if (c.p < c.end && *c.p != '/') {
        if (!parseInt(c, ti) || !resolve(ti, static_cast<long>(d.uv.size() / 2), tr))
          bad("face refers to a missing texture coordinate");
        d.anyUv = true;
      }
      if (c.p < c.end && *c.p == '/') {
        ++c.p;
        if (!parseInt(c, ni) || !resolve(ni, static_cast<long>(d.nrm.size() / 3), nr)) bad("face refers to a missing normal");
        d.anyNrm = true;
      }
    }
    if (c.p < c.end && *c.p != ' ' && *c.p != '\t' && *c.p != '\r') bad("malformed face corner");
    d.cornerUv.push_back(tr);
    d.cornerNrm.push_back(nr);
  }
  if (d.face.size() < 3) bad("face has fewer than 3 corners");
  d.mesh.faces.add(d.face);
}

// One line, its keyword already read into `key`.
template <class Bad>
void readLine(std::string_view key, Cursor& c, ObjData& d, const std::string& path, const ImportOptions& options,
              const Bad& bad) {
  if (key == "v") {
    double x = 0, y = 0, z = 0;
    if (!parseDouble(c, x) || !parseDouble(c, y) || !parseDouble(c, z)) bad("vertex needs three numbers");
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) bad("vertex coordinate is not a finite number");
    d.pos.insert(d.pos.end(), {x, y, z});
    if (d.pos.size() / 3 > static_cast<size_t>(options.maxVertices))
      throw IoError(path, "more than the limit of " + std::to_string(options.maxVertices) + " vertices");
  } else if (key == "vt") {
    double u = 0, v = 0;
    if (!parseDouble(c, u)) bad("texture coordinate needs a number");
    parseDouble(c, v);
    if (!std::isfinite(u) || !std::isfinite(v)) bad("texture coordinate is not a finite number");
    d.uv.insert(d.uv.end(), {u, v});
  } else if (key == "vn") {
    double x = 0, y = 0, z = 0;
    if (!parseDouble(c, x) || !parseDouble(c, y) || !parseDouble(c, z)) bad("normal needs three numbers");
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) bad("normal is not a finite number");
    d.nrm.insert(d.nrm.end(), {x, y, z});
  } else if (key == "f") {
    readFace(c, d, bad);
  } else if (key == "o" || key == "g" || key == "s" || key == "usemtl" || key == "mtllib") {
    // Groups, smoothing and materials do not change geometry; Mien keeps one mesh per OBJ.
  } else {
    ++d.ignored;  // lines, points, curves and what Mien does not know
  }
}

// The corners' UVs and normals (a corner without a normal takes the smooth one).
void cornerAttributes(ObjData& d) {
  MeshPart& mesh = d.mesh;
  const auto corners = static_cast<Eigen::Index>(d.cornerUv.size());
  if (d.anyUv) {
    mesh.cornerUVs = MatrixX2d::Zero(corners, 2);
    for (Eigen::Index k = 0; k < corners; ++k)
      if (d.cornerUv[static_cast<size_t>(k)] >= 0)
        mesh.cornerUVs.row(k) << d.uv[2 * static_cast<size_t>(d.cornerUv[static_cast<size_t>(k)])],
            d.uv[2 * static_cast<size_t>(d.cornerUv[static_cast<size_t>(k)]) + 1];
  }
  if (d.anyNrm) {
    const MatrixX3d smooth = smoothNormals(mesh.positions, mesh.faces);
    mesh.cornerNormals.resize(corners, 3);
    for (Eigen::Index k = 0; k < corners; ++k) {
      const long n = d.cornerNrm[static_cast<size_t>(k)];
      if (n >= 0) {
        Vec3 v(d.nrm[3 * static_cast<size_t>(n)], d.nrm[3 * static_cast<size_t>(n) + 1], d.nrm[3 * static_cast<size_t>(n) + 2]);
        mesh.cornerNormals.row(k) = (v.norm() > 0 ? Vec3(v.normalized()) : Vec3(0, 1, 0)).transpose();
      } else {
        mesh.cornerNormals.row(k) = smooth.row(mesh.faces.indices[static_cast<size_t>(k)]);
      }
    }
  }
}

}  // namespace

ImportResult readObj(const std::string& path, std::string_view bytes, const ImportOptions& options, Progress* progress) {
  ImportResult result;
  ObjData d;
  d.mesh.name = std::filesystem::path(path).stem().string();
  long lineNo = 0;
  const char* p = bytes.data();
  const char* end = p + bytes.size();
  if (bytes.size() >= 3 && std::memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3;  // a UTF-8 byte-order mark
  auto bad = [&](const std::string& what) { throw IoError(path, "line " + std::to_string(lineNo) + ": " + what); };
  std::string joined;  // a line continued over several (a backslash at the end of each but the last)
  const auto nextLine = [&](const char*& from) {
    const char* e = static_cast<const char*>(std::memchr(from, '\n', static_cast<size_t>(end - from)));
    if (!e) e = end;
    const char* b = from;
    from = e < end ? e + 1 : end;
    ++lineNo;
    return std::pair{b, e};
  };
  while (p < end) {
    auto [lineBegin, lineEnd] = nextLine(p);
    if ((lineNo & 0xffff) == 0)
      checkpoint(progress, static_cast<double>(p - bytes.data()) / static_cast<double>(bytes.size()), "parsing OBJ");
    if (const char* cut = continuation(lineBegin, lineEnd)) {
      joined.assign(lineBegin, cut);
      while (p < end) {
        const auto [b, e] = nextLine(p);
        joined += ' ';
        const char* more = continuation(b, e);
        joined.append(b, more ? more : e);
        if (!more) break;
      }
      lineBegin = joined.data();
      lineEnd = joined.data() + joined.size();
    }
    Cursor c{lineBegin, lineEnd};
    c.skipSpace();
    if (c.p >= c.end || *c.p == '#') continue;
    const char* kw = c.p;
    while (c.p < c.end && *c.p != ' ' && *c.p != '\t' && *c.p != '\r') ++c.p;
    readLine(std::string_view(kw, static_cast<size_t>(c.p - kw)), c, d, path, options, bad);
  }
  if (d.pos.empty()) throw IoError(path, "contains no vertices");
  if (d.mesh.faces.empty()) throw IoError(path, "contains no faces");
  d.mesh.positions = Eigen::Map<const MatrixX3d>(d.pos.data(), static_cast<Eigen::Index>(d.pos.size() / 3), 3);
  cornerAttributes(d);
  if (d.ignored > 0)
    result.warnings.push_back(std::to_string(d.ignored) + " OBJ lines of unsupported kinds (lines, points, curves) were ignored");
  result.scene.meshes.push_back(std::move(d.mesh));
  return result;
}

namespace {
void appendNumber(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, r.ptr);
}
}  // namespace

std::string writeObj(const Scene& scene, const ExportOptions& options, ExportResult& result) {
  std::string out;
  out.reserve(static_cast<size_t>(scene.totalVertices()) * 40);
  out += "# written by Mien\n";
  long vBase = 0, tBase = 0;
  for (const auto& m : scene.meshes) {
    out += "o " + (m.name.empty() ? std::string("mesh") : m.name) + "\n";
    for (Eigen::Index i = 0; i < m.positions.rows(); ++i) {
      out += "v ";
      appendNumber(out, m.positions(i, 0));
      out += ' ';
      appendNumber(out, m.positions(i, 1));
      out += ' ';
      appendNumber(out, m.positions(i, 2));
      out += '\n';
    }
    const bool withUv = options.uvs && m.cornerUVs.rows() > 0;
    std::vector<long> cornerUv;
    if (withUv) {  // one vt per distinct UV value
      std::map<std::pair<double, double>, long> ids;
      cornerUv.resize(static_cast<size_t>(m.cornerUVs.rows()));
      for (Eigen::Index k = 0; k < m.cornerUVs.rows(); ++k) {
        const auto key = std::make_pair(m.cornerUVs(k, 0), m.cornerUVs(k, 1));
        auto [it, inserted] = ids.emplace(key, static_cast<long>(ids.size()));
        if (inserted) {
          out += "vt ";
          appendNumber(out, key.first);
          out += ' ';
          appendNumber(out, key.second);
          out += '\n';
        }
        cornerUv[static_cast<size_t>(k)] = it->second;
      }
    }
    for (int f = 0; f < m.faces.size(); ++f) {
      out += 'f';
      for (int k = m.faces.offsets[static_cast<size_t>(f)]; k < m.faces.offsets[static_cast<size_t>(f) + 1]; ++k) {
        out += ' ';
        out += std::to_string(vBase + m.faces.indices[static_cast<size_t>(k)] + 1);
        if (withUv) out += "/" + std::to_string(tBase + cornerUv[static_cast<size_t>(k)] + 1);
      }
      out += '\n';
    }
    vBase += m.vertexCount();
    if (withUv) tBase += static_cast<long>(*std::max_element(cornerUv.begin(), cornerUv.end())) + 1;
    if (!m.morphTargets.empty())
      result.warnings.push_back("OBJ cannot hold morph targets: " + std::to_string(m.morphTargets.size()) + " of mesh '" +
                                m.name + "' were not written");
    if (!m.skin.empty())
      result.warnings.push_back("OBJ cannot hold skin weights: those of mesh '" + m.name + "' were not written");
  }
  if (scene.meshes.size() > 1) result.warnings.push_back("OBJ keeps one vertex list: the meshes are read back as one");
  if (!scene.animations.empty()) result.warnings.push_back("OBJ cannot hold animations: they were not written");
  return out;
}

}  // namespace mien::detail
