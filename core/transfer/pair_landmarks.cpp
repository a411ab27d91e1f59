#include "core/transfer/pair_landmarks.h"

#include "core/base/errors.h"
#include "core/spatial/triangle_index.h"

#include <map>
#include <memory>
#include <set>

namespace mien {

MatrixX3d PairedLandmarks::templatePositions() const {
  MatrixX3d P(static_cast<Eigen::Index>(pairs.size()), 3);
  for (size_t i = 0; i < pairs.size(); ++i) P.row(static_cast<Eigen::Index>(i)) = pairs[i].templatePosition.transpose();
  return P;
}

MatrixX3d PairedLandmarks::targetPositions() const {
  MatrixX3d P(static_cast<Eigen::Index>(pairs.size()), 3);
  for (size_t i = 0; i < pairs.size(); ++i) P.row(static_cast<Eigen::Index>(i)) = pairs[i].targetPosition.transpose();
  return P;
}

std::vector<Landmark> snapLandmarks(const std::vector<Landmark>& landmarks, const MatrixX3d& V, const MatrixX3i& F) {
  std::vector<Landmark> out;
  std::set<std::string> names;
  std::unique_ptr<TriangleIndex> index;
  for (const Landmark& l : landmarks) {
    if (!names.insert(l.name).second) throw InvalidInput("landmarks: '" + l.name + "' is given twice");
    Landmark s = l;
    if (l.vertex >= 0) {
      if (l.vertex >= V.rows())
        throw InvalidInput("landmarks: '" + l.name + "' names vertex " + std::to_string(l.vertex) + " of a mesh with " +
                           std::to_string(V.rows()) + " vertices");
      s.position = V.row(l.vertex).transpose();
    } else {
      if (!l.position.allFinite()) throw InvalidInput("landmarks: '" + l.name + "' has a NaN or infinite position");
      if (F.rows() == 0) throw InvalidInput("landmarks: '" + l.name + "' is given by position on a mesh without faces");
      if (!index) index = std::make_unique<TriangleIndex>(V, F);
      const SurfaceHit hit = index->closestPoint(l.position);
      s.position = hit.position;
      int corner = 0;
      hit.point.bary.maxCoeff(&corner);
      s.vertex = F(hit.point.face, corner);
    }
    out.push_back(std::move(s));
  }
  return out;
}

PairedLandmarks pairLandmarks(const std::vector<Landmark>& templateLandmarks, const MatrixX3d& templateV,
                              const MatrixX3i& templateF, const std::vector<Landmark>& targetLandmarks, const MatrixX3d& targetV,
                              const MatrixX3i& targetF) {
  const std::vector<Landmark> a = snapLandmarks(templateLandmarks, templateV, templateF);
  const std::vector<Landmark> b = snapLandmarks(targetLandmarks, targetV, targetF);
  std::map<std::string, const Landmark*> byName;
  for (const Landmark& l : b) byName[l.name] = &l;
  PairedLandmarks r;
  std::set<std::string> used;
  for (const Landmark& l : a) {
    const auto it = byName.find(l.name);
    if (it == byName.end()) {
      r.onlyInTemplate.push_back(l.name);
      continue;
    }
    used.insert(l.name);
    r.pairs.push_back({l.name, l.vertex, it->second->vertex, l.position, it->second->position});
  }
  for (const Landmark& l : b)
    if (!used.count(l.name)) r.onlyInTarget.push_back(l.name);
  return r;
}

}  // namespace mien
