#include "core/transfer/fit.h"

#include "core/base/errors.h"
#include "core/base/parallel.h"
#include "core/base/stopwatch.h"
#include "core/mesh/face_mesh.h"
#include "core/mesh/normals.h"
#include "core/mesh/subdivide.h"
#include "core/spatial/point_index.h"
#include "core/spatial/triangle_index.h"
#include "core/transfer/openings.h"

#include <chrono>
#include <set>

namespace mien {

MatrixX3i fittedTriangles(const PolygonList& faces, const std::vector<char>& mask) {
  const MatrixX3i T = faces.triangulate();
  auto in = [&](int v) { return mask.empty() || mask[static_cast<size_t>(v)] != 0; };
  std::vector<Eigen::Index> keep;
  for (Eigen::Index f = 0; f < T.rows(); ++f)
    if (in(T(f, 0)) && in(T(f, 1)) && in(T(f, 2))) keep.push_back(f);
  MatrixX3i F(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t k = 0; k < keep.size(); ++k) F.row(static_cast<Eigen::Index>(k)) = T.row(keep[k]);
  return F;
}

namespace {
// Pins along the lid margins and lip lines (FitOptions::margins): each template vertex of a margin goes
// to the point at the same share of the length between the same two landmarks on the target's margin.
// A vertex the user pinned keeps the user's pin.
void addMarginPins(const MatrixX3d& templateV, const PolygonList& templateF, const MatrixX3d& targetV, const PolygonList& targetF,
                   FitResult& r, std::vector<FitPin>& pins) {
  std::vector<std::pair<std::string, int>> a, b;
  for (const LandmarkPair& p : r.landmarks.pairs) {
    a.emplace_back(p.name, p.templateVertex);
    b.emplace_back(p.name, p.targetVertex);
  }
  const std::vector<MarginCurve> onTemplate = openingMargins(templateV, templateF, a);
  const std::vector<MarginCurve> onTarget = openingMargins(targetV, targetF, b);
  std::set<int> pinned;
  for (const FitPin& p : pins) pinned.insert(p.vertex);
  auto sideName = [](const MarginCurve& c) { return c.opening + (c.side == OpeningSide::Upper ? " upper" : " lower"); };
  for (const MarginCurve& t : onTemplate) {
    const MarginCurve* g = nullptr;
    for (const MarginCurve& c : onTarget)
      if (c.opening == t.opening && c.side == t.side && c.marks.size() == t.marks.size()) g = &c;
    if (!g) {
      r.marginsMissing.push_back(sideName(t));
      continue;
    }
    for (size_t k = 0; k + 1 < t.marks.size(); ++k) {
      double total = 0.0;
      for (size_t i = t.marks[k]; i < t.marks[k + 1]; ++i)
        total += (templateV.row(t.path[i + 1]) - templateV.row(t.path[i])).norm();
      double along = 0.0;
      for (size_t i = t.marks[k]; i <= t.marks[k + 1]; ++i) {
        if (i > t.marks[k]) along += (templateV.row(t.path[i]) - templateV.row(t.path[i - 1])).norm();
        if (!pinned.insert(t.path[i]).second) continue;
        pins.push_back({t.path[i], marginPoint(*g, targetV, k, total > 0.0 ? along / total : 0.0)});
        ++r.marginPins;
      }
    }
  }
  for (const MarginCurve& c : onTarget) {
    bool found = false;
    for (const MarginCurve& t : onTemplate) found = found || (c.opening == t.opening && c.side == t.side);
    if (!found) r.marginsMissing.push_back(sideName(c));
  }
}
}  // namespace

const char* fitStageName(FitStage stage) {
  switch (stage) {
    case FitStage::Align:
      return "align";
    case FitStage::Field:
      return "field";
    case FitStage::Mask:
      return "mask";
    case FitStage::Map:
      return "map";
    case FitStage::Refine:
      return "refine";
    case FitStage::None:
      break;
  }
  return "none";
}

namespace {
FitResult fitOnce(const MatrixX3d& templateV, const PolygonList& templateF, const std::vector<Landmark>& templateLandmarks,
                  const MatrixX3d& targetV, const PolygonList& targetF, const std::vector<Landmark>& targetLandmarks,
                  const FitOptions& options, Progress* progress, const FitResult* previous);
}  // namespace

FitResult fitTemplate(const MatrixX3d& templateV, const PolygonList& templateF, const std::vector<Landmark>& templateLandmarks,
                      const MatrixX3d& targetV, const PolygonList& targetF, const std::vector<Landmark>& targetLandmarks,
                      const FitOptions& options, Progress* progress, const FitResult* previous) {
  FitResult r = fitOnce(templateV, templateF, templateLandmarks, targetV, targetF, targetLandmarks, options, progress, previous);
  // (A split target is fitted by the inner call, which falls back there.)
  // Without a refine the mapping's fold-overs are what was asked for (the seed's method).
  if (!options.fieldFallback || options.subdivideTarget || options.field.kernel == FieldKernel::ThinPlate ||
      options.refine.solver == RefineSolver::None || r.refine.after.count() == 0)
    return r;
  FitOptions thinPlate = options;
  thinPlate.field.kernel = FieldKernel::ThinPlate;
  thinPlate.fieldFallback = false;
  FitResult other = fitOnce(templateV, templateF, templateLandmarks, targetV, targetF, targetLandmarks, thinPlate, progress, &r);
  if (other.refine.after.count() >= r.refine.after.count()) return r;
  other.fieldFellBack = true;
  other.fieldFallbackFolds = r.refine.after.count();
  other.times.total += r.times.total;
  return other;
}

namespace {

// The fit onto the target split until it has more vertices than the template (the seed's m > n);
// the result names the target it was asked for.
FitResult fitSubdivided(const MatrixX3d& templateV, const PolygonList& templateF, const std::vector<Landmark>& templateLandmarks,
                        const MatrixX3d& targetV, const PolygonList& targetF, const std::vector<Landmark>& targetLandmarks,
                        const FitOptions& options, Progress* progress, const FitResult* previous,
                        std::chrono::steady_clock::time_point start) {
  checkpoint(progress, 0.0, "subdividing the target");
  const SubdividedMesh split = subdivideUntil(targetV, targetF.triangulate(), templateV.rows());
  FitOptions inner = options;
  inner.subdivideTarget = false;
  const bool reusable = previous && previous->options.subdivideTarget && previous->targetVertices == split.positions.rows();
  FitResult r = fitTemplate(templateV, templateF, templateLandmarks, split.positions, PolygonList::fromTriangles(split.triangles),
                            targetLandmarks, inner, progress, reusable ? previous : nullptr);
  r.options.subdivideTarget = true;
  r.subdivisionLevels = split.levels;
  r.times.total = secondsSince(start);
  return r;
}

void checkFitInputs(const MatrixX3d& templateV, const PolygonList& templateF, const MatrixX3d& targetV,
                    const PolygonList& targetF, const FitOptions& options) {
  const Eigen::Index n = templateV.rows();
  if (n == 0 || templateF.empty()) throw InvalidInput("fit: the template has no faces");
  if (targetV.rows() == 0 || targetF.empty()) throw InvalidInput("fit: the target has no faces");
  if (!options.mask.empty() && static_cast<Eigen::Index>(options.mask.size()) != n)
    throw InvalidInput("fit: the mask needs one flag per template vertex");
  for (const FitPin& pin : options.refine.pins)
    if (pin.vertex < 0 || pin.vertex >= n)
      throw InvalidInput("fit: a pin names vertex " + std::to_string(pin.vertex) + ", out of range");
}

// Pairing and the similarity from the template's landmarks to the target's.
void alignStage(const MatrixX3d& templateV, const MatrixX3i& templateT, const MatrixX3d& targetV, const MatrixX3i& targetT,
                const FitOptions& options, FitResult& r, Progress* progress) {
  auto t = std::chrono::steady_clock::now();
  checkpoint(progress, 0.0, "pairing landmarks");
  r.landmarks = pairLandmarks(r.templateLandmarks, templateV, templateT, r.targetLandmarks, targetV, targetT);
  if (r.landmarks.pairs.size() < 3)
    throw InvalidInput("fit: needs at least 3 landmarks named alike on the template and the target, found " +
                       std::to_string(r.landmarks.pairs.size()));
  r.times.pair = secondsSince(t);
  t = std::chrono::steady_clock::now();
  checkpoint(progress, 0.05, "aligning");
  r.alignment = alignSimilarity(r.landmarks.templatePositions(), r.landmarks.targetPositions(), options.align);
  r.aligned = r.alignment.transform.apply(templateV);
  r.times.align = secondsSince(t);
}

// The landmarks' remaining displacements carried over the aligned template.
void fieldStage(const FitOptions& options, FitResult& r, Progress* progress) {
  const auto t = std::chrono::steady_clock::now();
  checkpoint(progress, 0.1, "displacement field");
  const MatrixX3d alignedLandmarks = r.alignment.transform.apply(r.landmarks.templatePositions());
  const DisplacementField field(alignedLandmarks, r.landmarks.targetPositions() - alignedLandmarks, options.field);
  r.deformed = r.aligned + field.evaluate(r.aligned);
  r.times.field = secondsSince(t);
}

// The fitted part: template vertices of a piece with a landmark that lie near the target, facing as
// it does, and visible (a vertex whose outward normal runs into the template itself, inside the
// mouth or the eye sockets, cannot be on a surface the target shows). Landmarks always fit.
std::vector<char> fittedPart(const PolygonList& templateF, const MatrixX3i& templateT, const MatrixX3d& targetV,
                             const PolygonList& targetF, const MatrixX3i& targetT, const std::vector<int>& component,
                             const TriangleIndex& targetSurface, const FitOptions& options, const FitResult& r,
                             Progress* progress) {
  const Eigen::Index n = r.deformed.rows();
  std::set<int> withLandmark;
  for (const auto& p : r.landmarks.pairs) withLandmark.insert(component[static_cast<size_t>(p.templateVertex)]);
  const MatrixX3d templateNormals = vertexNormals(r.deformed, templateF, Vec3(0, 0, 1));
  const MatrixX3d targetNormals = vertexNormals(targetV, targetF, Vec3(0, 0, 1));
  checkpoint(progress, 0.17, "finding the fitted part");
  std::vector<char> mask(static_cast<size_t>(n), 0);
  const double limit = options.maskDistance * r.targetDiagonal;
  const TriangleIndex self(r.deformed, templateT);
  const double lift = 1e-3 * r.targetDiagonal, reach = 0.1 * r.targetDiagonal;
  parallelFor(static_cast<int>(n), 256, [&](int from, int to) {
    for (Eigen::Index i = from; i < to; ++i) {
      if (!withLandmark.count(component[static_cast<size_t>(i)])) continue;
      const SurfaceHit hit = targetSurface.closestPoint(r.deformed.row(i).transpose());
      if (hit.distance > limit) continue;
      Vec3 tn = Vec3::Zero();
      for (int k = 0; k < 3; ++k) tn += hit.point.bary(k) * targetNormals.row(targetT(hit.point.face, k)).transpose();
      const Vec3 nrm = templateNormals.row(i).transpose();
      if (tn.normalized().dot(nrm) < options.maskFacing) continue;
      const auto blocked = self.raycast(r.deformed.row(i).transpose() + lift * nrm, nrm);
      if (blocked && blocked->distance < reach) continue;
      mask[static_cast<size_t>(i)] = 1;
    }
  });
  for (const auto& p : r.landmarks.pairs) mask[static_cast<size_t>(p.templateVertex)] = 1;
  return mask;
}

// Only the fitted part is mapped; the rest keeps its deformed position as the refine's start.
void mapStage(const MatrixX3d& targetV, const MatrixX3i& targetT, const TriangleIndex& surface, const FitOptions& options,
              FitResult& r, Progress* progress) {
  const Eigen::Index n = r.deformed.rows();
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < n; ++i)
    if (r.mask[static_cast<size_t>(i)]) rows.push_back(i);
  MatrixX3d q(static_cast<Eigen::Index>(rows.size()), 3);
  for (size_t k = 0; k < rows.size(); ++k) q.row(static_cast<Eigen::Index>(k)) = r.deformed.row(rows[k]);
  SubProgress mapProgress(progress, 0.2, 0.3);
  const MapResult part = mapToTarget(q, targetV, targetT, surface, options.map, mapProgress.get());
  r.map.positions = r.deformed;
  r.map.points.assign(static_cast<size_t>(n), {});
  r.map.nearestVertex.assign(static_cast<size_t>(n), -1);
  for (size_t k = 0; k < rows.size(); ++k) {
    r.map.positions.row(rows[k]) = part.positions.row(static_cast<Eigen::Index>(k));
    r.map.points[static_cast<size_t>(rows[k])] = part.points[k];
    r.map.nearestVertex[static_cast<size_t>(rows[k])] = part.nearestVertex[k];
  }
  r.map.meanDistance = part.meanDistance;
  r.map.maxDistance = part.maxDistance;
}

// Components without a fitted vertex follow rigidly: the similarity taking them to where the
// nearest fitted vertices' corrections carry them.
void carryOtherParts(const std::vector<int>& component, int componentCount, FitResult& r) {
  const Eigen::Index n = r.deformed.rows();
  std::vector<int> fittedCount(static_cast<size_t>(componentCount), 0);
  for (Eigen::Index i = 0; i < n; ++i)
    fittedCount[static_cast<size_t>(component[static_cast<size_t>(i)])] += r.mask[static_cast<size_t>(i)] != 0;
  std::vector<Eigen::Index> maskedRows;
  for (Eigen::Index i = 0; i < n; ++i)
    if (r.mask[static_cast<size_t>(i)]) maskedRows.push_back(i);
  MatrixX3d maskedDeformed(static_cast<Eigen::Index>(maskedRows.size()), 3);
  for (size_t k = 0; k < maskedRows.size(); ++k) maskedDeformed.row(static_cast<Eigen::Index>(k)) = r.deformed.row(maskedRows[k]);
  const PointIndex maskedIndex(maskedDeformed);
  for (int c = 0; c < componentCount; ++c) {
    if (fittedCount[static_cast<size_t>(c)] > 0) continue;
    std::vector<Eigen::Index> rows;
    for (Eigen::Index i = 0; i < n; ++i)
      if (component[static_cast<size_t>(i)] == c) rows.push_back(i);
    MatrixX3d from(static_cast<Eigen::Index>(rows.size()), 3), to(static_cast<Eigen::Index>(rows.size()), 3);
    for (size_t k = 0; k < rows.size(); ++k) from.row(static_cast<Eigen::Index>(k)) = r.deformed.row(rows[k]);
    const KnnResult near = maskedIndex.knn(from, 8);
    for (size_t k = 0; k < rows.size(); ++k) {
      Vec3 correction = Vec3::Zero();
      const Eigen::Index kk = near.indices.cols();
      for (Eigen::Index j = 0; j < kk; ++j) {
        const Eigen::Index m = maskedRows[static_cast<size_t>(near.indices(static_cast<Eigen::Index>(k), j))];
        correction += (r.fitted.row(m) - r.deformed.row(m)).transpose();
      }
      to.row(static_cast<Eigen::Index>(k)) = r.deformed.row(rows[k]) + correction.transpose() / static_cast<double>(kk);
    }
    MatrixX3d source(static_cast<Eigen::Index>(rows.size()), 3);
    for (size_t k = 0; k < rows.size(); ++k) source.row(static_cast<Eigen::Index>(k)) = r.aligned.row(rows[k]);
    Similarity s;
    try {
      s = alignSimilarity(source, to).transform;
    } catch (const InvalidInput&) {  // a point or a line: move it along
      s.translation = (to.colwise().mean() - source.colwise().mean()).transpose();
    }
    for (size_t k = 0; k < rows.size(); ++k)
      r.fitted.row(rows[k]) = s.apply(Vec3(source.row(static_cast<Eigen::Index>(k)).transpose())).transpose();
    ++r.rigidComponents;
  }
}

// Residual: how well the fitted part covers the target near it.
void residual(const PolygonList& templateF, const MatrixX3d& targetV, const FitOptions& options, FitResult& r) {
  const MatrixX3i F = fittedTriangles(templateF, r.mask);
  if (F.rows() == 0) return;
  const TriangleIndex fittedSurface(r.fitted, F);
  const double near = options.maskDistance * r.targetDiagonal;
  double sum = 0.0;
  long count = 0;
  for (Eigen::Index j = 0; j < targetV.rows(); ++j) {
    const double d = fittedSurface.closestPoint(targetV.row(j).transpose()).distance;
    if (d > near) continue;  // target regions the template does not cover (shoulders, the back of a bust)
    sum += d;
    ++count;
    r.residualMax = std::max(r.residualMax, d);
  }
  r.residualMean = count > 0 ? sum / static_cast<double>(count) / r.targetDiagonal : 0.0;
  r.residualMax /= r.targetDiagonal;
}

FitResult newResult(const FitOptions& options, const std::vector<Landmark>& templateLandmarks,
                    const std::vector<Landmark>& targetLandmarks, const MatrixX3d& targetV) {
  FitResult r;
  r.options = options;
  r.templateLandmarks = templateLandmarks;
  r.targetLandmarks = targetLandmarks;
  r.targetVertices = targetV.rows();
  Box3 b;
  for (Eigen::Index i = 0; i < targetV.rows(); ++i) b.extend(targetV.row(i).transpose());
  r.targetDiagonal = b.diagonal();
  r.firstRun = FitStage::None;
  return r;
}

// The user's mask edits: vertices left out of the fitted part, and vertices added to it.
void applyMaskEdits(const FitOptions& options, std::vector<char>& mask) {
  const auto n = static_cast<int>(mask.size());
  for (int v : options.maskExclude)
    if (v >= 0 && v < n) mask[static_cast<size_t>(v)] = 0;
  for (int v : options.maskInclude)
    if (v >= 0 && v < n) mask[static_cast<size_t>(v)] = 1;
}

FitResult fitOnce(const MatrixX3d& templateV, const PolygonList& templateF, const std::vector<Landmark>& templateLandmarks,
                  const MatrixX3d& targetV, const PolygonList& targetF, const std::vector<Landmark>& targetLandmarks,
                  const FitOptions& options, Progress* progress, const FitResult* previous) {
  const auto start = std::chrono::steady_clock::now();
  const Eigen::Index n = templateV.rows();
  if (options.subdivideTarget && n > 0 && !targetF.empty())
    return fitSubdivided(templateV, templateF, templateLandmarks, targetV, targetF, targetLandmarks, options, progress, previous,
                         start);
  checkFitInputs(templateV, templateF, targetV, targetF, options);
  const MatrixX3i templateT = templateF.triangulate(), targetT = targetF.triangulate();
  // Which stages can be taken from the previous result: each needs its own inputs and every earlier
  // stage unchanged.
  const bool same = previous && previous->fitted.rows() == n && previous->targetVertices == targetV.rows() &&
                    previous->templateLandmarks == templateLandmarks && previous->targetLandmarks == targetLandmarks;
  const FitOptions* was = same ? &previous->options : nullptr;
  const bool keepAlign = was && was->align == options.align;
  const bool keepField = keepAlign && was->field == options.field;
  const bool keepMask = keepField && was->mask == options.mask && was->maskExclude == options.maskExclude &&
                        was->maskInclude == options.maskInclude && was->maskDistance == options.maskDistance &&
                        was->maskFacing == options.maskFacing && was->margins == options.margins;
  FitResult r = newResult(options, templateLandmarks, targetLandmarks, targetV);
  auto run = [&r](FitStage s) {
    if (r.firstRun == FitStage::None) r.firstRun = s;
  };
  // The target's surface index, built once (cancellably: about a second for a million triangles) for
  // the fitted part, the map and the refine.
  std::shared_ptr<const TriangleIndex> targetIndex;
  auto targetSurfaceIndex = [&](double fraction, const std::string& stage) -> const TriangleIndex& {
    if (!targetIndex) targetIndex = buildTriangleIndex(targetV, targetT, progress, fraction, stage);
    return *targetIndex;
  };
  if (keepAlign) {
    r.landmarks = previous->landmarks;
    r.alignment = previous->alignment;
    r.aligned = previous->aligned;
  } else {
    run(FitStage::Align);
    alignStage(templateV, templateT, targetV, targetT, options, r, progress);
  }
  if (keepField) {
    r.deformed = previous->deformed;
  } else {
    run(FitStage::Field);
    fieldStage(options, r, progress);
  }
  // The fitted part.
  const FaceMesh templateMesh(templateV, templateF);
  int componentCount = 0;
  const std::vector<int> component = templateMesh.connectedComponents(&componentCount);
  if (keepMask) {
    r.mask = previous->baseMask;
  } else {
    run(FitStage::Mask);
    r.mask = !options.mask.empty() ? options.mask
                                   : fittedPart(templateF, templateT, targetV, targetF, targetT, component,
                                                targetSurfaceIndex(0.15, "finding the fitted part"), options, r, progress);
    applyMaskEdits(options, r.mask);
  }
  r.baseMask = r.mask;
  RefineOptions refineOptions = options.refine;
  if (options.margins) addMarginPins(templateV, templateF, targetV, targetF, r, refineOptions.pins);
  for (const FitPin& pin : refineOptions.pins) r.mask[static_cast<size_t>(pin.vertex)] = 1;  // a pinned vertex is fitted
  for (char m : r.mask) r.maskedVertices += m != 0;
  if (r.maskedVertices == 0) throw InvalidInput("fit: no template vertex lies on the target (check the landmarks)");

  const bool keepMap = keepMask && r.mask == previous->mask && was->map == options.map;
  const bool keepRefine = keepMap && was->refine == options.refine;
  if (keepRefine) {  // nothing changed
    FitResult unchanged = *previous;
    unchanged.firstRun = FitStage::None;
    unchanged.times = {};
    unchanged.times.total = secondsSince(start);
    return unchanged;
  }
  auto t = std::chrono::steady_clock::now();
  checkpoint(progress, 0.2, "mapping onto the target");
  if (keepMap) {
    r.map = previous->map;
  } else {
    run(FitStage::Map);
    mapStage(targetV, targetT, targetSurfaceIndex(0.2, "mapping onto the target"), options, r, progress);
  }
  r.times.map = secondsSince(t);

  run(FitStage::Refine);
  t = std::chrono::steady_clock::now();
  SubProgress refineProgress(progress, 0.3, 0.9);
  r.refine = refineCorrespondence(r.deformed, templateF, r.map.positions, r.mask, targetV, targetT,
                                  targetSurfaceIndex(0.3, "refining the fit"), refineOptions, refineProgress.get());
  r.fitted = r.refine.positions;
  r.times.refine = secondsSince(t);
  checkpoint(progress, 0.9, "carrying the other parts");
  carryOtherParts(component, componentCount, r);
  residual(templateF, targetV, options, r);
  r.times.total = secondsSince(start);
  checkpoint(progress, 1.0, "fitted");
  return r;
}

}  // namespace

}  // namespace mien
