#pragma once
/// \file
/// Handle deformation for authoring expressions: biharmonic (or harmonic) editing of the displacement,
/// factorised once per choice of handles, with the rigid part of the drag taken out and applied exactly.
/// Seed: Lin 2011 §2.3 and §5.4 (expressions made by deforming the neutral face by hand).
/// Method, choices and figures: docs/expressions.md ("Authoring expressions").

#include "core/base/progress.h"
#include "core/base/types.h"
#include "core/mesh/polygons.h"

#include <memory>
#include <vector>

namespace mien {

enum class DeformOrder {
  Harmonic,    ///< minimise the membrane energy: cheaper, kinks at the handles
  Biharmonic,  ///< minimise the thin-plate energy: smooth at the handles (the default)
};

struct HandleDeformOptions {
  DeformOrder order = DeformOrder::Biharmonic;
  /// The vertices allowed to move (a region of interest); empty: every vertex that is not fixed.
  std::vector<int> region;
  /// Take out the best rigid motion of the boundary conditions before the linear solve
  /// (docs/expressions.md). Off: pure linear editing.
  bool keepRigid = true;
};

/// The factorised system for one choice of handles, fixed vertices and region.
class HandleDeformer {
 public:
  /// \param V \#V by 3 rest positions (the neutral face) \param F its faces
  /// \param handles vertex ids the rigger drags (at least one, distinct)
  /// \param fixed vertex ids that must not move (may be empty; a handle listed here stays a handle)
  /// \throws InvalidInput for no handles, an id out of range, a duplicate handle, non-finite positions;
  ///         SolverFailure when the system cannot be factorised; Cancelled
  HandleDeformer(const MatrixX3d& V, const PolygonList& F, std::vector<int> handles, const std::vector<int>& fixed,
                 const HandleDeformOptions& options = {}, Progress* progress = nullptr);
  ~HandleDeformer();
  HandleDeformer(HandleDeformer&&) noexcept;
  HandleDeformer& operator=(HandleDeformer&&) noexcept;

  [[nodiscard]] const std::vector<int>& handles() const { return m_handles; }
  /// Vertices the solve moves (free and reachable from a handle), increasing.
  [[nodiscard]] const std::vector<int>& freeVertices() const { return m_free; }
  /// Displacements of every vertex (\#V by 3) that bring the handles to `targets`.
  /// \param targets \#handles by 3 positions of the handles, in the order given
  /// \throws InvalidInput for a wrong row count or non-finite targets
  [[nodiscard]] MatrixX3d displacements(const MatrixX3d& targets) const;

 private:
  struct Solver;
  MatrixX3d m_V;
  std::vector<int> m_handles, m_free, m_boundary;  // boundary: constrained vertices the free ones touch
  std::vector<int> m_boundaryHandle;               // per boundary vertex: its handle slot, or -1 (fixed)
  std::unique_ptr<Solver> m_solver;
  bool m_keepRigid = true;
};

/// One-shot wrapper: factorise and solve.
[[nodiscard]] MatrixX3d deformWithHandles(const MatrixX3d& V, const PolygonList& F, const std::vector<int>& handles,
                                          const MatrixX3d& targets, const std::vector<int>& fixed,
                                          const HandleDeformOptions& options = {}, Progress* progress = nullptr);

/// The best rigid motion (rotation and translation, no scale) taking points `from` to `to` in least
/// squares (Umeyama 1991), \#N by 3 each. Fewer than three points, or points on a line, give the best
/// translation only.
[[nodiscard]] Affine3 bestRigidMotion(const MatrixX3d& from, const MatrixX3d& to);

}  // namespace mien
