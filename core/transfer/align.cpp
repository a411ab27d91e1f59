#include "core/transfer/align.h"

#include "core/base/errors.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <cstdio>

namespace mien {

MatrixX3d Similarity::apply(const MatrixX3d& P) const {
  MatrixX3d out = (P * (scale * rotation).transpose()).eval();
  out.rowwise() += translation.transpose();
  return out;
}

MatrixX3d Similarity::applyToVectors(const MatrixX3d& D) const { return D * (scale * rotation).transpose(); }

std::string alignmentProblem(const AlignResult& a, double targetDiagonal) {
  const auto percent = [&](double d) {
    const double p = targetDiagonal > 0.0 ? 100.0 * d / targetDiagonal : 0.0;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f %%", p);
    return std::string(buf);
  };
  if (a.mirrored)
    return "the landmarks fit only mirrored (" + percent(a.mirroredRms) + " of the target's size apart mirrored, " +
           percent(a.rms) + " as they are): one head is mirrored, or its left and right landmarks are swapped";
  if (targetDiagonal > 0.0 && a.rms > kAlignmentWarnShare * targetDiagonal)
    return "the landmarks are " + percent(a.rms) + " of the target's size apart after alignment: some are misplaced or " +
           "name other points on the two heads";
  return {};
}

AlignResult alignSimilarity(const MatrixX3d& from, const MatrixX3d& to, const AlignOptions& options) {
  if (from.rows() != to.rows()) throw InvalidInput("align: the two landmark lists differ in length");
  if (from.rows() < 3) throw InvalidInput("align: needs at least 3 landmark pairs, got " + std::to_string(from.rows()));
  if (!from.allFinite() || !to.allFinite()) throw InvalidInput("align: a landmark position is NaN or infinite");
  // Points that do not span a plane leave a rotation about their line free.
  auto rank2 = [](const MatrixX3d& P) {
    const MatrixX3d c = P.rowwise() - P.colwise().mean();
    const Eigen::JacobiSVD<MatrixX3d> svd(c);
    const auto& s = svd.singularValues();
    return s(0) > 0.0 && s(1) > 1e-9 * s(0);
  };
  if (!rank2(from) || !rank2(to)) throw InvalidInput("align: the landmarks are coincident or on one line");
  const Eigen::Matrix4d T = Eigen::umeyama(from.transpose(), to.transpose(), options.allowScale);
  AlignResult r;
  const Mat3 sr = T.topLeftCorner<3, 3>();
  r.transform.scale = std::cbrt(sr.determinant());
  r.transform.rotation = sr / r.transform.scale;
  r.transform.translation = T.topRightCorner<3, 1>();
  double sum = 0.0;
  for (Eigen::Index i = 0; i < from.rows(); ++i) {
    const double d = (r.transform.apply(Vec3(from.row(i).transpose())) - to.row(i).transpose()).norm();
    r.residuals.push_back(d);
    sum += d * d;
  }
  r.rms = std::sqrt(sum / static_cast<double>(from.rows()));
  // The same for the mirror image: a reflection is outside what a similarity can do.
  MatrixX3d mirror = from;
  mirror.col(0) *= -1.0;
  const Eigen::Matrix4d M = Eigen::umeyama(mirror.transpose(), to.transpose(), options.allowScale);
  double mirrorSum = 0.0;
  for (Eigen::Index i = 0; i < mirror.rows(); ++i)
    mirrorSum +=
        (M.topLeftCorner<3, 3>() * mirror.row(i).transpose() + M.topRightCorner<3, 1>() - to.row(i).transpose()).squaredNorm();
  r.mirroredRms = std::sqrt(mirrorSum / static_cast<double>(from.rows()));
  const double spread = std::sqrt((to.rowwise() - to.colwise().mean()).rowwise().squaredNorm().mean());
  r.mirrored = r.mirroredRms < 0.5 * r.rms && r.rms > 1e-6 * spread;
  return r;
}

}  // namespace mien
