#include "core/mesh/polygons.h"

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

}  // namespace mien
