// The order of work and how far a project has come along it.
#include "core/project/workflow.h"

#include "core/sample/sample_head.h"

#include <gtest/gtest.h>

namespace mien {

namespace {
std::shared_ptr<const Scene> head(bool expressions) {
  SampleHeadOptions o;
  o.expressions = expressions;
  o.rig = false;
  return std::make_shared<const Scene>(makeSampleHead(o).scene);
}
std::vector<Landmark> named(std::initializer_list<const char*> names) {
  std::vector<Landmark> out;
  int v = 0;
  for (const char* n : names) out.push_back({n, v++, Vec3::Zero()});
  return out;
}
}  // namespace

TEST(Workflow, EachStepIsDoneInTurnAndTheNextOneIsTheFirstNotDone) {
  Project p;
  WorkflowState w = workflowState(p, false);
  ASSERT_EQ(w.steps.size(), 5u);
  EXPECT_EQ(w.next(), WorkflowStep::Landmarks);
  EXPECT_EQ(w.steps[0].detail, "no template yet");
  p.setMesh({"template", "", true, head(true)});
  p.setMesh({"target", "", true, head(false)});
  p.landmarks["template"] = {"", named({"a", "b", "c", "d", "e"})};
  p.landmarks["target"] = {"", named({"a", "b", "c", "x"})};
  w = workflowState(p, false);
  EXPECT_FALSE(w.steps[0].done);  // 3 shared names: one short
  EXPECT_EQ(w.steps[0].detail, "3 pairs (4 needed)");
  p.landmarks["target"].landmarks.push_back({"d", 9, Vec3::Zero()});
  w = workflowState(p, false);
  EXPECT_TRUE(w.steps[0].done);
  EXPECT_EQ(w.next(), WorkflowStep::Fit);
  // A fit of these very inputs is current.
  p.fit.result = std::make_shared<const FitResult>();
  p.fit.templateScene = p.find("template")->scene;
  p.fit.targetScene = p.find("target")->scene;
  p.fit.templateLandmarks = p.landmarks["template"];
  p.fit.targetLandmarks = p.landmarks["target"];
  w = workflowState(p, false);
  EXPECT_TRUE(w.steps[1].done);
  EXPECT_EQ(w.next(), WorkflowStep::Transfer);
  p.setMesh({"result", "", true, head(true)});
  EXPECT_EQ(workflowState(p, false).next(), WorkflowStep::Rig);
  p.setMesh({"rig", "", true, head(false)});
  EXPECT_EQ(workflowState(p, false).next(), WorkflowStep::Export);
  EXPECT_TRUE(workflowState(p, true).steps[4].done);
  // A landmark moved: the fit and the transfer made from it are no longer done.
  p.landmarks["target"].landmarks[0].vertex = 77;
  w = workflowState(p, true);
  EXPECT_FALSE(w.steps[1].done);
  EXPECT_FALSE(w.steps[2].done);
  EXPECT_EQ(w.next(), WorkflowStep::Fit);
  EXPECT_EQ(w.steps[2].detail, "result made before the fit changed");
}

TEST(Workflow, ATemplateWithoutExpressionsSaysSo) {
  Project p;
  p.setMesh({"template", "", true, head(false)});
  EXPECT_EQ(workflowState(p, false).steps[2].detail, "the template has no expressions");
}

}  // namespace mien
