#pragma once
/// \file
/// The copy half of the transfer stage: from a fit (`fitTemplate`) and the template's expressions to
/// the scene that carries them, with a self-check per expression and a clip that plays them. The one
/// pipeline of `mien-cli transfer`, the batch's transfer task and the Transfer panel.
/// Seed: Lin 2011 §5.3-5.4 (expression copying).
/// Method, choices and figures: docs/transfer.md; docs/architecture.md ("How to add a stage").

#include "core/base/progress.h"
#include "core/mesh/scene.h"
#include "core/transfer/fit.h"
#include "core/transfer/self_check.h"
#include "core/transfer/target_readout.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mien {

/// Which mesh gets the expressions: the target's own, or the template fitted to the target.
enum class TransferTopology { Target, Template };
/// How an expression is copied: the seed's local offsets, or deformation transfer.
enum class TransferMethod { Delta, Deformation };

/// The target as it was fitted when that was not the target scene's first mesh as it stands:
/// the first mesh less pieces taken off before the fit.
struct FittedTarget {
  MeshPart mesh;
  /// The target scene's first-mesh vertex of each vertex of `mesh`; the vertices taken off do not move.
  std::vector<int> sceneVertex;
};

struct CopyStageOptions {
  TransferTopology topology = TransferTopology::Target;
  TransferMethod method = TransferMethod::Delta;
  ReadoutOptions readout;  ///< the read-out onto the target's topology
  /// A clip "expressions" that plays the copied shapes in turn from neutral and back (expression_clip.h).
  bool clip = true;
};

struct CopiedExpression {
  std::string name;
  double seconds = 0.0;                   ///< the copy of this expression
  std::optional<SelfCheckFigures> check;  ///< the self-check, on the target's topology only
};

struct CopyStageResult {
  /// The target scene with the copied shapes on its first mesh (same-named shapes replaced), or the
  /// fitted template alone carrying them; with the clip when asked for.
  Scene scene;
  std::vector<CopiedExpression> expressions;     ///< in the order given
  std::shared_ptr<const TargetReadout> readout;  ///< on the target's topology only
  double setupSeconds = 0.0;                     ///< the read-out and the deformation-transfer set-up
  double clipSeconds = 0.0;                      ///< the clip's length (0: no clip)
};

/// Copies `expressions` (offsets on the template's first mesh) through `fit` onto the destination
/// that `options.topology` names.
/// \param templateMesh the template's first mesh as fitted (its faces, and the mesh the template
///        topology's result starts from)
/// \param target the target scene; `fitted`, when given, is its first mesh as the fit saw it
/// \throws InvalidInput for offsets that do not match the template, a target without mesh, or a
///         `fitted` map that does not fit the target; SolverFailure; Cancelled
[[nodiscard]] CopyStageResult runCopyStage(const FitResult& fit, const MeshPart& templateMesh,
                                           const std::vector<MorphTarget>& expressions, const Scene& target,
                                           const CopyStageOptions& options, Progress* progress,
                                           const FittedTarget* fitted = nullptr);

}  // namespace mien
