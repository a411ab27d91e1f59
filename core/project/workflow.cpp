#include "core/project/workflow.h"

#include <set>

namespace mien {

WorkflowStep WorkflowState::next() const {
  for (const WorkflowStepState& s : steps)
    if (!s.done) return s.step;
  return WorkflowStep::Export;
}

WorkflowState workflowState(const Project& p, bool exported) {
  WorkflowState w;
  const SourceMesh* tmpl = p.find("template");
  const SourceMesh* target = p.find("target");
  auto names = [&](const char* role) {
    std::set<std::string> out;
    if (const auto it = p.landmarks.find(role); it != p.landmarks.end())
      for (const Landmark& l : it->second.landmarks) out.insert(l.name);
    return out;
  };
  const std::set<std::string> a = names("template"), b = names("target");
  int shared = 0;
  for (const std::string& n : a) shared += b.count(n) != 0 ? 1 : 0;
  WorkflowStepState landmarks{WorkflowStep::Landmarks, false, {}};
  if (!tmpl)
    landmarks.detail = "no template yet";
  else if (!target)
    landmarks.detail = "no target yet";
  else
    landmarks.detail = std::to_string(shared) + " pairs (" + std::to_string(kLandmarkPairsToFit) + " needed)";
  landmarks.done = tmpl && target && shared >= kLandmarkPairsToFit;
  landmarks.pairs = shared;
  w.steps.push_back(landmarks);

  WorkflowStepState fit{WorkflowStep::Fit, p.fitIsCurrent(), {}};
  fit.detail = fit.done ? "current" : p.fit.result ? "stale: a head, landmark, mask or pin changed" : "not fitted";
  w.steps.push_back(fit);

  const SourceMesh* result = p.find("result");
  const bool expressions = tmpl && tmpl->scene && !tmpl->scene->meshes.empty() && !tmpl->scene->meshes[0].morphTargets.empty();
  WorkflowStepState transfer{WorkflowStep::Transfer, result != nullptr && fit.done, {}};
  transfer.detail = !expressions ? "the template has no expressions"
                    : result     ? (fit.done ? "result made" : "result made before the fit changed")
                                 : "no result yet";
  w.steps.push_back(transfer);

  const SourceMesh* rig = p.find("rig");
  WorkflowStepState rigStep{WorkflowStep::Rig, rig != nullptr, rig ? "rigged" : "no rig yet"};
  w.steps.push_back(rigStep);

  w.steps.push_back({WorkflowStep::Export, exported, exported ? "exported" : "not exported since the last change"});
  return w;
}

}  // namespace mien
