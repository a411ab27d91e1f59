#include "core/transfer/transfer_stage.h"

#include "core/base/errors.h"
#include "core/base/stopwatch.h"
#include "core/transfer/copy_expressions.h"
#include "core/transfer/expression_clip.h"

#include <chrono>

namespace mien {

namespace {

// The scene the expressions go on: the target's, or the fitted template alone.
Scene destination(const FitResult& fit, const MeshPart& templateMesh, const Scene& target, TransferTopology topology) {
  if (topology == TransferTopology::Target) return target;
  MeshPart fitted = templateMesh;
  fitted.positions = fit.fitted;
  fitted.cornerNormals.resize(0, 3);  // the shape changed: normals are computed on export
  fitted.morphTargets.clear();
  fitted.skin = {};
  Scene out;
  out.meshes.push_back(std::move(fitted));
  return out;
}

// Offsets on the fitted target's vertices spread onto every vertex of the target scene's first mesh.
MatrixX3d onSceneVertices(MatrixX3d d, const Scene& target, const FittedTarget* fitted) {
  if (!fitted) return d;
  MatrixX3d full = MatrixX3d::Zero(target.meshes.front().vertexCount(), 3);
  for (size_t k = 0; k < fitted->sceneVertex.size(); ++k) full.row(fitted->sceneVertex[k]) = d.row(static_cast<Eigen::Index>(k));
  return full;
}

// The clip playing the copied shapes in the order given; its length in seconds (0: none).
double addClip(Scene& out, const std::vector<CopiedExpression>& copied) {
  const MeshPart& dest = out.meshes.front();
  std::vector<int> order;
  for (const CopiedExpression& e : copied)
    for (size_t m = 0; m < dest.morphTargets.size(); ++m)
      if (dest.morphTargets[m].name == e.name) order.push_back(static_cast<int>(m));
  if (order.empty()) return 0.0;
  Animation clip = expressionClip(out, 0, order);
  const double length = clip.duration();
  setAnimation(out, std::move(clip));
  return length;
}

}  // namespace

CopyStageResult runCopyStage(const FitResult& fit, const MeshPart& templateMesh, const std::vector<MorphTarget>& expressions,
                             const Scene& target, const CopyStageOptions& options, Progress* progress,
                             const FittedTarget* fitted) {
  if (target.meshes.empty()) throw InvalidInput("transfer: the target scene has no mesh");
  if (fitted) {
    const int n = target.meshes.front().vertexCount();
    bool inside = static_cast<int>(fitted->sceneVertex.size()) == fitted->mesh.vertexCount();
    for (int v : fitted->sceneVertex) inside = inside && v >= 0 && v < n;
    if (!inside) throw InvalidInput("transfer: the fitted target's vertex map does not fit the target scene's first mesh");
  }
  const MeshPart& onto = fitted ? fitted->mesh : target.meshes.front();
  const bool onTarget = options.topology == TransferTopology::Target;
  CopyStageResult out;
  const auto setupStart = std::chrono::steady_clock::now();
  std::unique_ptr<SelfCheck> selfCheck;
  if (onTarget) {
    SubProgress readoutProgress(progress, 0.0, 0.2);
    auto readout = std::make_shared<TargetReadout>(fit, templateMesh.faces, onto.positions, onto.faces, options.readout,
                                                   readoutProgress.get());
    selfCheck = std::make_unique<SelfCheck>(fit, onto.positions, onto.faces, *readout);
    out.readout = std::move(readout);
  }
  std::unique_ptr<DeformationTransfer> gradients;
  if (options.method == TransferMethod::Deformation) gradients = std::make_unique<DeformationTransfer>(fit, templateMesh.faces);
  out.setupSeconds = secondsSince(setupStart);
  std::vector<MorphTarget> shapes;
  for (size_t e = 0; e < expressions.size(); ++e) {
    checkpoint(progress, 0.2 + 0.8 * static_cast<double>(e) / static_cast<double>(expressions.size()), "copying expressions");
    const auto start = std::chrono::steady_clock::now();
    const MorphTarget& expression = expressions[e];
    MatrixX3d d =
        gradients ? gradients->apply(expression.deltas) : copyExpressionDelta(fit, templateMesh.faces, expression.deltas);
    CopiedExpression copied{expression.name, 0.0, std::nullopt};
    if (onTarget) {
      const MatrixX3d onTemplate = std::move(d);
      d = out.readout->apply(onTemplate);
      copied.check = (*selfCheck)(onTemplate, d);
      d = onSceneVertices(std::move(d), target, fitted);
    }
    shapes.push_back({expression.name, std::move(d)});
    copied.seconds = secondsSince(start);
    out.expressions.push_back(std::move(copied));
  }
  out.scene = destination(fit, templateMesh, target, options.topology);
  // Same-named shapes of the target are replaced; its own weight animations keep their meaning.
  setMorphTargets(out.scene, 0, std::move(shapes));
  if (options.clip) out.clipSeconds = addClip(out.scene, out.expressions);
  return out;
}

}  // namespace mien
