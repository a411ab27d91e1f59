#pragma once
/// \file The project: what a rigger works on, as immutable artifacts shared between undo states.
/// Meshes are referenced by path (or embedded), each with a role ("template", "target", ...);
/// landmarks are kept per role; stage options are named values. Feature stages add their results
/// here as they land.

#include "core/io/landmarks_io.h"
#include "core/mesh/scene.h"
#include "core/transfer/fit.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace mien {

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
  std::map<std::string, std::string> options;    ///< stage options by name ("fit.iterations" = "20")
  /// The last fit of the template to the target, with the inputs it was computed from (so a change of
  /// mesh or landmarks shows it is stale). Not saved in project files: Fit recomputes it in a second.
  struct Fit {
    std::shared_ptr<const FitResult> result;
    std::shared_ptr<const Scene> templateScene, targetScene;
    LandmarkSet templateLandmarks, targetLandmarks;
    std::vector<float> targetResidual;          ///< per target vertex: distance to the fitted part, fraction of the diagonal
    std::vector<int> maskExclude, maskInclude;  ///< the mask edits it was computed with
    std::vector<FitPin> pins;                   ///< the manual fixes it was computed with
    friend bool operator==(const Fit&, const Fit&) = default;
  };
  Fit fit;
  /// The user's edits of the template's fit mask (template vertex ids), saved with the project.
  std::vector<int> maskExclude, maskInclude;
  /// The user's manual fixes of the correspondence (a template vertex dragged to a target point), saved.
  std::vector<FitPin> fitPins;
  /// True when a fit exists and was computed from the current template, target, landmarks, mask edits
  /// and pins.
  [[nodiscard]] bool fitIsCurrent() const;

  /// The mesh with this role, or null.
  [[nodiscard]] const SourceMesh* find(const std::string& role) const;
  /// Replaces the mesh with the same role, or adds it.
  void setMesh(SourceMesh mesh);

  friend bool operator==(const Project&, const Project&) = default;
};

}  // namespace mien
