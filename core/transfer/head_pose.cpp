#include "core/transfer/head_pose.h"

#include "core/base/errors.h"
#include "core/base/parallel.h"
#include "core/base/statistics.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

namespace mien {

namespace {

MatrixX3d rowsOf(const MatrixX3d& M, const std::vector<int>& rows) {
  MatrixX3d out(static_cast<Eigen::Index>(rows.size()), 3);
  for (size_t i = 0; i < rows.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = M.row(rows[i]);
  return out;
}

// The mean of the smallest `share` of `values` (reordered).
double trimmedMean(std::vector<double>& values, double share) {
  if (values.empty()) return 0.0;
  const auto keep = std::max<size_t>(1, static_cast<size_t>(share * static_cast<double>(values.size())));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(keep - 1), values.end());
  double sum = 0.0;
  for (size_t i = 0; i < keep; ++i) sum += values[i];
  return sum / static_cast<double>(keep);
}

// Unit vectors spread over the hemisphere z > 0 (the Fibonacci lattice).
std::vector<Vec3> hemisphere(int count) {
  std::vector<Vec3> out;
  out.reserve(static_cast<size_t>(count));
  const double golden = std::numbers::pi * (1.0 + std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = (i + 0.5) / count;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = golden * (i + 0.5);
    out.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  return out;
}

struct MirrorPairs {
  std::vector<int> partner;      // nearest sample to each sample's mirror image
  std::vector<double> distance;  // from the mirror image to it
  std::vector<double> cosine;    // of the mirrored normal with the partner's
};

MirrorPairs mirrorPairs(const MatrixX3d& X, const MatrixX3d& N, const PointIndex& index, const Plane& plane) {
  MatrixX3d Q(X.rows(), 3);
  for (Eigen::Index i = 0; i < X.rows(); ++i) Q.row(i) = plane.reflect(X.row(i).transpose()).transpose();
  MirrorPairs m;
  m.partner = index.nearest(Q, &m.distance);
  m.cosine.resize(m.partner.size());
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const Vec3 n = N.row(i).transpose();
    const Vec3 mirrored = n - 2.0 * plane.normal.dot(n) * plane.normal;
    m.cosine[static_cast<size_t>(i)] = mirrored.dot(N.row(m.partner[static_cast<size_t>(i)]).transpose());
  }
  return m;
}

double mirrorCost(const MatrixX3d& X, const MatrixX3d& N, const PointIndex& index, const Plane& plane, double radius,
                  double kept) {
  const MirrorPairs m = mirrorPairs(X, N, index, plane);
  std::vector<double> c(m.partner.size());
  for (size_t i = 0; i < c.size(); ++i) c[i] = m.distance[i] / radius + 0.5 * (1.0 - std::clamp(m.cosine[i], -1.0, 1.0));
  return trimmedMean(c, kept);
}

// The plane reflection best carrying the rows of A onto those of B (Umeyama's fit with det -1): its
// normal is the eigenvector of the fitted orthogonal map's symmetric part for the eigenvalue -1, and
// the plane passes through the pairs' midpoints.
Plane fitReflection(const MatrixX3d& A, const MatrixX3d& B) {
  const Vec3 ma = A.colwise().mean().transpose();
  const Vec3 mb = B.colwise().mean().transpose();
  const Mat3 S = (B.rowwise() - mb.transpose()).transpose() * (A.rowwise() - ma.transpose());
  const Eigen::JacobiSVD<Mat3> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 E = Mat3::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() > 0) E(2, 2) = -1.0;
  const Mat3 R = svd.matrixU() * E * svd.matrixV().transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (R + R.transpose()));
  Plane p;
  p.normal = eig.eigenvectors().col(0).normalized();
  p.offset = (0.5 * (A + B) * p.normal).mean();
  return p;
}

Plane refineReflection(const MatrixX3d& X, const MatrixX3d& N, const PointIndex& index, Plane plane, const SymmetryOptions& o,
                       double radius) {
  for (int it = 0; it < o.iterations; ++it) {
    const MirrorPairs m = mirrorPairs(X, N, index, plane);
    std::vector<double> near;
    for (size_t i = 0; i < m.partner.size(); ++i)
      if (m.cosine[i] > 0.5) near.push_back(m.distance[i]);
    if (near.size() < 20) break;
    const double limit = quantile(near, o.kept);
    std::vector<int> from, to;
    for (size_t i = 0; i < m.partner.size(); ++i)
      if (m.cosine[i] > 0.5 && m.distance[i] <= limit) {
        from.push_back(static_cast<int>(i));
        to.push_back(m.partner[i]);
      }
    Plane next = fitReflection(rowsOf(X, from), rowsOf(X, to));
    if (next.normal.dot(plane.normal) < 0) {
      next.normal = -next.normal;
      next.offset = -next.offset;
    }
    const bool done = next.normal.dot(plane.normal) > 1.0 - 1e-9 && std::abs(next.offset - plane.offset) < 1e-6 * radius;
    plane = next;
    if (done) break;
  }
  return plane;
}

// The first `n` rows of `points` under `pose`.
MatrixX3d posedRows(const MatrixX3d& points, Eigen::Index n, const Similarity& pose) {
  MatrixX3d Y = (points.topRows(n) * (pose.scale * pose.rotation).transpose()).rowwise() + pose.translation.transpose();
  return Y;
}

// Trimmed similarity ICP of the first `samples` template samples onto the target's. The target's index
// searches on one thread: the starts run in parallel.
Similarity icp(const HeadCloud& templ, const HeadCloud& target, Similarity pose, int samples, int iterations) {
  const auto n = static_cast<Eigen::Index>(std::min<Eigen::Index>(samples, templ.samples.points.rows()));
  std::vector<double> d;
  std::vector<char> ok(static_cast<size_t>(n));
  for (int it = 0; it < iterations; ++it) {
    const std::vector<int> j = target.index->nearest(posedRows(templ.samples.points, n, pose), &d);
    const MatrixX3d turned = templ.samples.normals.topRows(n) * pose.rotation.transpose();
    std::vector<double> kept;
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto u = static_cast<size_t>(i);
      const double c = turned.row(i).dot(target.samples.normals.row(j[u]));
      ok[u] = c > 0.5 && target.nearBoundary[static_cast<size_t>(j[u])] == 0 ? 1 : 0;
      if (ok[u]) kept.push_back(d[u]);
    }
    if (kept.size() < 10) break;
    const double limit = 2.5 * quantile(kept, 0.5);
    std::vector<int> from, to;
    Eigen::VectorXd w(n);
    int m = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto u = static_cast<size_t>(i);
      if (!ok[u] || d[u] > limit) continue;
      from.push_back(static_cast<int>(i));
      to.push_back(j[u]);
      w(m++) = templ.weights(i);
    }
    if (m < 10) break;
    const Similarity next = weightedSimilarity(rowsOf(templ.samples.points, from), rowsOf(target.samples.points, to), w.head(m));
    if (!(next.scale > 0.0) || !next.translation.allFinite()) break;
    const double change = std::abs(next.scale / pose.scale - 1.0) + (next.rotation - pose.rotation).norm() +
                          (next.translation - pose.translation).norm() / (pose.scale * templ.radius);
    pose = next;
    if (change < 1e-5) break;
  }
  return pose;
}

// A frame whose first column is `normal` (right-handed).
Mat3 frameAbout(const Vec3& normal) {
  Vec3 a = normal.cross(Vec3(0.577, 0.577, 0.577));
  if (a.norm() < 1e-6) a = normal.cross(Vec3::UnitX());
  a.normalize();
  Mat3 F;
  F.col(0) = normal;
  F.col(1) = a;
  F.col(2) = normal.cross(a);
  return F;
}

std::vector<Similarity> starts(const HeadCloud& templ, const Plane& templatePlane, const HeadCloud& target,
                               const Plane& targetPlane, const PoseOptions& o) {
  const Mat3 templateFrame = frameAbout(templatePlane.normal);
  const Vec3 templateAnchor =
      templ.centroid - (templatePlane.normal.dot(templ.centroid) - templatePlane.offset) * templatePlane.normal;
  const Vec3 targetAnchor = target.centroid - (targetPlane.normal.dot(target.centroid) - targetPlane.offset) * targetPlane.normal;
  const double s0 = target.radius / templ.radius;
  std::vector<Similarity> out;
  for (const double side : {1.0, -1.0}) {
    const Mat3 F = frameAbout(side * targetPlane.normal);
    for (int k = 0; k < o.angles; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / o.angles;
      Mat3 turned = F;
      turned.col(1) = std::cos(angle) * F.col(1) + std::sin(angle) * F.col(2);
      turned.col(2) = F.col(0).cross(turned.col(1));
      for (const double scale : o.scales) {
        Similarity s;
        s.rotation = turned * templateFrame.transpose();
        s.scale = s0 * scale;
        s.translation = targetAnchor - s.scale * (s.rotation * templateAnchor);
        out.push_back(s);
      }
    }
  }
  return out;
}

bool distinct(const Similarity& a, const std::vector<PoseCandidate>& kept, double rotation, double scale) {
  return std::all_of(kept.begin(), kept.end(), [&](const PoseCandidate& k) {
    return (a.rotation - k.pose.rotation).norm() > rotation || std::abs(a.scale / k.pose.scale - 1.0) > scale;
  });
}

}  // namespace

std::vector<std::pair<int, int>> openEdges(const MatrixX3i& T) {
  std::unordered_map<std::uint64_t, int> count;
  count.reserve(static_cast<size_t>(T.rows()) * 3);
  const auto key = [](int a, int b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
  };
  for (Eigen::Index f = 0; f < T.rows(); ++f)
    for (int k = 0; k < 3; ++k) ++count[key(T(f, k), T(f, (k + 1) % 3))];
  std::vector<std::pair<int, int>> out;
  for (const auto& [k, c] : count)
    if (c == 1) out.emplace_back(static_cast<int>(k >> 32), static_cast<int>(k & 0xffffffffU));
  std::sort(out.begin(), out.end());  // the map's order is not fixed: keep the result deterministic
  return out;
}

MatrixX3d pointsAlong(const MatrixX3d& V, const std::vector<std::pair<int, int>>& edges) {
  constexpr int kPerEdge = 5;
  MatrixX3d out(static_cast<Eigen::Index>(edges.size()) * kPerEdge, 3);
  for (size_t e = 0; e < edges.size(); ++e)
    for (int k = 0; k < kPerEdge; ++k) {
      const double t = k / static_cast<double>(kPerEdge - 1);
      out.row(static_cast<Eigen::Index>(e) * kPerEdge + k) = (1.0 - t) * V.row(edges[e].first) + t * V.row(edges[e].second);
    }
  return out;
}

SurfaceSamples sampleSurface(const MatrixX3d& V, const MatrixX3i& T, int count, Rng& rng) {
  if (count < 1) throw InvalidInput("surface samples: the count must be at least 1");
  std::vector<double> cumulative(static_cast<size_t>(T.rows()));
  MatrixX3d faceNormal(T.rows(), 3);
  double total = 0.0;
  for (Eigen::Index f = 0; f < T.rows(); ++f) {
    const Vec3 a = V.row(T(f, 0)), b = V.row(T(f, 1)), c = V.row(T(f, 2));
    const Vec3 n = (b - a).cross(c - a);
    const double area = 0.5 * n.norm();
    faceNormal.row(f) = (area > 0.0 ? Vec3(n.normalized()) : Vec3(Vec3::Zero())).transpose();
    total += std::isfinite(area) ? area : 0.0;
    cumulative[static_cast<size_t>(f)] = total;
  }
  if (!(total > 0.0) || !std::isfinite(total)) throw InvalidInput("the mesh's triangles have no area");
  SurfaceSamples s;
  s.area = total;
  s.points.resize(count, 3);
  s.normals.resize(count, 3);
  s.triangles.resize(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double pick = rng.uniform() * total;
    auto f = static_cast<Eigen::Index>(std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
    f = std::min<Eigen::Index>(f, T.rows() - 1);
    const double r1 = std::sqrt(rng.uniform());
    const double r2 = rng.uniform();
    const Vec3 p = (1.0 - r1) * V.row(T(f, 0)).transpose() + r1 * (1.0 - r2) * V.row(T(f, 1)).transpose() +
                   r1 * r2 * V.row(T(f, 2)).transpose();
    s.points.row(i) = p.transpose();
    s.normals.row(i) = faceNormal.row(f);
    s.triangles[static_cast<size_t>(i)] = static_cast<int>(f);
  }
  const Vec3 c = s.points.colwise().mean().transpose();
  if (((s.points.rowwise() - c.transpose()).array() * s.normals.array()).sum() < 0.0) s.normals = -s.normals;
  return s;
}

SymmetryPlane findSymmetryPlane(const SurfaceSamples& samples, const SymmetryOptions& options, Progress* progress) {
  if (samples.points.rows() < 20) throw InvalidInput("symmetry plane: fewer than 20 samples");
  const Vec3 c = samples.points.colwise().mean().transpose();
  const MatrixX3d X = samples.points.rowwise() - c.transpose();
  const double radius = std::sqrt(X.rowwise().squaredNorm().mean());
  if (!(radius > 0.0)) throw InvalidInput("symmetry plane: the samples are all at one point");
  const PointIndex index(X);
  std::vector<Vec3> directions = hemisphere(options.directions);
  const Eigen::SelfAdjointEigenSolver<Mat3> pca(X.transpose() * X);
  for (int k = 0; k < 3; ++k) directions.emplace_back(pca.eigenvectors().col(k));
  std::vector<std::pair<double, int>> costs;
  for (size_t k = 0; k < directions.size(); ++k) {
    if (k % 16 == 0)
      checkpoint(progress, 0.6 * static_cast<double>(k) / static_cast<double>(directions.size()), "finding the mirror plane");
    costs.emplace_back(mirrorCost(X, samples.normals, index, Plane{directions[k], 0.0}, radius, options.kept),
                       static_cast<int>(k));
  }
  std::sort(costs.begin(), costs.end());
  std::vector<Vec3> picked;
  for (const auto& [cost, k] : costs) {
    const Vec3& d = directions[static_cast<size_t>(k)];
    if (std::all_of(picked.begin(), picked.end(), [&](const Vec3& p) { return std::abs(p.dot(d)) < 0.9; })) picked.push_back(d);
    if (static_cast<int>(picked.size()) == options.refined) break;
  }
  SymmetryPlane best;
  best.cost = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < picked.size(); ++k) {
    checkpoint(progress, 0.6 + 0.4 * static_cast<double>(k) / static_cast<double>(picked.size()), "finding the mirror plane");
    const Plane p = refineReflection(X, samples.normals, index, Plane{picked[k], 0.0}, options, radius);
    const double cost = mirrorCost(X, samples.normals, index, p, radius, options.kept);
    if (cost < best.cost) best = {p, cost};
  }
  best.plane.offset += c.dot(best.plane.normal);
  return best;
}

Similarity weightedSimilarity(const MatrixX3d& from, const MatrixX3d& to, const Eigen::VectorXd& weights) {
  if (from.rows() != to.rows() || from.rows() != weights.size())
    throw InvalidInput("weighted similarity: different point counts");
  if ((weights.array() < 0.0).any() || !weights.allFinite())
    throw InvalidInput("weighted similarity: negative or non-finite weights");
  const double total = weights.sum();
  if (!(total > 0.0)) throw InvalidInput("weighted similarity: the weights add up to zero");
  const Vec3 mf = (from.transpose() * weights) / total;
  const Vec3 mt = (to.transpose() * weights) / total;
  const MatrixX3d A = from.rowwise() - mf.transpose();
  const MatrixX3d B = to.rowwise() - mt.transpose();
  const Mat3 cov = (B.transpose() * weights.asDiagonal() * A) / total;
  const Eigen::JacobiSVD<Mat3> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Vec3 sign = Vec3::Ones();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) sign(2) = -1.0;
  Similarity s;
  s.rotation = svd.matrixU() * sign.asDiagonal() * svd.matrixV().transpose();
  const double variance = (A.rowwise().squaredNorm().transpose() * weights)(0) / total;
  s.scale = variance > 0.0 ? svd.singularValues().dot(sign) / variance : 1.0;
  s.translation = mt - s.scale * (s.rotation * mf);
  return s;
}

HeadCloud makeHeadCloud(const MatrixX3d& V, const MatrixX3i& T, int count, Rng& rng) {
  HeadCloud h;
  h.samples = sampleSurface(V, T, count, rng);
  h.weights = Eigen::VectorXd::Ones(count);
  h.centroid = h.samples.points.colwise().mean().transpose();
  h.radius = std::sqrt((h.samples.points.rowwise() - h.centroid.transpose()).rowwise().squaredNorm().mean());
  h.index = std::make_shared<PointIndex>(h.samples.points, PointIndexOptions{12, 1});  // searched by parallel callers
  h.nearBoundary.assign(static_cast<size_t>(count), 0);
  const auto open = openEdges(T);
  if (open.empty()) return h;
  const double spacing = std::sqrt(h.samples.area / count);
  std::vector<double> d;
  (void)PointIndex(pointsAlong(V, open)).nearest(h.samples.points, &d);
  for (int i = 0; i < count; ++i) h.nearBoundary[static_cast<size_t>(i)] = d[static_cast<size_t>(i)] < 1.5 * spacing ? 1 : 0;
  return h;
}

double poseScore(const HeadCloud& templ, double faceSize, const HeadCloud& target, const Similarity& pose, int templateSamples,
                 int targetSamples) {
  const Eigen::Index nt =
      templateSamples > 0 ? std::min<Eigen::Index>(templateSamples, templ.samples.points.rows()) : templ.samples.points.rows();
  const Eigen::Index ng =
      targetSamples > 0 ? std::min<Eigen::Index>(targetSamples, target.samples.points.rows()) : target.samples.points.rows();
  const double sigma = 0.25 * faceSize * pose.scale;
  const auto gauss = [sigma](double d) { return std::exp(-(d / sigma) * (d / sigma)); };
  std::vector<double> d;
  const std::vector<int> fj = target.index->nearest(posedRows(templ.samples.points, nt, pose), &d);
  const MatrixX3d turned = templ.samples.normals * pose.rotation.transpose();
  double fwd = 0.0;
  for (Eigen::Index i = 0; i < nt; ++i) {
    const auto j = static_cast<size_t>(fj[static_cast<size_t>(i)]);
    const double c = turned.row(i).dot(target.samples.normals.row(static_cast<Eigen::Index>(j)));
    if (!target.nearBoundary[j]) fwd += templ.weights(i) * gauss(d[static_cast<size_t>(i)]) * std::max(0.0, c);
  }
  const double fwdWeight = templ.weights.head(nt).sum();
  // The target's samples in the template's frame, against the template's index.
  Similarity back;
  back.rotation = pose.rotation.transpose();
  back.scale = 1.0 / pose.scale;
  back.translation = -(back.scale * (back.rotation * pose.translation));
  const std::vector<int> bj = templ.index->nearest(posedRows(target.samples.points, ng, back), &d);
  double bwd = 0.0;
  int counted = 0;
  for (Eigen::Index i = 0; i < ng; ++i) {
    if (target.nearBoundary[static_cast<size_t>(i)]) continue;
    const double c = turned.row(bj[static_cast<size_t>(i)]).dot(target.samples.normals.row(i));
    bwd += gauss(pose.scale * d[static_cast<size_t>(i)]) * std::max(0.0, c);
    ++counted;
  }
  if (fwdWeight <= 0.0 || counted == 0) return 0.0;
  return std::sqrt((fwd / fwdWeight) * (bwd / counted));
}

std::vector<PoseCandidate> alignHeads(const HeadCloud& templ, const Plane& templatePlane, double faceSize,
                                      const HeadCloud& target, const Plane& targetPlane, const PoseOptions& options,
                                      Progress* progress) {
  const std::vector<Similarity> begin = starts(templ, templatePlane, target, targetPlane, options);
  std::vector<PoseCandidate> first(begin.size());
  const auto count = static_cast<std::ptrdiff_t>(begin.size());
  constexpr std::ptrdiff_t kChunk = 16;  // starts between two checkpoints
  for (std::ptrdiff_t lo = 0; lo < count; lo += kChunk) {
    checkpoint(progress, 0.7 * static_cast<double>(lo) / static_cast<double>(count), "finding the head's pose");
    const std::ptrdiff_t hi = std::min(count, lo + kChunk);
    parallelFor(static_cast<int>(hi - lo), 1, [&](int from, int to) {
      for (std::ptrdiff_t k = lo + from; k < lo + to; ++k) {
        const auto u = static_cast<size_t>(k);
        first[u].pose = icp(templ, target, begin[u], options.coarseSamples, options.coarseIterations);
        first[u].score = poseScore(templ, faceSize, target, first[u].pose, options.coarseSamples, 4 * options.coarseSamples);
      }
    });
  }
  std::stable_sort(first.begin(), first.end(), [](const PoseCandidate& a, const PoseCandidate& b) { return a.score > b.score; });
  std::vector<PoseCandidate> kept;
  for (const PoseCandidate& s : first) {
    if (distinct(s.pose, kept, 0.3, std::numeric_limits<double>::infinity())) kept.push_back(s);
    if (static_cast<int>(kept.size()) == options.kept) break;
  }
  const auto n = static_cast<std::ptrdiff_t>(kept.size());
  checkpoint(progress, 0.7, "finding the head's pose");
  parallelFor(static_cast<int>(n), 1, [&](int from, int to) {
    for (std::ptrdiff_t k = from; k < to; ++k) {
      auto& s = kept[static_cast<size_t>(k)];
      s.pose = icp(templ, target, s.pose, static_cast<int>(templ.samples.points.rows()), options.iterations);
      s.score = poseScore(templ, faceSize, target, s.pose);
    }
  });
  checkpoint(progress, 1.0, "finding the head's pose");
  std::stable_sort(kept.begin(), kept.end(), [](const PoseCandidate& a, const PoseCandidate& b) { return a.score > b.score; });
  std::vector<PoseCandidate> out;
  for (const PoseCandidate& s : kept)
    if (distinct(s.pose, out, 0.1, 0.05)) out.push_back(s);
  return out;
}

}  // namespace mien
