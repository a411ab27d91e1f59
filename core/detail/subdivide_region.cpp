#include "core/detail/subdivide_region.h"

#include "core/base/errors.h"

#include <algorithm>
#include <map>

namespace mien {

namespace {
using Row = std::vector<std::pair<int, double>>;  // a vertex as weights of the input's vertices

Row blend(const Row& a, const Row& b, double wa, double wb) {
  Row out;
  out.reserve(a.size() + b.size());
  for (const auto& [i, w] : a) out.emplace_back(i, wa * w);
  for (const auto& [i, w] : b) out.emplace_back(i, wb * w);
  std::sort(out.begin(), out.end());
  Row merged;
  for (const auto& [i, w] : out) {
    if (!merged.empty() && merged.back().first == i)
      merged.back().second += w;
    else
      merged.emplace_back(i, w);
  }
  return merged;
}

std::uint64_t edgeKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
  return lo << 32 | hi;
}

// One corner of a new face: a blend of the source face's corners (for its UV).
struct Corner {
  int vertex;
  std::vector<std::pair<int, double>> of;  // (corner of the source face, weight)
};
// The faces wholly in the region, and how many.
std::vector<char> regionFaces(const PolygonList& faces, const std::vector<char>& in, int& count) {
  std::vector<char> regionFace(static_cast<size_t>(faces.size()), 0);
  count = 0;
  for (int f = 0; f < faces.size(); ++f) {
    const auto face = faces.face(f);
    regionFace[static_cast<size_t>(f)] =
        std::all_of(face.begin(), face.end(), [&](int v) { return in[static_cast<size_t>(v)] != 0; });
    count += regionFace[static_cast<size_t>(f)];
  }
  return regionFace;
}

// A midpoint on every edge of a region face (a new vertex, in the region), by edge.
std::map<std::uint64_t, int> splitEdges(const PolygonList& faces, const std::vector<char>& regionFace, std::vector<Row>& rows,
                                        std::vector<char>& in) {
  std::map<std::uint64_t, int> midpoint;
  for (int f = 0; f < faces.size(); ++f) {
    if (!regionFace[static_cast<size_t>(f)]) continue;
    const auto face = faces.face(f);
    for (size_t c = 0; c < face.size(); ++c) {
      const int a = face[c], b = face[(c + 1) % face.size()];
      if (midpoint.count(edgeKey(a, b))) continue;
      rows.push_back(blend(rows[static_cast<size_t>(a)], rows[static_cast<size_t>(b)], 0.5, 0.5));
      in.push_back(1);
      midpoint[edgeKey(a, b)] = static_cast<int>(rows.size()) - 1;
    }
  }
  return midpoint;
}

// Each new vertex as a blend of the input's.
Eigen::SparseMatrix<double, Eigen::RowMajor> parentsOf(const std::vector<Row>& rows, int inputVertices) {
  std::vector<Eigen::Triplet<double>> triplets;
  for (size_t v = 0; v < rows.size(); ++v)
    for (const auto& [i, w] : rows[v]) triplets.emplace_back(static_cast<int>(v), i, w);
  Eigen::SparseMatrix<double, Eigen::RowMajor> parents(static_cast<Eigen::Index>(rows.size()), inputVertices);
  parents.setFromTriplets(triplets.begin(), triplets.end());
  return parents;
}

// Skin weights through the parents: each new vertex's four largest joints, normalised.
SkinWeights subdividedSkin(const SkinWeights& skin, const Eigen::SparseMatrix<double, Eigen::RowMajor>& parents) {
  SkinWeights out;
  const Eigen::Index nv = parents.rows();
  out.offsets.push_back(0);
  for (Eigen::Index v = 0; v < nv; ++v) {
    std::map<int, double> joint;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(parents, v); it; ++it)
      for (int k = skin.offsets[static_cast<size_t>(it.col())]; k < skin.offsets[static_cast<size_t>(it.col()) + 1]; ++k)
        joint[skin.joints[static_cast<size_t>(k)]] += it.value() * skin.weights[static_cast<size_t>(k)];
    std::vector<std::pair<double, int>> ranked;
    ranked.reserve(joint.size());
    for (const auto& [j, w] : joint) ranked.emplace_back(-w, j);
    std::sort(ranked.begin(), ranked.end());
    if (ranked.size() > 4) ranked.resize(4);
    double sum = 0.0;
    for (const auto& r : ranked) sum -= r.first;
    for (const auto& [w, j] : ranked) {
      out.joints.push_back(j);
      out.weights.push_back(static_cast<float>(sum > 0.0 ? -w / sum : 1.0 / static_cast<double>(ranked.size())));
    }
    out.offsets.push_back(static_cast<int>(out.joints.size()));
  }
  return out;
}
// The input's mesh through the parents: positions, morph targets and skin weights, on `faces` with
// their corners' UVs (when the input has UVs).
MeshPart subdividedMesh(const MeshPart& input, const Eigen::SparseMatrix<double, Eigen::RowMajor>& parents, PolygonList faces,
                        const std::vector<Eigen::Vector2d>* uv) {
  MeshPart m;
  m.name = input.name;
  m.positions = parents * input.positions;
  m.faces = std::move(faces);
  if (uv) {
    m.cornerUVs.resize(static_cast<Eigen::Index>(uv->size()), 2);
    for (size_t c = 0; c < uv->size(); ++c) m.cornerUVs.row(static_cast<Eigen::Index>(c)) = (*uv)[c].transpose();
  }
  for (const MorphTarget& t : input.morphTargets) m.morphTargets.push_back({t.name, parents * t.deltas});
  if (!input.skin.empty()) m.skin = subdividedSkin(input.skin, parents);
  return m;
}
}  // namespace

RegionSubdivision subdivideRegion(const MeshPart& input, const VertexRegion& region, int levels, Progress* progress) {
  if (levels < 1 || levels > 4) throw InvalidInput("subdivision: levels must be 1..4, not " + std::to_string(levels));
  const VertexRegion checked = checkedRegion(input, region);
  const int v0 = input.vertexCount();
  std::vector<Row> rows(static_cast<size_t>(v0));
  for (int v = 0; v < v0; ++v) rows[static_cast<size_t>(v)] = {{v, 1.0}};
  std::vector<char> in(static_cast<size_t>(v0), 0);
  for (int v : checked.vertices) in[static_cast<size_t>(v)] = 1;
  PolygonList faces = input.faces;
  const bool uvs = input.cornerUVs.rows() == input.faces.corners() && input.faces.corners() > 0;
  std::vector<Eigen::Vector2d> uv;
  if (uvs)
    for (Eigen::Index c = 0; c < input.cornerUVs.rows(); ++c) uv.emplace_back(input.cornerUVs.row(c).transpose());
  RegionSubdivision out;
  for (int level = 0; level < levels; ++level) {
    checkpoint(progress, static_cast<double>(level) / levels, "subdivision");
    int count = 0;
    const std::vector<char> regionFace = regionFaces(faces, in, count);
    if (count == 0) throw InvalidInput("region '" + checked.name + "' holds no whole face to subdivide");
    out.refinedFaces += count;
    auto addVertex = [&](Row r) {
      rows.push_back(std::move(r));
      in.push_back(1);
      return static_cast<int>(rows.size()) - 1;
    };
    const std::map<std::uint64_t, int> midpoint = splitEdges(faces, regionFace, rows, in);
    PolygonList next;
    std::vector<Eigen::Vector2d> nextUV;
    auto emit = [&](const std::vector<Corner>& corners, int f) {
      std::vector<int> vs;
      vs.reserve(corners.size());
      for (const Corner& c : corners) vs.push_back(c.vertex);
      next.add(std::span<const int>(vs.data(), vs.size()));
      if (!uvs) return;
      const int base = faces.offsets[static_cast<size_t>(f)];
      for (const Corner& c : corners) {
        Eigen::Vector2d t = Eigen::Vector2d::Zero();
        for (const auto& [k, w] : c.of) t += w * uv[static_cast<size_t>(base) + static_cast<size_t>(k)];
        nextUV.push_back(t);
      }
    };
    for (int f = 0; f < faces.size(); ++f) {
      const auto face = faces.face(f);
      const int n = static_cast<int>(face.size());
      auto mid = [&](int c) {
        return Corner{midpoint.at(edgeKey(face[static_cast<size_t>(c)], face[static_cast<size_t>((c + 1) % n)])),
                      {{c, 0.5}, {(c + 1) % n, 0.5}}};
      };
      auto corner = [&](int c) { return Corner{face[static_cast<size_t>(c)], {{c, 1.0}}}; };
      if (regionFace[static_cast<size_t>(f)]) {
        if (n == 3) {
          for (int c = 0; c < 3; ++c) emit({corner(c), mid(c), mid((c + 2) % 3)}, f);
          emit({mid(0), mid(1), mid(2)}, f);
        } else {
          Row centre;
          std::vector<std::pair<int, double>> of;
          for (int c = 0; c < n; ++c) {
            centre = blend(centre, rows[static_cast<size_t>(face[static_cast<size_t>(c)])], 1.0, 1.0 / n);
            of.emplace_back(c, 1.0 / n);
          }
          const Corner middle{addVertex(std::move(centre)), of};
          for (int c = 0; c < n; ++c) emit({corner(c), mid(c), middle, mid((c + n - 1) % n)}, f);
        }
        continue;
      }
      // Outside: the midpoints of split edges become corners; then a fan from the first of them.
      std::vector<Corner> ring;
      int first = -1;
      for (int c = 0; c < n; ++c) {
        ring.push_back(corner(c));
        if (midpoint.count(edgeKey(face[static_cast<size_t>(c)], face[static_cast<size_t>((c + 1) % n)]))) {
          if (first < 0) first = static_cast<int>(ring.size());
          ring.push_back(mid(c));
        }
      }
      if (first < 0) {
        emit(ring, f);
        continue;
      }
      ++out.closureFaces;
      const int m = static_cast<int>(ring.size());
      for (int k = 1; k + 1 < m; ++k)
        emit({ring[static_cast<size_t>(first)], ring[static_cast<size_t>((first + k) % m)],
              ring[static_cast<size_t>((first + k + 1) % m)]},
             f);
    }
    faces = std::move(next);
    uv = std::move(nextUV);
  }
  checkpoint(progress, 1.0, "subdivision");
  // The result: positions, morph targets and weights through the parents.
  const auto nv = static_cast<Eigen::Index>(rows.size());
  out.parents = parentsOf(rows, v0);
  out.mesh = subdividedMesh(input, out.parents, std::move(faces), uvs ? &uv : nullptr);
  out.region.name = checked.name;
  for (Eigen::Index v = 0; v < nv; ++v)
    if (in[static_cast<size_t>(v)]) out.region.vertices.push_back(static_cast<int>(v));
  return out;
}

VertexRegion refinedRegion(const RegionSubdivision& s, const VertexRegion& region) {
  const auto v0 = static_cast<int>(s.parents.cols());
  std::vector<char> in(static_cast<size_t>(v0), 0);
  for (int v : region.vertices)
    if (v >= 0 && v < v0) in[static_cast<size_t>(v)] = 1;
  VertexRegion out{region.name, {}};
  for (Eigen::Index v = 0; v < s.parents.rows(); ++v) {
    bool all = true;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(s.parents, v); it && all; ++it)
      all = in[static_cast<size_t>(it.col())] != 0;
    if (all) out.vertices.push_back(static_cast<int>(v));
  }
  return out;
}

}  // namespace mien
