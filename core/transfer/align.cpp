#include "core/transfer/align.h"

#include "core/base/errors.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>

namespace mien {

MatrixX3d Similarity::apply(const MatrixX3d& P) const {
  MatrixX3d out = (P * (scale * rotation).transpose()).eval();
  out.rowwise() += translation.transpose();
  return out;
}

MatrixX3d Similarity::applyToVectors(const MatrixX3d& D) const { return D * (scale * rotation).transpose(); }

AlignResult alignSimilarity(const MatrixX3d& from, const MatrixX3d& to, const AlignOptions& options) {
  if (from.rows() != to.rows()) throw InvalidInput("align: the two landmark lists differ in length");
  if (from.rows() < 3) throw InvalidInput("align: needs at least 3 landmark pairs, got " + std::to_string(from.rows()));
  if (!from.allFinite() || !to.allFinite()) throw InvalidInput("align: a landmark position is NaN or infinite");
  // Points that do not span a plane leave a rotation about their line free.
  auto rank2 = [](const MatrixX3d& P) {
    const MatrixX3d c = P.rowwise() - P.colwise().mean();
    const Eigen::JacobiSVD<MatrixX3d> svd(c);
    const auto s = svd.singularValues();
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
  return r;
}

}  // namespace mien
