// Replacing a role's mesh: what belonged to the old head is kept when the vertices match, cleared or
// kept where it fits otherwise, and what was computed from the old head goes.
#include "core/project/project.h"

#include "core/io/detail_io.h"
#include "core/io/tears_io.h"
#include "core/sample/sample_head.h"
#include "core/spatial/point_index.h"

#include <gtest/gtest.h>

namespace mien {

namespace {
std::shared_ptr<const Scene> head(int vertices, SampleTessellation t = SampleTessellation::Template) {
  SampleHeadOptions o;
  o.vertices = vertices;
  o.tessellation = t;
  return std::make_shared<const Scene>(makeSampleHead(o).scene);
}

// A project after a whole job on the sample: landmarks on both heads, mask edits, pins, regions,
// tears, a fit, a rig, baked results and a transfer result.
Project busy() {
  Project p;
  p.setMesh({"template", "t.glb", false, head(4000)});
  p.setMesh({"target", "g.glb", false, head(2000, SampleTessellation::Target)});
  p.landmarks["template"] = {"mien-face-25",
                             {{"nose_tip", 3900, Vec3::Zero()}, {"chin", 10, Vec3::Zero()}, {"custom", -1, Vec3(1, 2, 3)}}};
  p.landmarks["target"] = {"mien-face-25", {{"nose_tip", 5, Vec3::Zero()}}};
  p.maskExclude = {3, 3950};
  p.maskInclude = {13};
  p.fitPins = {{7, Vec3(0.5, -1.25, 3.0)}, {3990, Vec3::Zero()}};
  DetailRegion region;
  region.region = {"patch", {1, 2, 3}};
  p.detailRegions = std::make_shared<const std::vector<DetailRegion>>(std::vector<DetailRegion>{region});
  TearSpec tear;
  tear.start = 5;
  p.tears = std::make_shared<const std::vector<TearSpec>>(std::vector<TearSpec>{tear});
  p.options["fit.iterations"] = "20";
  p.fit.result = std::make_shared<const FitResult>();
  for (const char* r : {"rig", "detail", "tears", "result"}) p.setMesh({r, "", true, head(2000)});
  p.rigSource = "template";
  return p;
}

bool hasMesh(const Project& p, const char* role) { return p.find(role) != nullptr; }
}  // namespace

TEST(ReplaceMesh, BelongingsOfEachHead) {
  const Project p = busy();
  const HeadBelongings t = belongingsOf(p, "template");
  EXPECT_EQ(t.landmarks, 3);
  EXPECT_EQ(t.maskEdits, 3);
  EXPECT_EQ(t.pins, 2);
  EXPECT_TRUE(t.fit && t.detailRegions && t.tears);
  EXPECT_EQ(t.results, (std::vector<std::string>{"rig", "detail", "tears", "result"}));
  const HeadBelongings g = belongingsOf(p, "target");
  EXPECT_EQ(g.landmarks, 1);
  EXPECT_EQ(g.maskEdits, 0);
  EXPECT_FALSE(g.detailRegions || g.tears);
  EXPECT_EQ(g.results, (std::vector<std::string>{"result"}));
  EXPECT_TRUE(belongingsOf(Project{}, "template").empty());
  EXPECT_TRUE(belongingsOf(p, "rig").empty());
}

TEST(ReplaceMesh, ANewHeadWithOtherVerticesClearsTheOldHeadsBelongings) {
  const Project p = busy();
  const ReplaceOutcome o = replaceMesh(p, {"template", "ict.obj", false, head(2000)}, Belongings::Clear);
  const Project& q = o.project;
  EXPECT_EQ(q.find("template")->path, "ict.obj");
  EXPECT_EQ(q.landmarks.count("template"), 0u);
  EXPECT_EQ(q.landmarks.at("target").landmarks.size(), 1u);  // the other head's stay
  EXPECT_TRUE(q.maskExclude.empty() && q.maskInclude.empty() && q.fitPins.empty());
  EXPECT_FALSE(q.detailRegions || q.tears);
  EXPECT_TRUE(q.rigSource.empty());
  EXPECT_EQ(q.options.at("fit.iterations"), "20");  // settings are not the head's
  EXPECT_FALSE(q.fit.result);
  for (const char* r : {"rig", "detail", "tears", "result"}) EXPECT_FALSE(hasMesh(q, r)) << r;
  EXPECT_TRUE(hasMesh(q, "target"));
  EXPECT_EQ(o.removed, (std::vector<std::string>{"fit", "rig", "detail", "tears", "result"}));
  EXPECT_TRUE(belongingsOf(q, "template").empty());
}

// Keep on a re-topology of the same head (the sample at 3,000 vertices for 4,000): each landmark,
// mask edit, pin, region vertex and tear goes to the new head's vertex nearest its old place.
TEST(ReplaceMesh, KeepMovesEachBelongingToTheNearestVertexOfTheNewHead) {
  Project p = busy();
  const MeshPart oldSkin = p.find("template")->scene->meshes[0];
  ASSERT_GT(oldSkin.vertexCount(), 3950);
  p.fitPins[1].vertex = 3950;  // on the old head (busy()'s 3990 lies past its 3,989 vertices)
  DetailRegion region;
  region.region = {"patch", {100, 101, 102, 3900}};
  p.detailRegions = std::make_shared<const std::vector<DetailRegion>>(std::vector<DetailRegion>{region});
  TearSpec tear;
  tear.start = 3900;
  tear.painted = {3900, 3901, 3902};
  p.tears = std::make_shared<const std::vector<TearSpec>>(std::vector<TearSpec>{tear});
  const auto retopo = head(3000);
  const MeshPart& now = retopo->meshes[0];
  const PointIndex index(now.positions);
  const auto nearest = [&](int v) { return index.nearest(Vec3(oldSkin.positions.row(v).transpose())); };
  const auto nearestAll = [&](std::vector<int> vs) {
    for (int& v : vs) v = nearest(v);
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    return vs;
  };

  const ReplaceOutcome o = replaceMesh(p, {"template", "retopo.glb", false, retopo}, Belongings::Keep);
  const Project& q = o.project;
  EXPECT_EQ(o.dropped, 0);
  const auto& marks = q.landmarks.at("template").landmarks;
  ASSERT_EQ(marks.size(), 3u);
  EXPECT_EQ(marks[0].name, "nose_tip");
  EXPECT_EQ(marks[0].vertex, nearest(3900));
  EXPECT_TRUE(marks[0].position.isApprox(now.positions.row(marks[0].vertex).transpose()));
  EXPECT_EQ(marks[1].vertex, nearest(10));
  EXPECT_EQ(marks[2].vertex, -1);  // by position: as it was
  EXPECT_EQ(marks[2].position, Vec3(1, 2, 3));
  EXPECT_EQ(q.maskExclude, nearestAll({3, 3950}));
  EXPECT_EQ(q.maskInclude, nearestAll({13}));
  ASSERT_EQ(q.fitPins.size(), 2u);
  EXPECT_EQ(q.fitPins[0].vertex, nearest(7));
  EXPECT_EQ(q.fitPins[0].position, p.fitPins[0].position);  // a point of the target: unchanged
  EXPECT_EQ(q.fitPins[1].vertex, nearest(3950));
  ASSERT_TRUE(q.detailRegions && q.tears);
  EXPECT_TRUE(regionsFit(*q.detailRegions, now) && tearsFit(*q.tears, now));
  const std::vector<DetailRegion>& regions = *q.detailRegions;
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0].region.vertices, nearestAll({100, 101, 102, 3900}));
  const std::vector<TearSpec>& tears = *q.tears;
  ASSERT_EQ(tears.size(), 1u);
  EXPECT_EQ(tears[0].start, nearest(3900));
  EXPECT_EQ(tears[0].painted, nearestAll({3900, 3901, 3902}));
  EXPECT_FALSE(q.fit.result);
  EXPECT_FALSE(hasMesh(q, "rig"));

  // A head somewhere else (another character, not moved onto this one): nothing given by vertex
  // has a counterpart within reach, so it all goes; a landmark given by position stays.
  auto elsewhere = std::make_shared<Scene>(*retopo);
  elsewhere->meshes[0].positions.rowwise() += Eigen::RowVector3d(500.0, 0.0, 0.0);
  const ReplaceOutcome far = replaceMesh(p, {"template", "other.glb", false, elsewhere}, Belongings::Keep);
  EXPECT_EQ(far.project.landmarks.at("template").landmarks.size(), 1u);
  EXPECT_TRUE(far.project.maskExclude.empty() && far.project.maskInclude.empty() && far.project.fitPins.empty());
  EXPECT_FALSE(far.project.detailRegions);
  EXPECT_FALSE(far.project.tears);
  EXPECT_EQ(far.dropped, 2 + 3 + 2 + 4 + 1);  // landmarks, mask edits, pins, the region's vertices, the tear
}

TEST(ReplaceMesh, TheSameVerticesKeepEverythingButWhatWasComputed) {
  const Project p = busy();
  auto moved = std::make_shared<Scene>(*p.find("template")->scene);
  moved->meshes[0].positions *= 1.1;  // a re-sculpt: same numbering
  ASSERT_TRUE(sameVertices(*moved, *p.find("template")->scene));
  const ReplaceOutcome o = replaceMesh(p, {"template", "t2.glb", false, moved}, Belongings::Clear);
  EXPECT_EQ(o.dropped, 0);
  EXPECT_EQ(o.project.landmarks, p.landmarks);
  EXPECT_EQ(o.project.maskExclude, p.maskExclude);
  EXPECT_EQ(o.project.fitPins, p.fitPins);
  EXPECT_EQ(o.project.tears, p.tears);  // the very same list
  EXPECT_EQ(o.project.detailRegions, p.detailRegions);
  EXPECT_FALSE(o.project.fit.result);
  EXPECT_FALSE(hasMesh(o.project, "result"));
}

TEST(ReplaceMesh, TheTargetTakesItsOwnOnly) {
  const Project p = busy();
  const ReplaceOutcome o =
      replaceMesh(p, {"target", "facecap.glb", false, head(2500, SampleTessellation::Target)}, Belongings::Clear);
  EXPECT_EQ(o.project.landmarks.count("target"), 0u);
  EXPECT_EQ(o.project.landmarks.at("template"), p.landmarks.at("template"));
  EXPECT_TRUE(o.project.fitPins.empty());  // pins pair template vertices with target points
  EXPECT_EQ(o.project.maskExclude, p.maskExclude);
  EXPECT_TRUE(hasMesh(o.project, "rig") && hasMesh(o.project, "detail"));
  EXPECT_FALSE(hasMesh(o.project, "result"));
  EXPECT_EQ(o.removed, (std::vector<std::string>{"fit", "result"}));
}

TEST(ReplaceMesh, ANewRoleIsAdded) {
  Project p;
  const ReplaceOutcome o = replaceMesh(p, {"template", "t.glb", false, head(2000)}, Belongings::Clear);
  ASSERT_TRUE(hasMesh(o.project, "template"));
  EXPECT_TRUE(o.removed.empty());
  EXPECT_FALSE(sameVertices(*head(2000), *head(2500)));
}

}  // namespace mien

namespace mien {

// A fit holds while the neutral heads stay: adding a blend shape to the fitted template keeps it
// current; moving one vertex, or another head, makes it stale. Reports are told apart by their mesh.
TEST(FitCurrency, ShapesAddedToAFittedHeadKeepTheFitCurrent) {
  Project p = busy();
  p.fit.templateScene = p.find("template")->scene;
  p.fit.targetScene = p.find("target")->scene;
  p.fit.templateLandmarks = p.landmarks.at("template");
  p.fit.targetLandmarks = p.landmarks.at("target");
  p.fit.maskExclude = p.maskExclude;
  p.fit.maskInclude = p.maskInclude;
  p.fit.pins = p.fitPins;
  ASSERT_TRUE(p.fitIsCurrent());
  Scene shaped = *p.find("template")->scene;
  shaped.meshes[0].morphTargets.push_back({"smile", MatrixX3d::Constant(shaped.meshes[0].vertexCount(), 3, 0.1)});
  Project withShape = p;
  withShape.setMesh({"template", "t.glb", false, std::make_shared<const Scene>(shaped)});
  EXPECT_TRUE(withShape.fitIsCurrent());
  Scene moved = *p.find("target")->scene;
  moved.meshes[0].positions(0, 0) += 1e-3;
  Project withMove = p;
  withMove.setMesh({"target", "g.glb", false, std::make_shared<const Scene>(moved)});
  EXPECT_FALSE(withMove.fitIsCurrent());
  EXPECT_FALSE(sameNeutral(p.find("template")->scene, nullptr));
  EXPECT_FALSE(sameNeutral(p.find("template")->scene, p.find("target")->scene));

  // The rig report describes the rig it was made with, and no other.
  p.rigReport.rig = p.find("rig")->scene;
  EXPECT_EQ(p.currentRigReport(), &p.rigReport);
  p.setMesh({"rig", "", true, head(2000)});
  EXPECT_EQ(p.currentRigReport(), nullptr);
  p.transferReport.result = p.find("result")->scene;
  p.transferReport.checks = std::make_shared<const std::map<std::string, SelfCheckFigures>>(
      std::map<std::string, SelfCheckFigures>{{"smile", SelfCheckFigures{}}});
  EXPECT_NE(p.currentCheck("smile"), nullptr);
  EXPECT_EQ(p.currentCheck("frown"), nullptr);
  const ReplaceOutcome out = replaceMesh(p, {"template", "n.glb", false, head(3000)}, Belongings::Clear);
  EXPECT_EQ(out.project.transferReport, Project::TransferReport{});
  EXPECT_EQ(out.project.rigReport, Project::RigReport{});
}

}  // namespace mien
