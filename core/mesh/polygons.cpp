#include "core/mesh/polygons.h"

#include <numeric>

namespace mien {

void PolygonList::add(std::span<const int> face) {
  indices.insert(indices.end(), face.begin(), face.end());
  offsets.push_back(static_cast<int>(indices.size()));
}

void PolygonList::reserve(int faces, int corners) {
  offsets.reserve(static_cast<size_t>(faces) + 1);
  indices.reserve(static_cast<size_t>(corners));
}

bool PolygonList::triangular() const {
  for (int f = 0; f < size(); ++f)
    if (faceSize(f) != 3) return false;
  return true;
}

MatrixX3i PolygonList::triangulate(std::vector<int>* triToFace, MatrixX3i* triToCorner) const {
  int count = 0;
  for (int f = 0; f < size(); ++f) count += std::max(0, faceSize(f) - 2);
  MatrixX3i T(count, 3);
  if (triToFace) triToFace->resize(static_cast<size_t>(count));
  if (triToCorner) triToCorner->resize(count, 3);
  int t = 0;
  for (int f = 0; f < size(); ++f) {
    const int base = offsets[f];
    for (int k = 1; k + 1 < faceSize(f); ++k, ++t) {
      T.row(t) << indices[base], indices[base + k], indices[base + k + 1];
      if (triToFace) (*triToFace)[t] = f;
      if (triToCorner) triToCorner->row(t) << base, base + k, base + k + 1;
    }
  }
  return T;
}

PolygonList PolygonList::fromTriangles(const MatrixX3i& F) {
  PolygonList out;
  out.reserve(static_cast<int>(F.rows()), static_cast<int>(F.rows() * 3));
  for (Eigen::Index i = 0; i < F.rows(); ++i) out.add({F(i, 0), F(i, 1), F(i, 2)});
  return out;
}

namespace {
int findRoot(std::vector<int>& parent, int x) {
  while (parent[static_cast<size_t>(x)] != x) {
    parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    x = parent[static_cast<size_t>(x)];
  }
  return x;
}
}  // namespace

std::vector<int> connectedComponents(const PolygonList& faces, int vertexCount, int* count) {
  std::vector<int> parent(static_cast<size_t>(vertexCount));
  std::iota(parent.begin(), parent.end(), 0);
  for (int f = 0; f < faces.size(); ++f) {
    const auto face = faces.face(f);
    if (face.empty()) continue;
    const int r0 = findRoot(parent, face[0]);
    for (size_t k = 1; k < face.size(); ++k) {
      const int rk = findRoot(parent, face[k]);
      if (rk != r0) parent[static_cast<size_t>(rk)] = r0;
    }
  }
  std::vector<int> label(static_cast<size_t>(vertexCount), -1), id(static_cast<size_t>(vertexCount));
  int next = 0;
  for (int v = 0; v < vertexCount; ++v) {
    const int r = findRoot(parent, v);
    if (label[static_cast<size_t>(r)] < 0) label[static_cast<size_t>(r)] = next++;
    id[static_cast<size_t>(v)] = label[static_cast<size_t>(r)];
  }
  if (count) *count = next;
  return id;
}

}  // namespace mien
