// Object File Format (OFF), read by Mien rather than Assimp: Assimp clamps indices past the vertex
// list and pads short faces with vertex 0 without a word, so a damaged file came in as another mesh.
// Here vertex i is the i-th vertex line and every face is checked against the header's counts.
//
// Accepted: the magic with its prefixes ST (texture coordinates), C (colour), N (normal) — "OFF",
// "COFF", "NOFF", "STOFF", "STCNOFF" ..., and nOFF of dimension 3 — on its own line or followed by the
// counts; '#' comments; one vertex or face per line; a face's own colour after its indices. Refused
// with the line: 4OFF and nOFF of other dimensions, a count past the limits or past what the file holds, a vertex without three
// finite numbers, a face with fewer than 3 corners, a corner that is not a vertex of the file.
#include "core/base/errors.h"
#include "core/io/formats.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace mien::detail {

namespace {

struct Line {
  const char* p;
  const char* end;
  long number;
};

// The next line with something on it (comments stripped), or false at the end of the file.
class Lines {
 public:
  explicit Lines(std::string_view bytes) : m_p(bytes.data()), m_end(bytes.data() + bytes.size()) {
    if (bytes.size() >= 3 && std::memcmp(m_p, "\xEF\xBB\xBF", 3) == 0) m_p += 3;
  }
  bool next(Line& line) {
    while (m_p < m_end) {
      const char* e = static_cast<const char*>(std::memchr(m_p, '\n', static_cast<size_t>(m_end - m_p)));
      if (!e) e = m_end;
      const char* b = m_p;
      m_p = e < m_end ? e + 1 : m_end;
      ++m_number;
      if (const char* hash = static_cast<const char*>(std::memchr(b, '#', static_cast<size_t>(e - b)))) e = hash;
      while (b < e && std::isspace(static_cast<unsigned char>(*b))) ++b;
      while (e > b && std::isspace(static_cast<unsigned char>(e[-1]))) --e;
      if (b < e) {
        line = {b, e, m_number};
        return true;
      }
    }
    return false;
  }

 private:
  const char* m_p;
  const char* m_end;
  long m_number = 0;
};

void skipSpace(Line& l) {
  while (l.p < l.end && (*l.p == ' ' || *l.p == '\t' || *l.p == '\r')) ++l.p;
}

bool number(Line& l, double& out) {
  skipSpace(l);
  if (l.p < l.end && *l.p == '+') ++l.p;
  const auto r = std::from_chars(l.p, l.end, out);
  if (r.ec == std::errc::result_out_of_range) {
    out = std::strtod(std::string(l.p, r.ptr).c_str(), nullptr);  // the nearest: 0, a denormal or +-HUGE_VAL
  } else if (r.ec != std::errc()) {
    return false;
  }
  l.p = r.ptr;
  return true;
}

bool integer(Line& l, long long& out) {
  skipSpace(l);
  const auto r = std::from_chars(l.p, l.end, out);
  if (r.ec != std::errc()) return false;
  l.p = r.ptr;
  return l.p == l.end || *l.p == ' ' || *l.p == '\t' || *l.p == '\r';
}

}  // namespace

ImportResult readOff(const std::string& path, std::string_view bytes, const ImportOptions& options, Progress* progress) {
  Lines lines(bytes);
  Line l{};
  const auto bad = [&](long line, const std::string& what) { throw IoError(path, "line " + std::to_string(line) + ": " + what); };
  if (!lines.next(l)) throw IoError(path, "is empty");
  // The magic and its prefixes.
  const char* m = l.p;
  bool uv = false, normal = false, colour = false;
  if (l.end - m >= 2 && m[0] == 'S' && m[1] == 'T') uv = true, m += 2;
  if (m < l.end && *m == 'C') colour = true, ++m;
  if (m < l.end && *m == 'N') normal = true, ++m;
  if (m < l.end && *m == '4') bad(l.number, "only three-dimensional OFF is read (not 4OFF)");
  const bool dimension = m < l.end && *m == 'n';  // nOFF: the dimension follows the magic
  if (dimension) ++m;
  if (l.end - m < 3 || std::memcmp(m, "OFF", 3) != 0) throw IoError(path, "not an OFF file (no 'OFF' magic)");
  l.p = m + 3;
  skipSpace(l);
  if (dimension) {
    if (l.p == l.end && !lines.next(l)) throw IoError(path, "nOFF has no dimension");
    long long d = 0;
    if (!integer(l, d) || d != 3) bad(l.number, "only three-dimensional OFF is read (nOFF with dimension 3)");
    skipSpace(l);
  }
  if (l.p == l.end && !lines.next(l)) throw IoError(path, "has no vertex and face counts");
  long long nv = -1, nf = -1, ne = 0;
  if (!integer(l, nv) || !integer(l, nf) || nv < 0 || nf < 0) bad(l.number, "needs the vertex and face counts");
  (void)integer(l, ne);  // the edge count, which nothing needs
  if (nv > options.maxVertices)
    bad(l.number, std::to_string(nv) + " vertices are more than the limit of " + std::to_string(options.maxVertices));
  // Each vertex or face takes a line of at least two bytes: counts past that are a damaged header.
  if (static_cast<double>(nv) + static_cast<double>(nf) > static_cast<double>(bytes.size()) / 2.0 + 1.0)
    bad(l.number, "the counts (" + std::to_string(nv) + " vertices, " + std::to_string(nf) +
                      " faces) are more than the file holds (truncated or corrupt)");

  MeshPart mesh;
  mesh.name = std::filesystem::path(path).stem().string();
  mesh.positions.resize(static_cast<Eigen::Index>(nv), 3);
  MatrixX2d vertexUv;
  if (uv) vertexUv.resize(static_cast<Eigen::Index>(nv), 2);
  for (long long v = 0; v < nv; ++v) {
    if (!lines.next(l)) throw IoError(path, "ends after " + std::to_string(v) + " of its " + std::to_string(nv) + " vertices");
    double x = 0, y = 0, z = 0;
    if (!number(l, x) || !number(l, y) || !number(l, z)) bad(l.number, "a vertex needs three numbers");
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) bad(l.number, "a vertex coordinate is not a finite number");
    mesh.positions.row(static_cast<Eigen::Index>(v)) << x, y, z;
    if (normal) {
      double n = 0;
      for (int k = 0; k < 3; ++k)
        if (!number(l, n)) bad(l.number, "an NOFF vertex needs its normal after its position");
    }
    if (colour && !uv) continue;  // the colour is the rest of the line
    if (uv) {
      // STOFF: the texture coordinates come last, after any colour; take the line's last two numbers.
      std::vector<double> rest;
      double r = 0;
      while (number(l, r)) rest.push_back(r);
      if (rest.size() < 2) bad(l.number, "an STOFF vertex needs its texture coordinates");
      const double s = rest[rest.size() - 2], t = rest[rest.size() - 1];
      if (!std::isfinite(s) || !std::isfinite(t)) bad(l.number, "a texture coordinate is not a finite number");
      vertexUv.row(static_cast<Eigen::Index>(v)) << s, t;
    }
    if ((v & 0xffff) == 0) checkpoint(progress, 0.5 * static_cast<double>(v) / static_cast<double>(nv), "parsing OFF");
  }
  std::vector<int> face;
  for (long long f = 0; f < nf; ++f) {
    if (!lines.next(l)) throw IoError(path, "ends after " + std::to_string(f) + " of its " + std::to_string(nf) + " faces");
    long long n = 0;
    if (!integer(l, n)) bad(l.number, "a face starts with its corner count");
    if (n < 3) bad(l.number, "a face has " + std::to_string(n) + " corners (at least 3)");
    face.clear();
    for (long long k = 0; k < n; ++k) {
      long long i = -1;
      if (!integer(l, i)) bad(l.number, "the face has " + std::to_string(k) + " of its " + std::to_string(n) + " corners");
      if (i < 0 || i >= nv)
        bad(l.number, "a face corner is vertex " + std::to_string(i) + ", not one of the file's " + std::to_string(nv));
      face.push_back(static_cast<int>(i));
    }
    mesh.faces.add(face);  // what follows is the face's colour, which is not kept
    if ((f & 0xffff) == 0) checkpoint(progress, 0.5 + 0.5 * static_cast<double>(f) / static_cast<double>(nf), "parsing OFF");
  }
  if (nv == 0) throw IoError(path, "contains no vertices");
  if (uv) {
    mesh.cornerUVs.resize(static_cast<Eigen::Index>(mesh.faces.indices.size()), 2);
    for (size_t c = 0; c < mesh.faces.indices.size(); ++c)
      mesh.cornerUVs.row(static_cast<Eigen::Index>(c)) = vertexUv.row(mesh.faces.indices[c]);
  }
  ImportResult result;
  result.scene.meshes.push_back(std::move(mesh));
  return result;
}

}  // namespace mien::detail
