#include "core/rig/fit_bones.h"

#include "core/base/errors.h"
#include "core/rig/skinning.h"

#include <Eigen/Dense>

#include <cmath>

namespace mien {

namespace {

using Pose = std::pair<std::vector<Mat3>, std::vector<Vec3>>;  // per joint: skinning rotation and translation

// The least-squares problems of one shape: its skinned mesh, weights and target positions.
struct PoseFit {
  const MeshPart& mesh;
  const SkinWeights& w;
  const MatrixX3d target;
  const int n, b;

  [[nodiscard]] double weightOf(int k) const { return static_cast<double>(w.weights[static_cast<size_t>(k)]); }
  // The first row of joint j's block in the affine system (four rows a joint).
  [[nodiscard]] static Eigen::Index block(int j) { return 4 * static_cast<Eigen::Index>(j); }

  // Translations with the rotations fixed: Σ_v |Σ_j w (R_j x + t_j) - y|² over t, a b-by-b system.
  [[nodiscard]] Pose translations(std::vector<Mat3> rotation, double lambda) const {
    Eigen::MatrixXd M = Eigen::MatrixXd::Identity(b, b) * lambda;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(b, 3);
    for (int v = 0; v < n; ++v) {
      const Vec3 x = mesh.positions.row(v).transpose();
      const int begin = w.offsets[static_cast<size_t>(v)], end = w.offsets[static_cast<size_t>(v) + 1];
      Vec3 rotated = Vec3::Zero();
      for (int k = begin; k < end; ++k)
        rotated += weightOf(k) * (rotation[static_cast<size_t>(w.joints[static_cast<size_t>(k)])] * x);
      const Vec3 residual = target.row(v).transpose() - rotated;
      for (int k = begin; k < end; ++k) {
        const int j = w.joints[static_cast<size_t>(k)];
        rhs.row(j) += weightOf(k) * residual.transpose();
        for (int l = begin; l < end; ++l) M(j, w.joints[static_cast<size_t>(l)]) += weightOf(k) * weightOf(l);
      }
    }
    const Eigen::MatrixXd t = M.ldlt().solve(rhs);
    std::vector<Vec3> out(static_cast<size_t>(b), Vec3::Zero());
    if (t.allFinite())
      for (int j = 0; j < b; ++j) out[static_cast<size_t>(j)] = t.row(j).transpose();
    return Pose{std::move(rotation), std::move(out)};
  }

  // Affine skinning transforms by least squares (pulled toward the identity with weight lambda), each
  // projected to its nearest rotation, then the translations again.
  [[nodiscard]] Pose rigidFromAffine(double lambda) const {
    Eigen::MatrixXd N = Eigen::MatrixXd::Zero(block(b), block(b));
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(block(b), 3);
    for (int v = 0; v < n; ++v) {
      const Eigen::Vector4d h(mesh.positions(v, 0), mesh.positions(v, 1), mesh.positions(v, 2), 1.0);
      const int begin = w.offsets[static_cast<size_t>(v)], end = w.offsets[static_cast<size_t>(v) + 1];
      for (int k = begin; k < end; ++k) {
        const int j = w.joints[static_cast<size_t>(k)];
        R.middleRows(block(j), 4) += weightOf(k) * h * target.row(v);
        for (int l = begin; l < end; ++l)
          N.block(block(j), block(w.joints[static_cast<size_t>(l)]), 4, 4) += weightOf(k) * weightOf(l) * h * h.transpose();
      }
    }
    for (int j = 0; j < b; ++j) {
      N.block(block(j), block(j), 4, 4).diagonal().array() += lambda;
      R.block(block(j), 0, 3, 3) += lambda * Eigen::Matrix3d::Identity();
    }
    const Eigen::MatrixXd X = N.ldlt().solve(R);
    std::vector<Mat3> rotation(static_cast<size_t>(b), Mat3::Identity());
    if (!X.allFinite()) return translations(rotation, lambda);
    for (int j = 0; j < b; ++j) {
      const Mat3 a = X.block(block(j), 0, 3, 3).transpose();
      const Eigen::JacobiSVD<Mat3> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Mat3 u = svd.matrixU();
      if ((u * svd.matrixV().transpose()).determinant() < 0) u.col(2) = -u.col(2);
      rotation[static_cast<size_t>(j)] = u * svd.matrixV().transpose();
    }
    return translations(rotation, lambda);
  }

  [[nodiscard]] double error(const Pose& p) const {
    double e = 0.0;
    for (int v = 0; v < n; ++v) {
      const Vec3 x = mesh.positions.row(v).transpose();
      Vec3 y = Vec3::Zero();
      for (int k = w.offsets[static_cast<size_t>(v)]; k < w.offsets[static_cast<size_t>(v) + 1]; ++k) {
        const auto j = static_cast<size_t>(w.joints[static_cast<size_t>(k)]);
        y += weightOf(k) * (p.first[j] * x + p.second[j]);
      }
      e += (y - target.row(v).transpose()).squaredNorm();
    }
    return e;
  }
};

// Skinning transforms -> posed globals -> locals under the bind hierarchy, kept a pure rotation and
// translation (bind scale is 1 in Mien's rigs).
std::vector<Affine3> localPose(const Skeleton& skeleton, const Pose& pose) {
  const auto b = static_cast<int>(skeleton.joints.size());
  const std::vector<Affine3> bind = skeleton.globalBind();
  std::vector<Affine3> global(static_cast<size_t>(b));
  for (int j = 0; j < b; ++j) {
    Affine3 s = Affine3::Identity();
    s.linear() = pose.first[static_cast<size_t>(j)];
    s.translation() = pose.second[static_cast<size_t>(j)];
    global[static_cast<size_t>(j)] = s * bind[static_cast<size_t>(j)];
  }
  std::vector<Affine3> local(static_cast<size_t>(b));
  for (int j = 0; j < b; ++j) {
    const int p = skeleton.joints[static_cast<size_t>(j)].parent;
    Affine3 l = p >= 0 ? Affine3(global[static_cast<size_t>(p)].inverse() * global[static_cast<size_t>(j)])
                       : global[static_cast<size_t>(j)];
    Vec3 t;
    Quat q;
    Vec3 sc;
    decomposeTransform(l, t, q, sc);
    Affine3 clean = Affine3::Identity();
    clean.translate(t);
    clean.rotate(q.normalized());
    local[static_cast<size_t>(j)] = clean;
  }
  return local;
}

}  // namespace

BoneFitResult fitBonesToShape(const MeshPart& mesh, const Skeleton& skeleton, const MatrixX3d& deltas,
                              const BoneFitOptions& options) {
  const int n = mesh.vertexCount();
  const auto b = static_cast<int>(skeleton.joints.size());
  const SkinWeights& w = mesh.skin;
  if (w.empty() || static_cast<int>(w.offsets.size()) != n + 1) throw InvalidInput("bone fit: the mesh has no skin weights");
  if (deltas.rows() != n) throw InvalidInput("bone fit: one offset per vertex is needed");
  if (!deltas.allFinite()) throw InvalidInput("bone fit: the offsets are not all finite");
  if (b == 0) throw InvalidInput("bone fit: the skeleton has no joints");
  for (int j : w.joints)
    if (j < 0 || j >= b) throw InvalidInput("bone fit: a weight names a joint out of range");
  const PoseFit fit{mesh, w, mesh.positions + deltas, n, b};
  double weightSum = 0.0;
  for (float x : w.weights) weightSum += x;
  const double scale = (weightSum > 0 ? weightSum / b : 1.0) * (mesh.positions.rowwise().squaredNorm().mean() + 1.0);
  // Candidates, the best kept: no motion, translations only, and rigid-from-affine at two pulls
  // (a weak one recovers poses the rig itself can make exactly; a stronger one keeps joints with few
  // vertices from turning wildly on shapes bones cannot make).
  Pose best{std::vector<Mat3>(static_cast<size_t>(b), Mat3::Identity()), std::vector<Vec3>(static_cast<size_t>(b), Vec3::Zero())};
  double bestError = fit.error(best);
  for (Pose candidate :
       {fit.translations(best.first, options.identityWeight * scale), fit.rigidFromAffine(options.identityWeight * scale),
        fit.rigidFromAffine(options.strongIdentityWeight * scale)}) {
    const double e = fit.error(candidate);
    if (e < bestError) {
      bestError = e;
      best = std::move(candidate);
    }
  }
  BoneFitResult r;
  r.local = localPose(skeleton, best);
  const MatrixX3d posed = skinPositions(mesh, skeleton, globalPose(skeleton, r.local));
  const Eigen::VectorXd err = (posed - fit.target).rowwise().norm();
  r.rms = std::sqrt(err.squaredNorm() / std::max(1, n));
  r.maxError = err.size() > 0 ? err.maxCoeff() : 0.0;
  r.motionRms = std::sqrt(deltas.rowwise().squaredNorm().sum() / std::max(1, n));
  return r;
}

}  // namespace mien
