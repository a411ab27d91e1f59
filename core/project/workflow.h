#pragma once
/// \file
/// The order of work on a project (landmarks, fit, transfer, rig, export) and how far a project
/// has come along it: what the workstation's Workflow bar shows, done steps ticked and the next one
/// marked.

#include "core/project/project.h"

#include <string>
#include <vector>

namespace mien {

enum class WorkflowStep { Landmarks, Fit, Transfer, Rig, Export };

struct WorkflowStepState {
  WorkflowStep step;
  bool done = false;
  std::string detail;  ///< what is there, or what is missing ("12 pairs (4 needed)", "no target yet")
  int pairs = 0;       ///< Landmarks: the names on both heads
};

struct WorkflowState {
  std::vector<WorkflowStepState> steps;  ///< in the order of work
  /// The first step not done (Export when every step before it is).
  [[nodiscard]] WorkflowStep next() const;
};

/// The least number of landmark pairs (names on both heads) a fit takes.
inline constexpr int kLandmarkPairsToFit = 4;

/// How far `project` has come. `exported`: whether its current state was exported (the project does
/// not record exports; the workstation knows).
[[nodiscard]] WorkflowState workflowState(const Project& project, bool exported);

}  // namespace mien
