#pragma once
/// \file
/// Expressions on the target's own topology (beyond the seed, which copies onto the fitted template):
/// each target vertex reads the fitted template's offsets at its place on the fitted surface.
/// Method, choices and figures: docs/transfer.md ("The method, step by step", step 8).

#include "core/base/progress.h"
#include "core/mesh/polygons.h"
#include "core/spatial/triangle_index.h"
#include "core/transfer/fit.h"
#include "core/transfer/openings.h"

#include <memory>
#include <string>
#include <vector>

namespace mien {

struct ReadoutOptions {
  double coverNear = 0.01;  ///< full motion within this distance of the fitted surface, fraction of the target diagonal
  double coverFar = 0.04;   ///< no motion beyond this one
  bool openings = true;     ///< find the eyes and the mouth on both meshes (for the seal, the sides, the self-check)
  /// Never read a triangle lying wholly on the other side of an opening. Off by default: it made the
  /// read-out a little worse on the evaluation of docs/transfer.md.
  bool keepSides = false;
  double openingReach = 0.6;    ///< how far the sides reach, in openings' widths (openings.h)
  bool wholeComponents = true;  ///< read every triangle of the placed components; false: the fit mask's only
  bool seal = true;             ///< lids and lips of a target opening meet instead of passing through each other
  /// Facing: a closest point whose fitted normal makes a cosine below `facingCos` with the target
  /// vertex's normal faces the other way, and the vertex reads the nearest fitted triangle facing its
  /// way instead. -0.3: more than 107 degrees apart, as the two lips of a closed mouth (docs/transfer.md).
  bool facing = true;
  double facingCos = -0.3;
  /// A separate part's motion within this share of a rigid one is taken as rigid (0: the rest is always read).
  double rigidTolerance = 0.0;
};

/// Per opening: found on both meshes, and how many target vertices it kept to their side.
struct ReadoutOpening {
  std::string name;
  bool onTemplate = false, onTarget = false;
  bool targetLoop = false;    ///< the target has a boundary loop there (an open eye or mouth)
  bool templateLoop = false;  ///< the template has one
  int targetVertices = 0;     ///< target vertices given a side
  int keptToSide = 0;         ///< of them, vertices whose closest point lay on the other side
  std::string note;           ///< why it is not paired (a missing landmark), else empty
};

/// Reads fitted-template offsets onto the target's own vertices. Built once per fit, applied per expression.
class TargetReadout {
 public:
  /// \param targetF the target's polygons (empty: no facing test, no openings, no separate parts)
  /// \throws InvalidInput for bad options or a fit without triangles; Cancelled
  TargetReadout(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& targetV, const PolygonList& targetF = {},
                const ReadoutOptions& options = {}, Progress* progress = nullptr);
  /// \#W by 3 target offsets from \#V by 3 fitted-template offsets.
  [[nodiscard]] MatrixX3d apply(const MatrixX3d& fittedDeltas) const;

  /// Target vertices that get full motion (within coverNear of the fitted surface).
  [[nodiscard]] int coveredVertices() const { return m_covered; }
  /// Target vertices that read a facing triangle other than their closest one.
  [[nodiscard]] int redirectedVertices() const { return m_redirected; }
  /// Separate target parts that follow a template part, and those without one.
  [[nodiscard]] int followingParts() const { return static_cast<int>(m_parts.size()); }
  [[nodiscard]] int unmatchedParts() const { return m_unmatched; }
  [[nodiscard]] const std::vector<ReadoutOpening>& openings() const { return m_openings; }
  /// The openings found on the target and on the fitted template (sides per vertex).
  [[nodiscard]] const OpeningMap& targetOpenings() const { return m_targetOpenings; }
  [[nodiscard]] const OpeningMap& templateOpenings() const { return m_templateOpenings; }

 private:
  struct Part {
    std::vector<int> templateRows;     // the template part's vertices
    std::vector<int> targetRows;       // the target component's vertices
    MatrixX3i triangles;               // the template part's triangles
    std::vector<SurfacePoint> points;  // per target row, on `triangles`
  };
  void findParts(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& targetV, const PolygonList& targetF,
                 double near, Progress* progress);
  struct SideIndex;  // the read surface near an opening for one side
  struct Facing;     // what the facing test needs
  void readSurface(const FitResult& fit, const PolygonList& templateF);
  void sideIndexes(const FitResult& fit, int a, const Opening& o, std::vector<SideIndex>& out) const;
  void pairOpenings(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& targetV, const PolygonList& targetF,
                    std::vector<int>& pairedOpening, std::vector<std::vector<SideIndex>>& sides, Progress* progress);
  [[nodiscard]] bool acrossOpening(Eigen::Index f, int a, OpeningSide s) const;
  [[nodiscard]] std::unique_ptr<Facing> facing(const FitResult& fit, const MatrixX3d& targetV, const PolygonList& targetF,
                                               Progress* progress) const;
  [[nodiscard]] SurfaceHit facingHit(const FitResult& fit, const Facing& f, const Vec3& q, const Vec3& nrm, int a,
                                     OpeningSide s) const;
  void readVertices(const FitResult& fit, const MatrixX3d& targetV, const PolygonList& targetF,
                    const std::vector<int>& pairedOpening, const std::vector<std::vector<SideIndex>>& sides,
                    std::vector<char>& kept, Progress* progress);
  void buildSeals(const FitResult& fit, const MatrixX3d& targetV);

  ReadoutOptions m_options;
  Eigen::Index m_templateVertices = 0;  // rows the offsets must have
  MatrixX3d m_fitted;                   // the fitted template (for the parts)
  MatrixX3d m_targetV;                  // the target's vertices (for the parts)
  std::vector<Part> m_parts;
  int m_unmatched = 0;
  MatrixX3i m_triangles;               // the triangles read (template vertex ids)
  std::vector<SurfacePoint> m_points;  // per target vertex, on m_triangles
  std::vector<double> m_weight;        // per target vertex, the cover fade
  int m_covered = 0;
  int m_redirected = 0;
  OpeningMap m_targetOpenings, m_templateOpenings;
  std::vector<ReadoutOpening> m_openings;
  // The seal: per target opening with a loop, its margins' rest heights and the vertices a correction
  // spreads to (each with its nearest margin vertices of its side and their weights).
  struct Seal {
    int opening = -1;                  // into m_targetOpenings
    int templateOpening = -1;          // into m_templateOpenings, when the template has a hole there too
    std::vector<double> restHeight;    // per upper-arc vertex: its height over the lower arc at rest
    std::vector<double> along;         // per upper-arc vertex: its share of the arc's length from corner A
    std::vector<double> templateRest;  // per template upper-arc vertex: its height at rest
    std::vector<double> templateAlong;
    struct Spread {
      int vertex;
      std::vector<std::pair<int, double>> from;  // (arc vertex, weight)
    };
    std::vector<Spread> spread;
  };
  void sealOpenings(MatrixX3d& out, const MatrixX3d& fittedDeltas) const;
  std::vector<Seal> m_seals;
  Vec3 m_up = Vec3::UnitY();
};

}  // namespace mien
