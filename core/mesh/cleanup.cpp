#include "core/mesh/cleanup.h"

#include "core/base/errors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace mien {

namespace {

void checkIndices(const MatrixX3d& V, const PolygonList& F) {
  for (int v : F.indices)
    if (v < 0 || v >= V.rows()) throw InvalidInput("mesh: face index " + std::to_string(v) + " out of range");
}

int root(std::vector<int>& parent, int x) {
  while (parent[static_cast<size_t>(x)] != x) {
    parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    x = parent[static_cast<size_t>(x)];
  }
  return x;
}

// Component of every vertex (-1 for unused) and vertex count per component.
std::vector<int> components(const MatrixX3d& V, const PolygonList& F, std::vector<int>& sizes) {
  const auto nv = static_cast<size_t>(V.rows());
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> used(nv, 0);
  for (int f = 0; f < F.size(); ++f) {
    const auto face = F.face(f);
    const int r0 = root(parent, face[0]);
    for (int v : face) {
      used[static_cast<size_t>(v)] = 1;
      const int r = root(parent, v);
      if (r != r0) parent[static_cast<size_t>(r)] = r0;
    }
  }
  std::vector<int> label(nv, -1), comp(nv, -1);
  sizes.clear();
  for (size_t v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    const auto r = static_cast<size_t>(root(parent, static_cast<int>(v)));
    if (label[r] < 0) {
      label[r] = static_cast<int>(sizes.size());
      sizes.push_back(0);
    }
    comp[v] = label[r];
    ++sizes[static_cast<size_t>(label[r])];
  }
  return comp;
}

bool finiteRow(const MatrixX3d& V, Eigen::Index i) {
  return std::isfinite(V(i, 0)) && std::isfinite(V(i, 1)) && std::isfinite(V(i, 2));
}

double diagonalOfFinite(const MatrixX3d& V) {
  Box3 b;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (finiteRow(V, i)) b.extend(V.row(i).transpose());
  return b.diagonal();
}

bool degenerate(const MatrixX3d& V, std::span<const int> face, double minArea) {
  for (size_t a = 0; a < face.size(); ++a)
    for (size_t b = a + 1; b < face.size(); ++b)
      if (face[a] == face[b]) return true;
  Vec3 n = Vec3::Zero();  // Newell normal: twice the polygon's vector area
  for (size_t k = 0; k < face.size(); ++k) {
    const Vec3 p = V.row(face[k]), q = V.row(face[(k + 1) % face.size()]);
    n += p.cross(q);
  }
  return !(0.5 * n.norm() > minArea);  // also true for NaN
}

// For every vertex, the first vertex with a bit-identical position (itself when unique).
std::vector<int> firstCopies(const MatrixX3d& V) {
  std::vector<int> order(static_cast<size_t>(V.rows()));
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](int i) { return std::array<double, 3>{V(i, 0), V(i, 1), V(i, 2)}; };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  std::vector<int> first(order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    const int i = order[k];
    first[static_cast<size_t>(i)] =
        (k > 0 && key(order[k - 1]) == key(i) && finiteRow(V, i)) ? first[static_cast<size_t>(order[k - 1])] : i;
  }
  return first;
}

}  // namespace

std::vector<std::string> CleanupReport::problems() const {
  std::vector<std::string> out;
  auto add = [&](long n, const char* what) {
    if (n > 0) out.push_back(std::to_string(n) + " " + what);
  };
  add(static_cast<long>(nonFiniteVertices.size()), "vertices with NaN or infinite coordinates");
  add(duplicateVertices, "duplicate vertices (exactly equal positions)");
  add(static_cast<long>(degenerateFaces.size()), "degenerate faces (repeated corner or zero area)");
  add(nonManifoldEdges, "non-manifold edges (more than two faces)");
  if (danglingComponents > 0)
    out.push_back(std::to_string(danglingComponents) + " dangling pieces (" + std::to_string(danglingVertices) + " vertices)");
  add(isolatedVertices, "isolated vertices (used by no face)");
  if (faces == 0) out.emplace_back("no faces");
  return out;
}

std::vector<char> danglingVertexMask(const MatrixX3d& V, const PolygonList& F, double danglingFraction) {
  checkIndices(V, F);
  std::vector<int> sizes;
  const std::vector<int> comp = components(V, F, sizes);
  const int largest = sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
  std::vector<char> mask(comp.size(), 0);
  for (size_t v = 0; v < comp.size(); ++v)
    if (comp[v] >= 0 && sizes[static_cast<size_t>(comp[v])] < danglingFraction * largest) mask[v] = 1;
  return mask;
}

CleanupReport inspectMesh(const MatrixX3d& V, const PolygonList& F, const CleanupOptions& options) {
  checkIndices(V, F);
  CleanupReport r;
  r.vertices = static_cast<int>(V.rows());
  r.faces = F.size();
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (!finiteRow(V, i)) r.nonFiniteVertices.push_back(static_cast<int>(i));
  const std::vector<int> first = firstCopies(V);
  for (size_t i = 0; i < first.size(); ++i) r.duplicateVertices += first[i] != static_cast<int>(i);

  const double diag = diagonalOfFinite(V);
  const double minArea = options.degenerateAreaFraction * diag * diag;
  std::unordered_map<std::uint64_t, int> edgeFaces;
  edgeFaces.reserve(static_cast<size_t>(F.corners()));
  for (int f = 0; f < F.size(); ++f) {
    const auto face = F.face(f);
    if (degenerate(V, face, minArea)) r.degenerateFaces.push_back(f);
    for (size_t k = 0; k < face.size(); ++k) {
      auto a = static_cast<std::uint64_t>(face[k]), b = static_cast<std::uint64_t>(face[(k + 1) % face.size()]);
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      ++edgeFaces[(a << 32) | b];
    }
  }
  for (const auto& [edge, count] : edgeFaces) r.nonManifoldEdges += count > 2;

  std::vector<int> sizes;
  const std::vector<int> comp = components(V, F, sizes);
  r.components = static_cast<int>(sizes.size());
  const int largest = sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
  for (int s : sizes)
    if (s < options.danglingFraction * largest) {
      ++r.danglingComponents;
      r.danglingVertices += s;
    }
  r.isolatedVertices = static_cast<int>(std::count(comp.begin(), comp.end(), -1));
  return r;
}

CleanupResult cleanMesh(const MatrixX3d& V, const PolygonList& F, const CleanupOptions& options) {
  CleanupResult out;
  out.before = inspectMesh(V, F, options);
  const auto nv = static_cast<size_t>(V.rows());

  std::vector<int> target(nv);  // where each source vertex goes before compaction
  std::iota(target.begin(), target.end(), 0);
  if (options.weldDuplicates) target = firstCopies(V);

  std::vector<char> dropFace(static_cast<size_t>(F.size()), 0);
  if (options.removeDegenerate)
    for (int f : out.before.degenerateFaces) dropFace[static_cast<size_t>(f)] = 1;
  const std::vector<char> dangling =
      options.removeDangling ? danglingVertexMask(V, F, options.danglingFraction) : std::vector<char>(nv, 0);
  const double diag = diagonalOfFinite(V);
  const double minArea = options.degenerateAreaFraction * diag * diag;
  std::vector<int> corners;
  PolygonList welded;
  for (int f = 0; f < F.size(); ++f) {
    if (dropFace[static_cast<size_t>(f)]) continue;
    corners.clear();
    bool keep = true;
    for (int v : F.face(f)) {
      if (!finiteRow(V, v) || dangling[static_cast<size_t>(v)]) keep = false;
      corners.push_back(target[static_cast<size_t>(v)]);
    }
    // Welding can collapse a face: drop it when degenerate removal is on.
    if (keep && options.removeDegenerate && degenerate(V, corners, minArea)) keep = false;
    if (!keep) continue;
    welded.add(corners);
    out.keptFaces.push_back(f);
  }

  std::vector<char> used(nv, 0);
  for (int v : welded.indices) used[static_cast<size_t>(v)] = 1;
  out.oldToNew.assign(nv, -1);
  for (size_t v = 0; v < nv; ++v) {
    const bool isRepresentative = target[v] == static_cast<int>(v);
    const bool keep =
        isRepresentative && finiteRow(V, static_cast<Eigen::Index>(v)) && !dangling[v] && (used[v] || !options.removeUnused);
    if (keep) {
      out.oldToNew[v] = static_cast<int>(out.newToOld.size());
      out.newToOld.push_back(static_cast<int>(v));
    }
  }
  for (size_t v = 0; v < nv; ++v)
    if (target[v] != static_cast<int>(v)) out.oldToNew[v] = out.oldToNew[static_cast<size_t>(target[v])];

  out.positions.resize(static_cast<Eigen::Index>(out.newToOld.size()), 3);
  for (size_t i = 0; i < out.newToOld.size(); ++i) out.positions.row(static_cast<Eigen::Index>(i)) = V.row(out.newToOld[i]);
  out.faces.reserve(welded.size(), welded.corners());
  for (int f = 0; f < welded.size(); ++f) {
    corners.clear();
    for (int v : welded.face(f)) corners.push_back(out.oldToNew[static_cast<size_t>(v)]);
    out.faces.add(corners);
  }
  return out;
}

}  // namespace mien
