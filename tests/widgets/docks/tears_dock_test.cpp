// The Tears panel on the sample head: tears added at an eye's landmark, drawn as water in the template
// view and played by the shared timeline; edits as undo steps that merge, re-timing without building
// anew; path editing from the selection (painted, traced again, a new start) with bad selections
// refused; following the head's clip; the bake into the project's Tears mesh and its export.
#include "widgets/docks/tears_dock.h"

#include "widgets/docks/bones_dock.h"

#include "core/io/scene_io.h"
#include "core/io/tears_io.h"
#include "core/rig/skinning.h"
#include "core/spatial/triangle_index.h"
#include "tests/support/temp_dir.h"
#include "tests/widgets/widget_test_support.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/document/timeline.h"
#include "widgets/main_window.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

namespace mien::widgets {

namespace {
TearsDock* showTearsPanel(MainWindow& w) {
  w.resize(1400, 800);
  w.show();
  if (!test::openSampleAndWait(w)) return nullptr;
  auto* dock = w.findChild<TearsDock*>();
  if (!dock) return nullptr;
  dock->raise();
  QCoreApplication::processEvents();
  return dock;
}
int landmarkVertex(const Document* doc, const std::string& name) {
  for (const Landmark& l : doc->project().landmarks.at("template").landmarks)
    if (l.name == name) return l.vertex;
  return -1;
}
const MeshPart* shownMesh(const Viewport* v, const std::string& name) {
  for (const MeshPart& m : v->scene().meshes)
    if (m.name == name) return &m;
  return nullptr;
}
void select(Document* doc, const std::vector<int>& vertices) {
  Selection sel;
  sel.role = "template";
  sel.part = 0;
  sel.vertices = vertices;
  doc->undoStack()->push(new SelectionCommand(doc, sel, false, "select"));
}
}  // namespace

TEST(TearsDock, TearsAtAnEyePreviewAsWaterEditWithUndoAndBake) {
  MainWindow w;
  TearsDock* dock = showTearsPanel(w);
  ASSERT_NE(dock, nullptr);
  Document* doc = w.document();
  QUndoStack* undo = doc->undoStack();
  Viewport* left = w.findChild<SplitView*>()->left();
  const MeshPart& head = doc->project().find("template")->scene->meshes[0];
  const size_t headMeshes = doc->project().find("template")->scene->meshes.size();
  EXPECT_TRUE(dock->status()->text().contains("No tears"));
  // A shedding tear and a drop at the left eye's lower lid: two undo steps, drawn as water.
  const int before = undo->count();
  ASSERT_TRUE(dock->addTear(TearKind::Shed));
  ASSERT_TRUE(dock->addTear(TearKind::Drip));
  EXPECT_EQ(undo->count(), before + 2);
  ASSERT_EQ(dock->tears().size(), 2u);
  EXPECT_EQ(dock->tears()[0].start, landmarkVertex(doc, "eyelid_lower_L"));
  EXPECT_EQ(dock->tears()[1].meshName(), "tear_drop_L");
  EXPECT_EQ(w.timeline()->owner(), dock);
  ASSERT_EQ(left->scene().meshes.size(), headMeshes + 2);
  const MeshPart* shed = shownMesh(left, "tear_shed_L");
  ASSERT_NE(shed, nullptr);
  EXPECT_EQ(shed->material.transmission, 1.0);
  // The right eye: its own names.
  dock->eyeBox()->setCurrentIndex(1);
  ASSERT_TRUE(dock->addTear(TearKind::Shed));
  EXPECT_EQ(dock->tears()[2].meshName(), "tear_shed_R");
  EXPECT_EQ(dock->tears()[2].start, landmarkVertex(doc, "eyelid_lower_R"));
  undo->undo();
  ASSERT_EQ(dock->tears().size(), 2u);
  // The timeline plays it: later, the water has run further down.
  dock->setTime(0.1);
  const double early = shownMesh(left, "tear_shed_L")->positions.col(1).minCoeff();
  dock->setTime(0.9);
  const double late = shownMesh(left, "tear_shed_L")->positions.col(1).minCoeff();
  EXPECT_LT(late, early - 0.01 * head.positions.col(1).maxCoeff());
  // Speed edits merge into one undo step and only re-time the built tear.
  dock->tearList()->setCurrentRow(0);
  const int builds = dock->builds(), steps = undo->index();
  dock->speedBox()->setValue(1.0);
  dock->speedBox()->setValue(1.5);
  EXPECT_EQ(undo->index(), steps + 1);
  EXPECT_EQ(dock->tears()[0].shedShape.c, 1.5);
  EXPECT_EQ(dock->builds(), builds);
  // A thicker tear is built anew, and is thicker in the view.
  const MeshPart thin = *shownMesh(left, "tear_shed_L");
  dock->thicknessBox()->setValue(0.3);
  EXPECT_EQ(dock->builds(), builds + 1);
  const MeshPart& thick = *shownMesh(left, "tear_shed_L");
  ASSERT_EQ(thin.vertexCount(), thick.vertexCount());
  EXPECT_GT((thick.positions - thin.positions).cwiseAbs().maxCoeff(), 0.0);
  // Path editing. Without a selection: refused, with the reason.
  EXPECT_FALSE(dock->pathFromSelection());
  EXPECT_TRUE(dock->status()->text().contains("Paint the path"));
  // A painted strip down the cheek: the path of the tear and its neighbours.
  const std::vector<int> traced = tearPath(head, dock->tears()[0].start, Vec3::UnitY(), 1e9);
  std::vector<std::vector<int>> next(static_cast<size_t>(head.vertexCount()));
  for (int f = 0; f < head.faces.size(); ++f)
    for (int a : head.faces.face(f))
      for (int b : head.faces.face(f)) next[static_cast<size_t>(a)].push_back(b);
  std::vector<int> strip;
  for (size_t k = 0; k < traced.size() / 2; ++k)
    for (int v : next[static_cast<size_t>(traced[k])]) strip.push_back(v);
  std::sort(strip.begin(), strip.end());
  strip.erase(std::unique(strip.begin(), strip.end()), strip.end());
  select(doc, strip);
  ASSERT_TRUE(dock->pathFromSelection()) << dock->status()->text().toStdString();
  EXPECT_EQ(dock->tears()[0].painted, strip);
  EXPECT_TRUE(dock->tearList()->item(0)->text().contains("painted path"));
  dock->tracePath();
  EXPECT_TRUE(dock->tears()[0].painted.empty());
  // Three scattered vertices hold no face: not a path.
  select(doc, {traced.front(), traced.back(), 0});
  EXPECT_FALSE(dock->pathFromSelection());
  EXPECT_TRUE(dock->status()->text().contains("Not a path"));
  EXPECT_TRUE(dock->tears()[0].painted.empty());
  // A drop has no path to paint.
  dock->tearList()->setCurrentRow(1);
  select(doc, strip);
  EXPECT_FALSE(dock->pathFromSelection());
  // A new start for the drop: the selected vertex.
  select(doc, {traced[3]});
  ASSERT_TRUE(dock->startFromSelection());
  EXPECT_EQ(dock->tears()[1].start, traced[3]);
  // Bake: the project's Tears mesh, one morph target per timeline frame, exported like any mesh.
  QSignalSpy baked(dock, &TearsDock::baked);
  dock->bake();
  ASSERT_TRUE(baked.wait(30000));
  ASSERT_TRUE(baked.first().at(0).toBool());
  const SourceMesh* tears = doc->project().find("tears");
  ASSERT_NE(tears, nullptr);
  test::TempDir dir;
  QSignalSpy exported(&w, &MainWindow::exported);
  ExportSettings settings;
  settings.role = "tears";
  w.exportTo(QString::fromStdString(dir.file("tears.glb")), settings);
  ASSERT_TRUE(exported.wait(20000));
  ASSERT_TRUE(exported.first().at(0).toBool()) << exported.first().at(1).toString().toStdString();
  const Scene back = importScene(dir.file("tears.glb")).scene;
  bool found = false;
  for (const MeshPart& m : back.meshes)
    found = found || (m.name == "tear_shed_L" && static_cast<int>(m.morphTargets.size()) == w.timeline()->frames());
  EXPECT_TRUE(found);
  // Behind another tab the panel gives the template view back.
  w.findChild<BonesDock*>()->raise();
  QCoreApplication::processEvents();
  EXPECT_FALSE(dock->shown());
  EXPECT_EQ(left->scene().meshes.size(), headMeshes);
  dock->raise();
  QCoreApplication::processEvents();
  EXPECT_EQ(left->scene().meshes.size(), headMeshes + 2);
  // Tear files: saved, and loaded back in one undo step; a bad file changes nothing.
  const std::string saved = dir.file("tears.json");
  ASSERT_TRUE(dock->saveTearsFile(QString::fromStdString(saved)));
  const std::string kept = tearSpecsJson(dock->tears());
  test::writeText(dir.file("bad.json"), R"({"tears": [{"kind": "drip", "start": 99999999}]})");
  EXPECT_FALSE(dock->loadTearsFile(QString::fromStdString(dir.file("bad.json"))));
  EXPECT_TRUE(dock->status()->text().contains("bad.json"));
  EXPECT_EQ(tearSpecsJson(dock->tears()), kept);
  dock->tearList()->setCurrentRow(0);
  dock->removeCurrent();
  ASSERT_EQ(dock->tears().size(), 1u);
  const int loadStep = undo->index();
  ASSERT_TRUE(dock->loadTearsFile(QString::fromStdString(saved)));
  EXPECT_EQ(undo->index(), loadStep + 1);
  EXPECT_EQ(tearSpecsJson(dock->tears()), kept);
  EXPECT_FALSE(dock->saveTearsFile(QString::fromStdString(dir.file("no/such/folder/t.json"))));
  // Every tear away.
  dock->tearList()->setCurrentRow(1);
  dock->removeCurrent();
  dock->tearList()->setCurrentRow(0);
  dock->removeCurrent();
  EXPECT_TRUE(dock->tears().empty());
  EXPECT_EQ(left->scene().meshes.size(), headMeshes);
}

TEST(TearsDock, FollowsTheHeadsClipInThePreviewAndTheBake) {
  MainWindow w;
  TearsDock* dock = showTearsPanel(w);
  ASSERT_NE(dock, nullptr);
  Document* doc = w.document();
  Viewport* left = w.findChild<SplitView*>()->left();
  ASSERT_TRUE(dock->addTear(TearKind::Shed));
  const int demo = dock->followBox()->findData(QStringLiteral("demo"));
  ASSERT_GT(demo, 0);
  dock->followBox()->setCurrentIndex(demo);
  EXPECT_EQ(w.timeline()->frames(), static_cast<int>(std::ceil(2.0 * w.timeline()->fps())) + 1);  // the clip's 2 s
  dock->setTime(1.0);
  const Scene& source = *doc->project().find("template")->scene;
  const MatrixX3d moved = animatedPositions(source, 0, source.animations.front(), 1.0);
  // The head in the view is as the clip places it, and the tear lies on it there.
  EXPECT_LT((left->scene().meshes[0].positions - moved).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT((moved - source.meshes[0].positions).cwiseAbs().maxCoeff(), 0.1);
  const MeshPart* shed = shownMesh(left, "tear_shed_L");
  ASSERT_NE(shed, nullptr);
  const TriangleIndex skin(moved, source.meshes[0].faces.triangulate());
  double worst = 0.0;
  for (Eigen::Index v = 0; v < shed->vertexCount() / 2; ++v)
    worst = std::max(worst, skin.closestPoint(shed->positions.row(v).transpose()).distance);
  EXPECT_LT(worst, 0.01 * source.bounds().diagonal());
  // Baked into the clip it follows.
  QSignalSpy baked(dock, &TearsDock::baked);
  dock->bake();
  ASSERT_TRUE(baked.wait(30000));
  ASSERT_TRUE(baked.first().at(0).toBool());
  const Scene& out = *doc->project().find("tears")->scene;
  ASSERT_EQ(out.animations.size(), source.animations.size());
  EXPECT_EQ(out.animations.front().morphChannels.size(), source.animations.front().morphChannels.size() + 1);
}

}  // namespace mien::widgets
