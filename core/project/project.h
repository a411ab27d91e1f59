#pragma once
/// \file
/// The project: what a rigger works on, as immutable artifacts shared between undo states.
/// Meshes are referenced by path (or embedded), each with a role ("template", "target", ...);
/// landmarks are kept per role; what the stages keep (detail regions, tears, the rig's head, the fit
/// mask and pins) as typed values, read and written by core/project alone (docs/architecture.md,
/// "Contracts").

#include "core/detail/detail_layer.h"
#include "core/io/landmarks_io.h"
#include "core/mesh/scene.h"
#include "core/tears/tear_bake.h"
#include "core/transfer/fit.h"
#include "core/transfer/self_check.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace mien {

struct AutoRigResult;  // core/rig/auto_rig.h

struct SourceMesh {
  std::string role;                    ///< "template", "target", or a studio's own name
  std::string path;                    ///< where it was read from; may be empty for embedded meshes
  bool embedded = false;               ///< saved inside the project file rather than referenced
  std::shared_ptr<const Scene> scene;  ///< the content; shared, never changed in place

  /// Same role, path, embedding and the very same scene object (artifacts are immutable).
  friend bool operator==(const SourceMesh&, const SourceMesh&) = default;
};

struct Project {
  std::vector<SourceMesh> meshes;
  std::map<std::string, LandmarkSet> landmarks;  ///< by mesh role
  /// Plain named values kept for other tools ("fit.iterations" = "20"); Mien's own state is typed below.
  std::map<std::string, std::string> options;
  /// The template head's detail regions (the Detail panel's), by vertex of its first mesh; null: none.
  /// Shared and never changed in place, so undo steps share them and a cache can hold them.
  std::shared_ptr<const std::vector<DetailRegion>> detailRegions;
  /// The template head's tears (the Tears panel's), by vertex of its first mesh; null: none.
  std::shared_ptr<const std::vector<TearSpec>> tears;
  /// The role of the head the "rig" mesh was made from (empty: the template).
  std::string rigSource;
  /// The last fit of the template to the target, with the inputs it was computed from (so a change of
  /// mesh or landmarks shows it is stale). Not saved in project files: Fit recomputes it in a second.
  struct Fit {
    std::shared_ptr<const FitResult> result;
    std::shared_ptr<const Scene> templateScene, targetScene;
    LandmarkSet templateLandmarks, targetLandmarks;
    /// Per target vertex: distance to the fitted part, fraction of the target's diagonal; -1 where the
    /// fitted part does not reach (farther than the fit's mask distance: a neck or shoulders it does not cover).
    std::vector<float> targetResidual;
    /// Per template vertex: distance of its fitted place to the target's surface, fraction of the
    /// diagonal; -1 outside the fitted part.
    std::vector<float> fittedResidual;
    std::vector<int> maskExclude, maskInclude;  ///< the mask edits it was computed with
    std::vector<FitPin> pins;                   ///< the manual fixes it was computed with
    friend bool operator==(const Fit&, const Fit&) = default;
  };
  Fit fit;
  /// What Auto-Rig learnt making the project's rig, beyond the rig itself: the grouping behind it (which
  /// re-places the facial bones live), its notes and the top of its depth dendrogram. Held with the rig
  /// it describes, so undo and redo carry it and one made for another rig is told apart. Not saved in
  /// project files: Auto-Rig recomputes it in a second.
  struct RigReport {
    std::shared_ptr<const Scene> rig;                ///< the "rig" mesh it describes
    std::shared_ptr<const AutoRigResult> placement;  ///< without meshes (the skeleton only); notes in it
    std::vector<double> mergeHeights;                ///< the depth dendrogram's merge heights, k = 1 groups first
    int headGroups = 0;                              ///< the cut it was made with
    friend bool operator==(const RigReport&, const RigReport&) = default;
  };
  RigReport rigReport;
  /// The self-check of the last transfer (core/transfer/self_check.h), by expression, held with the
  /// result it describes. Not saved in project files.
  struct TransferReport {
    std::shared_ptr<const Scene> result;  ///< the "result" mesh it describes
    std::shared_ptr<const std::map<std::string, SelfCheckFigures>> checks;
    friend bool operator==(const TransferReport&, const TransferReport&) = default;
  };
  TransferReport transferReport;
  /// The rig report when it describes the project's current rig, else null.
  [[nodiscard]] const RigReport* currentRigReport() const;
  /// The self-check of the current result's expression `name`, or null.
  [[nodiscard]] const SelfCheckFigures* currentCheck(const std::string& name) const;
  /// The user's edits of the template's fit mask (template vertex ids), saved with the project.
  std::vector<int> maskExclude, maskInclude;
  /// The user's manual fixes of the correspondence (a template vertex dragged to a target point), saved.
  std::vector<FitPin> fitPins;
  /// True when a fit exists and was computed from the current template and target (their neutral heads:
  /// sameNeutral), landmarks, mask edits and pins.
  [[nodiscard]] bool fitIsCurrent() const;

  /// The mesh with this role, or null.
  [[nodiscard]] const SourceMesh* find(const std::string& role) const;
  /// Replaces the mesh with the same role, or adds it.
  void setMesh(SourceMesh mesh);

  friend bool operator==(const Project&, const Project&) = default;
};

/// True when every vertex the regions name is a vertex of `head` (they were made on it, or on a head
/// numbered alike).
[[nodiscard]] bool regionsFit(const std::vector<DetailRegion>& regions, const MeshPart& head);
/// True when every tear's start and painted vertices are vertices of `head`.
[[nodiscard]] bool tearsFit(const std::vector<TearSpec>& tears, const MeshPart& head);

/// What a role's head carries besides its mesh: what would point at the old mesh if it were replaced.
struct HeadBelongings {
  int landmarks = 0;                          ///< landmarks on this role
  int maskEdits = 0;                          ///< template: mask edits
  int pins = 0;                               ///< template or target: manual correspondence fixes
  bool fit = false;                           ///< a fit computed from this head
  bool detailRegions = false, tears = false;  ///< template: the Detail and Tears panels' regions and tears
  std::vector<std::string> results;           ///< roles of the meshes made from this head ("rig", "result", ...)
  [[nodiscard]] bool empty() const {
    return landmarks == 0 && maskEdits == 0 && pins == 0 && !fit && !detailRegions && !tears && results.empty();
  }
};
[[nodiscard]] HeadBelongings belongingsOf(const Project& project, const std::string& role);

/// The two scenes number their head's vertices alike: their first meshes (the skin, which landmarks,
/// mask edits, pins, regions and tears name) have the same vertex count. A re-sculpt of the same mesh,
/// perhaps triangulated otherwise or without the eyeballs, by the tool that wrote it.
[[nodiscard]] bool sameVertices(const Scene& a, const Scene& b);
/// The two scenes hold the same neutral head: their first meshes have the same positions and faces
/// (their blend shapes, skins and other pieces may differ). A fit of one holds for the other, so adding
/// an expression to a fitted head needs no new fit.
[[nodiscard]] bool sameNeutral(const std::shared_ptr<const Scene>& a, const std::shared_ptr<const Scene>& b);

/// What happens to a head's belongings when its mesh is replaced by one numbered differently.
/// How near the new head a kept belonging's old place must lie, as a share of its diagonal.
inline constexpr double kKeepReach = 0.02;
enum class Belongings {
  /// Moved to the new head: each landmark, mask edit, pin, detail region vertex and tear goes to the new
  /// head's vertex nearest its old place (a re-topology or re-sculpt of the head where it was); one with
  /// no vertex within kKeepReach of the new head's diagonal goes.
  Keep,
  Clear  ///< every belonging removed
};

struct ReplaceOutcome {
  Project project;
  int dropped = 0;  ///< (Keep) landmarks, mask edits, pins, region vertices and tears with no counterpart on the new head
  std::vector<std::string> removed;  ///< results made from the old head and removed ("fit", "rig", "result", ...)
};

/// The project with `mesh` in place of the mesh of its role (or added). The fit and the meshes made
/// from the old head (rig, detail, tears, transfer result) are removed in any case: they were computed
/// from the old one. When the new mesh has the same vertices as the old one, the landmarks, mask
/// edits, pins, detail regions and tears stay as they are (they name vertices, which still mean the
/// same); otherwise `mode` says what becomes of them.
[[nodiscard]] ReplaceOutcome replaceMesh(const Project& project, SourceMesh mesh, Belongings mode);

}  // namespace mien
