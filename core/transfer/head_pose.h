#pragma once
/// \file
/// A head's pose without landmarks: its mirror plane, and the similarity that lays a template head on
/// it, searched from many starts about that plane.
/// Method, choices and figures: docs/landmarks.md ("Automatic landmarks", steps 1 and 2).
#include "core/base/progress.h"
#include "core/base/rng.h"
#include "core/base/types.h"
#include "core/spatial/point_index.h"
#include "core/transfer/align.h"

#include <memory>
#include <utility>
#include <vector>

namespace mien {

/// Points spread over a surface by area, with the normals of their triangles.
struct SurfaceSamples {
  MatrixX3d points;
  MatrixX3d normals;           ///< unit, outwards
  std::vector<int> triangles;  ///< the triangle each point lies on
  double area = 0.0;           ///< of the whole surface sampled
};

/// `count` area-weighted random points on the triangles `T` of `V`. The normals are turned outwards
/// when the winding points into the head (the points' offsets from their centroid point against them
/// on the whole). \throws InvalidInput when the triangles have no area or count < 1
SurfaceSamples sampleSurface(const MatrixX3d& V, const MatrixX3i& T, int count, Rng& rng);

/// The open edges of the triangles `T` (used by one triangle), sorted, as pairs of vertex ids.
std::vector<std::pair<int, int>> openEdges(const MatrixX3i& T);
/// Five points along each edge (its ends included), for the distance to a mesh's open boundary.
MatrixX3d pointsAlong(const MatrixX3d& V, const std::vector<std::pair<int, int>>& edges);

/// The plane normal · x = offset (unit normal).
struct Plane {
  Vec3 normal = Vec3::UnitX();
  double offset = 0.0;
  [[nodiscard]] Vec3 reflect(const Vec3& p) const { return p - 2.0 * (normal.dot(p) - offset) * normal; }
};

struct SymmetryOptions {
  int directions = 200;  ///< plane normals tried (a Fibonacci hemisphere, plus the principal axes)
  int refined = 4;       ///< the best distinct ones refined by reflective ICP
  int iterations = 80;   ///< reflective ICP iterations at most
  double kept = 0.7;     ///< share of the closest pairs that count (the rest: no mirror partner)
};

struct SymmetryPlane {
  Plane plane;
  double cost = 0.0;  ///< mean mirror mismatch of the kept pairs (distance per RMS radius + normal mismatch)
};

/// The mirror plane of a sampled head: a vote over plane normals through the centroid, the best few
/// refined by reflective ICP (each pair a point and the nearest point to its mirror image).
/// \throws InvalidInput for fewer than 20 samples; Cancelled
SymmetryPlane findSymmetryPlane(const SurfaceSamples& samples, const SymmetryOptions& options = {}, Progress* progress = nullptr);

/// The similarity minimising Σ w_i |s R from_i + t - to_i|² (Umeyama 1991 with weights), with a proper
/// rotation. \throws InvalidInput for different sizes, negative weights or a zero total weight
Similarity weightedSimilarity(const MatrixX3d& from, const MatrixX3d& to, const Eigen::VectorXd& weights);

/// A head sampled for the pose search.
struct HeadCloud {
  SurfaceSamples samples;
  Eigen::VectorXd weights;                  ///< per sample: how much it counts
  std::vector<char> nearBoundary;           ///< per sample: next to an open boundary (a pair there is no evidence)
  Vec3 centroid = Vec3::Zero();             ///< of the samples
  double radius = 0.0;                      ///< RMS distance of the samples from the centroid
  std::shared_ptr<const PointIndex> index;  ///< over the sample points; each batch on one thread (callers run in parallel)
};

/// `count` samples of the triangles `T` of `V`, each of weight 1. \throws InvalidInput as sampleSurface
HeadCloud makeHeadCloud(const MatrixX3d& V, const MatrixX3i& T, int count, Rng& rng);

struct PoseOptions {
  int angles = 24;                                       ///< turns about the mirror plane's normal
  std::vector<double> scales{0.45, 0.7, 1.0, 1.5, 2.2};  ///< times the ratio of the heads' radii
  int coarseSamples = 400;                               ///< template samples in the first round
  int coarseIterations = 15;                             ///< ICP iterations of every start
  int kept = 10;                                         ///< distinct starts carried on
  int iterations = 40;                                   ///< ICP iterations of those, on every sample
};

struct PoseCandidate {
  Similarity pose;     ///< template -> target
  double score = 0.0;  ///< 0 (no overlap) to 1: how well each head covers the other
};

/// Template -> target similarities, best first, distinct. Each start takes the template's mirror
/// plane onto the target's (both sides), turned about its normal and scaled; trimmed ICP (pairs with
/// opposed normals, far pairs and target points at an open boundary left out) brings it in.
/// \param faceSize the template's landmark spread (the unit of the score's tolerance)
/// \throws Cancelled
std::vector<PoseCandidate> alignHeads(const HeadCloud& templ, const Plane& templatePlane, double faceSize,
                                      const HeadCloud& target, const Plane& targetPlane, const PoseOptions& options = {},
                                      Progress* progress = nullptr);

/// How well `templ` posed by `pose` and `target` cover each other (the score of alignHeads): the
/// geometric mean of the two sides' weighted means of exp(-(d / σ)²) · max(0, cos), d the distance of a
/// sample to the other head's nearest, σ a quarter of `faceSize` (posed). Only the first
/// `templateSamples` and `targetSamples` samples count (0: all).
double poseScore(const HeadCloud& templ, double faceSize, const HeadCloud& target, const Similarity& pose,
                 int templateSamples = 0, int targetSamples = 0);

}  // namespace mien
