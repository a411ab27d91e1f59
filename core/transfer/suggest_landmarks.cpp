#include "core/transfer/suggest_landmarks.h"

#include "core/base/errors.h"
#include "core/transfer/align.h"
#include "core/transfer/pair_landmarks.h"

#include <map>

namespace mien {

std::vector<Landmark> suggestFromAlignment(const std::vector<Landmark>& existing, const MatrixX3d& V, const MatrixX3i& F,
                                           const std::vector<Landmark>& source, const MatrixX3d& sourceV,
                                           const MatrixX3i& sourceF) {
  const PairedLandmarks pairs = pairLandmarks(source, sourceV, sourceF, existing, V, F);
  if (pairs.pairs.size() < 3) return {};
  AlignResult align;
  try {
    align = alignSimilarity(pairs.templatePositions(), pairs.targetPositions());
  } catch (const InvalidInput&) {
    return {};  // the shared landmarks are on one line: nothing to go by yet
  }
  std::vector<Landmark> moved;
  for (const Landmark& l : snapLandmarks(source, sourceV, sourceF)) {
    bool have = false;
    for (const Landmark& e : existing) have = have || e.name == l.name;
    if (!have) moved.push_back({l.name, -1, align.transform.apply(l.position)});
  }
  return snapLandmarks(moved, V, F);
}

std::vector<Landmark> suggestFromMirror(const std::vector<Landmark>& existing, const LandmarkSchema& schema, const MatrixX3d& V,
                                        const MatrixX3i& F) {
  const std::vector<Landmark> placed = snapLandmarks(existing, V, F);
  std::map<std::string, Vec3> at;
  for (const Landmark& l : placed) at[l.name] = l.position;
  double sum = 0.0;
  int count = 0;
  for (const auto& e : schema.entries)
    if (e.mirror.empty() && at.count(e.name)) {
      sum += at[e.name].x();
      ++count;
    }
  if (count == 0)
    for (const auto& e : schema.entries)
      if (!e.mirror.empty() && at.count(e.name) && at.count(e.mirror)) {
        sum += 0.5 * (at[e.name].x() + at[e.mirror].x());
        ++count;
      }
  double c = 0.0;
  if (count > 0) {
    c = sum / count;
  } else {
    Box3 b;
    for (Eigen::Index i = 0; i < V.rows(); ++i) b.extend(V.row(i).transpose());
    c = b.center().x();
  }
  std::vector<Landmark> mirrored;
  for (const auto& e : schema.entries) {
    if (e.mirror.empty() || at.count(e.name) || !at.count(e.mirror)) continue;
    Vec3 p = at[e.mirror];
    p.x() = 2.0 * c - p.x();
    mirrored.push_back({e.name, -1, p});
  }
  return snapLandmarks(mirrored, V, F);
}

}  // namespace mien
