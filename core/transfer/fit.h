#pragma once
/// \file
/// Fitting the template to the target: pair landmarks, align, displacement field, fit mask, map,
/// neighbour-order check and refine, with re-fits that rerun only the changed stages.
/// Seed: Lin 2011 §5.4 (the "new mesh representation": the template's topology, the target's shape).
/// Method, choices and figures: docs/transfer.md ("The method, step by step", steps 1-7).

#include "core/base/progress.h"
#include "core/mesh/polygons.h"
#include "core/mesh/scene.h"
#include "core/transfer/align.h"
#include "core/transfer/displacement_field.h"
#include "core/transfer/map_to_target.h"
#include "core/transfer/pair_landmarks.h"
#include "core/transfer/refine.h"

#include <vector>

namespace mien {

struct FitOptions {
  AlignOptions align;
  FieldOptions field;
  MapOptions map;
  RefineOptions refine;
  /// The fitted part, one flag per template vertex; empty: found automatically.
  std::vector<char> mask;
  /// The user's edits of the (automatic or given) mask: template vertices taken out of the fit, and
  /// put into it (painted in the workstation).
  std::vector<int> maskExclude, maskInclude;
  double maskDistance = 0.04;  ///< automatic mask: largest distance to the target, fraction of its bounding-box diagonal
  double maskFacing = 0.3;     ///< automatic mask: least cosine between template and target normals
  /// The seed's "subdivide the target model to make m > n" (Lin 2011 §5.4): the template is mapped onto
  /// the target split at its edges' midpoints until it has more vertices. The result's `map`,
  /// `refine.points`, landmark pairs and `targetVertices` then refer to the split target, whose first
  /// vertices are the target's own.
  bool subdivideTarget = false;
  /// The lid margins and the lip line as contours: each template vertex on one is pinned to the point
  /// at the same place along the target's (openingMargins). Needs the openings' landmarks on both
  /// meshes. Off by default: it closes blinks too far on the evaluation of docs/transfer.md.
  bool margins = false;
  /// When the refined result keeps fold-overs with a field other than the thin-plate one, the fit is run again
  /// with the thin-plate field and the result with fewer fold-overs is kept (`FitResult::fieldFellBack`).
  bool fieldFallback = true;
};

/// The stages of the fit in order; `FitResult::firstRun` names the first one computed (the ones
/// before it were taken from the previous result).
enum class FitStage { Align, Field, Mask, Map, Refine, None };
[[nodiscard]] const char* fitStageName(FitStage stage);

/// Seconds spent per stage (0 for a reused stage).
struct FitTimes {
  double pair = 0, align = 0, field = 0, map = 0, refine = 0, total = 0;
};

struct FitResult {
  PairedLandmarks landmarks;
  AlignResult alignment;   ///< template -> target similarity, landmark RMS
  MatrixX3d aligned;       ///< \#V by 3: the template after the similarity
  MatrixX3d deformed;      ///< \#V by 3: after the displacement field (landmarks on the target's)
  MapResult map;           ///< the deformed template mapped onto the target
  RefineResult refine;     ///< violations before/after, solver
  MatrixX3d fitted;        ///< \#V by 3: the result, template topology, target shape
  std::vector<char> mask;  ///< \#V: the fitted part
  int maskedVertices = 0;
  int rigidComponents = 0;      ///< components carried rigidly
  double targetDiagonal = 0.0;  ///< bounding-box diagonal of the target, the unit of the residuals
  double residualMean = 0.0;    ///< target vertices near the fitted part: mean distance to it (fraction of the diagonal)
  double residualMax = 0.0;     ///< ... and the largest
  FitTimes times;
  FitStage firstRun = FitStage::Align;  ///< stages before this one were reused
  // What the result was computed from, for the re-fit.
  FitOptions options;
  std::vector<Landmark> templateLandmarks, targetLandmarks;
  std::vector<char> baseMask;  ///< the mask before the pins joined it
  Eigen::Index targetVertices = 0;
  int subdivisionLevels = 0;                ///< times the target was split (options.subdivideTarget)
  int marginPins = 0;                       ///< template vertices pinned along the lid margins and lip lines
  std::vector<std::string> marginsMissing;  ///< margins found on one mesh only ("eye_L upper")
  /// The result is the thin-plate field's (options.fieldFallback): the field asked for left more fold-overs.
  bool fieldFellBack = false;
  int fieldFallbackFolds = 0;  ///< ... how many the field asked for left
};

/// The fan triangles of `faces` whose three corners are in `mask` (\#V flags; empty: all), \#T' by 3.
[[nodiscard]] MatrixX3i fittedTriangles(const PolygonList& faces, const std::vector<char>& mask);

/// \param templateV \#V by 3, templateF its polygons, templateLandmarks on it; likewise the target
/// \param previous a fit of the same template and target meshes (the caller's to guarantee; vertex
///        counts are checked), whose unchanged stages are reused; null: everything is computed
/// \throws InvalidInput for fewer than 3 (thin-plate: 4) paired landmarks or inconsistent input;
///         SolverFailure; Cancelled (nothing is changed: the inputs are values)
FitResult fitTemplate(const MatrixX3d& templateV, const PolygonList& templateF, const std::vector<Landmark>& templateLandmarks,
                      const MatrixX3d& targetV, const PolygonList& targetF, const std::vector<Landmark>& targetLandmarks,
                      const FitOptions& options = {}, Progress* progress = nullptr, const FitResult* previous = nullptr);

}  // namespace mien
