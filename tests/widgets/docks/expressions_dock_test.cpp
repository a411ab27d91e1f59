// The Expressions panel on the sample head: the shape list with its weight sliders mixing the view;
// add, ARKit-52, rename, duplicate, reorder and delete as undo steps; sculpting by handles (from the
// panel and with the viewport's tool, symmetric too); split, mirror and corrective shapes; a captured
// take loaded, reported, played in the timeline and kept in the project file.
#include "widgets/docks/expressions_dock.h"

#include "core/anim/shape_edit.h"
#include "core/io/performance_io.h"
#include "core/io/scene_io.h"
#include "core/project/project_file.h"
#include "core/rig/skinning.h"
#include "core/sample/sample_head.h"
#include "core/sample/sample_performance.h"
#include "tests/support/temp_dir.h"
#include "tests/widgets/widget_test_support.h"
#include "widgets/document/document.h"
#include "widgets/document/timeline.h"
#include "widgets/main_window.h"
#include "widgets/viewport/sculpt_tool.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QDockWidget>
#include <QLabel>
#include <QSlider>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

namespace mien::widgets {

namespace {

ExpressionsDock* showPanel(MainWindow& w) {
  w.resize(1400, 850);
  w.show();
  if (!test::openSampleAndWait(w)) return nullptr;
  auto* dock = w.findChild<ExpressionsDock*>();
  if (!dock) return nullptr;
  dock->raise();
  QCoreApplication::processEvents();
  return dock;
}

const MeshPart& templateHead(const Document* doc) { return doc->project().find("template")->scene->meshes[0]; }

int row(const Document* doc, const std::string& name) { return findMorphTarget(templateHead(doc), name); }

int landmark(const Document* doc, const std::string& name) {
  for (const Landmark& l : doc->project().landmarks.at("template").landmarks)
    if (l.name == name) return l.vertex;
  return -1;
}

}  // namespace

TEST(ExpressionsDock, ListsTheShapesMixesThemAndEditsTheListWithUndo) {
  MainWindow w;
  ExpressionsDock* dock = showPanel(w);
  ASSERT_NE(dock, nullptr);
  Document* doc = w.document();
  QUndoStack* undo = doc->undoStack();
  Viewport* left = w.findChild<SplitView*>()->left();
  const MeshPart head = templateHead(doc);
  ASSERT_EQ(dock->list()->rowCount(), static_cast<int>(head.morphTargets.size()));
  EXPECT_EQ(dock->list()->item(0, 0)->text().toStdString(), head.morphTargets[0].name);
  // A slider up: the view shows the shape at that weight.
  const int jaw = row(doc, "jawOpen");
  auto* slider = qobject_cast<QSlider*>(dock->list()->cellWidget(jaw, 1));
  ASSERT_NE(slider, nullptr);
  slider->setValue(50);
  EXPECT_LT((left->scene().meshes[0].positions - (head.positions + 0.5 * head.morphTargets[static_cast<size_t>(jaw)].deltas))
                .cwiseAbs()
                .maxCoeff(),
            1e-9);
  slider->setValue(0);
  // Add, rename, duplicate, move, delete: one undo step each.
  const int steps = undo->count();
  dock->addShape();
  ASSERT_EQ(dock->list()->rowCount(), static_cast<int>(head.morphTargets.size()) + 1);
  EXPECT_EQ(templateHead(doc).morphTargets.back().name, "shape1");
  EXPECT_TRUE(doc->project().find("template")->embedded);  // the edited head is kept in the project
  const int added = dock->list()->rowCount() - 1;
  dock->list()->item(added, 0)->setText("smirk_L");  // renaming in place
  EXPECT_EQ(templateHead(doc).morphTargets.back().name, "smirk_L");
  dock->renameShape(added, "jawOpen");  // taken: refused, the name stays
  EXPECT_EQ(templateHead(doc).morphTargets.back().name, "smirk_L");
  EXPECT_TRUE(dock->status()->text().contains("another shape"));
  dock->setCurrent(added);
  dock->duplicateCurrent();
  EXPECT_EQ(templateHead(doc).morphTargets.back().name, "smirk_L_copy");
  dock->moveCurrent(-1);
  EXPECT_EQ(templateHead(doc).morphTargets[static_cast<size_t>(added)].name, "smirk_L_copy");
  EXPECT_EQ(dock->current(), added);
  dock->removeCurrent();
  EXPECT_EQ(row(doc, "smirk_L_copy"), -1);
  EXPECT_EQ(undo->count(), steps + 5);
  for (int k = 0; k < 5; ++k) undo->undo();
  EXPECT_EQ(templateHead(doc).morphTargets.size(), head.morphTargets.size());
  EXPECT_EQ(dock->list()->rowCount(), static_cast<int>(head.morphTargets.size()));
  // ARKit-52: the 46 the sample lacks, empty.
  dock->addArkitShapes();
  EXPECT_EQ(templateHead(doc).morphTargets.size(), 52u);
  EXPECT_GE(row(doc, "tongueOut"), 0);
  EXPECT_EQ(templateHead(doc).morphTargets[static_cast<size_t>(row(doc, "tongueOut"))].deltas.cwiseAbs().maxCoeff(), 0.0);
  dock->addArkitShapes();
  EXPECT_TRUE(dock->status()->text().contains("already"));
}

TEST(ExpressionsDock, SculptsAShapeByHandlesInOneUndoStepSymmetricallyAndWithTheTool) {
  MainWindow w;
  ExpressionsDock* dock = showPanel(w);
  ASSERT_NE(dock, nullptr);
  Document* doc = w.document();
  QUndoStack* undo = doc->undoStack();
  dock->addShape();
  const int shape = dock->list()->rowCount() - 1;
  dock->setCurrent(shape);
  const MeshPart& before = templateHead(doc);
  const int corner = landmark(doc, "mouth_corner_L"), twin = landmark(doc, "mouth_corner_R");
  const double width = before.positions.col(0).maxCoeff() - before.positions.col(0).minCoeff();
  dock->setRadius(0.15);
  const int steps = undo->count();
  dock->beginSculpt(corner);
  dock->dragSculpt(Vec3(0.1, 0.3, 0.0));
  dock->dragSculpt(Vec3(0.2, 0.6, 0.1));
  dock->endSculpt();
  EXPECT_EQ(undo->count(), steps + 1);
  const MeshPart& after = templateHead(doc);
  const MatrixX3d& d = after.morphTargets[static_cast<size_t>(shape)].deltas;
  EXPECT_LT((d.row(corner) - Eigen::RowVector3d(0.2, 0.6, 0.1)).norm(), 1e-9);
  int moved = 0;
  for (Eigen::Index v = 0; v < d.rows(); ++v) {
    const double far = (after.positions.row(v) - after.positions.row(corner)).norm();
    if (far > 0.15 * width) {
      EXPECT_EQ(d.row(v).norm(), 0.0) << v;
    }
    moved += d.row(v).norm() > 1e-4;
  }
  EXPECT_GT(moved, 10);
  EXPECT_EQ(d.row(twin).norm(), 0.0);
  undo->undo();
  EXPECT_EQ(templateHead(doc).morphTargets[static_cast<size_t>(shape)].deltas.cwiseAbs().maxCoeff(), 0.0);
  // Symmetric: the other corner moves the mirrored way.
  dock->setSymmetric(true);
  dock->beginSculpt(corner);
  dock->dragSculpt(Vec3(0.3, 0.4, 0.0));
  dock->endSculpt();
  const MatrixX3d& s = templateHead(doc).morphTargets[static_cast<size_t>(shape)].deltas;
  EXPECT_LT((s.row(corner) - Eigen::RowVector3d(0.3, 0.4, 0.0)).norm(), 1e-9);
  EXPECT_LT((s.row(twin) - Eigen::RowVector3d(-0.3, 0.4, 0.0)).norm(), 0.05);
  dock->setSymmetric(false);
  // With the viewport's tool: press on the nose tip, drag up, release.
  w.setTool(MainWindow::Tool::Sculpt);
  Viewport* left = w.findChild<SplitView*>()->left();
  left->viewFront();
  left->frameAll();
  QCoreApplication::processEvents();
  const int nose = landmark(doc, "nose_tip");
  const QPointF at = left->project(left->scene().meshes[0].positions.row(nose).transpose());
  const int toolSteps = undo->count();
  QTest::mousePress(left, Qt::LeftButton, Qt::NoModifier, at.toPoint());
  QTest::mouseMove(left, (at + QPointF(0, -30)).toPoint());
  QTest::mouseRelease(left, Qt::LeftButton, Qt::NoModifier, (at + QPointF(0, -30)).toPoint());
  EXPECT_EQ(undo->count(), toolSteps + 1);
  const MatrixX3d& t = templateHead(doc).morphTargets[static_cast<size_t>(shape)].deltas;
  const double up = t.col(1).maxCoeff();
  EXPECT_GT(up, 0.05) << dock->status()->text().toStdString();  // something moved up, near the nose
  EXPECT_LT(std::abs(t.col(0).maxCoeff()), up);
}

TEST(ExpressionsDock, SplitsMirrorsAndBuildsCorrectives) {
  MainWindow w;
  ExpressionsDock* dock = showPanel(w);
  ASSERT_NE(dock, nullptr);
  Document* doc = w.document();
  const MeshPart head = templateHead(doc);
  const MatrixX3d jaw = head.morphTargets[static_cast<size_t>(row(doc, "jawOpen"))].deltas;
  dock->setCurrent(row(doc, "jawOpen"));
  dock->splitCurrent();
  ASSERT_GE(row(doc, "jawOpen_L"), 0);
  ASSERT_GE(row(doc, "jawOpen_R"), 0);
  EXPECT_EQ(row(doc, "jawOpen"), -1);
  const MeshPart& split = templateHead(doc);
  EXPECT_LT((split.morphTargets[static_cast<size_t>(row(doc, "jawOpen_L"))].deltas +
             split.morphTargets[static_cast<size_t>(row(doc, "jawOpen_R"))].deltas - jaw)
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
  EXPECT_NO_THROW(validateScene(*doc->project().find("template")->scene));
  doc->undoStack()->undo();
  // Mirror the left smile onto the right one.
  dock->setCurrent(row(doc, "mouthSmile_L"));
  dock->mirrorCurrent();
  EXPECT_TRUE(dock->status()->text().contains("replaced"));
  const MatrixX3d& l = templateHead(doc).morphTargets[static_cast<size_t>(row(doc, "mouthSmile_L"))].deltas;
  const MatrixX3d& r = templateHead(doc).morphTargets[static_cast<size_t>(row(doc, "mouthSmile_R"))].deltas;
  const int corner = landmark(doc, "mouth_corner_L"), twin = landmark(doc, "mouth_corner_R");
  EXPECT_NEAR(r(twin, 0), -l(corner, 0), 0.05 * l.row(corner).norm() + 1e-6);
  EXPECT_NEAR(r(twin, 1), l(corner, 1), 0.05 * l.row(corner).norm() + 1e-6);
  // A corrective needs two shapes up.
  dock->addCorrective();
  EXPECT_TRUE(dock->status()->text().contains("Raise the sliders"));
  dock->setWeight(row(doc, "jawOpen"), 1.0);
  dock->setWeight(row(doc, "mouthSmile_L"), 0.7);
  dock->addCorrective();
  const int fix = row(doc, "jawOpen_mouthSmile_L");
  ASSERT_GE(fix, 0);
  ASSERT_EQ(templateHead(doc).combinations.size(), 1u);
  EXPECT_EQ(dock->current(), fix);
  EXPECT_DOUBLE_EQ(dock->weight(fix), 1.0);  // its drivers are at 1 to sculpt the fix
  dock->setWeight(row(doc, "mouthSmile_L"), 0.5);
  EXPECT_DOUBLE_EQ(dock->weight(fix), 0.5);
  EXPECT_TRUE(dock->list()->item(fix, 0)->toolTip().contains("jawOpen"));
}

TEST(ExpressionsDock, LoadsATakePlaysItAndKeepsItInTheProject) {
  MainWindow w;
  ExpressionsDock* dock = showPanel(w);
  ASSERT_NE(dock, nullptr);
  Document* doc = w.document();
  test::TempDir dir;
  // A bad take: refused with the reason, the project unchanged.
  test::writeText(dir.file("bad.csv"), "time_s,jawOpen\n0,0.1\n0.1,oops\n");
  const int steps = doc->undoStack()->count();
  EXPECT_FALSE(dock->loadTake(QString::fromStdString(dir.file("bad.csv"))));
  EXPECT_TRUE(dock->status()->text().contains("bad.csv"));
  EXPECT_EQ(doc->undoStack()->count(), steps);
  Performance take = samplePerformance();
  take.channels[1] = "EyeBlinkLeft";  // the Live Link spelling matches too
  take.channels[2] = "eyeBlnk_R";     // a typo is reported
  test::writeText(dir.file("take.csv"), performanceCsv(take));
  dock->setGains("jawOpen=two");  // refused, nothing loaded
  EXPECT_FALSE(dock->loadTake(QString::fromStdString(dir.file("take.csv"))));
  EXPECT_TRUE(dock->status()->text().contains("NAME=NUMBER"));
  dock->setGains("jawOpen=2, tongueOut=3");
  ASSERT_TRUE(dock->loadTake(QString::fromStdString(dir.file("take.csv"))));
  EXPECT_EQ(doc->undoStack()->count(), steps + 1);
  EXPECT_TRUE(dock->status()->text().contains("Gains naming nothing: tongueOut")) << dock->status()->text().toStdString();
  EXPECT_TRUE(dock->status()->text().contains("5 of 6")) << dock->status()->text().toStdString();
  EXPECT_TRUE(dock->status()->text().contains("Did you mean eyeBlink_R")) << dock->status()->text().toStdString();
  const Scene& scene = *doc->project().find("template")->scene;
  const Animation* clip = nullptr;
  for (const Animation& a : scene.animations)
    if (a.name == "performance") clip = &a;
  ASSERT_NE(clip, nullptr);
  EXPECT_NEAR(clip->duration(), 4.0, 1e-9);
  const Eigen::VectorXd jaw = clip->morphChannels[0].weights.col(findMorphTarget(scene.meshes[0], "jawOpen"));
  EXPECT_NEAR(jaw.maxCoeff(), 2.0 * take.weights.col(3).maxCoeff(), 1e-9);  // the gain of 2
  // Played in the timeline: the view follows the take.
  dock->setPlaying(true);
  EXPECT_EQ(w.timeline()->owner(), dock);
  w.timeline()->setPlaying(false);
  w.timeline()->setTime(1.0);
  Viewport* left = w.findChild<SplitView*>()->left();
  EXPECT_LT((left->scene().meshes[0].positions - animatedPositions(scene, 0, *clip, 1.0)).cwiseAbs().maxCoeff(), 1e-9);
  dock->setPlaying(false);
  EXPECT_NE(w.timeline()->owner(), dock);
  // Leaving the panel stops the take and gives the Timeline back.
  dock->show();
  dock->raise();
  QCoreApplication::processEvents();
  dock->setPlaying(true);
  ASSERT_EQ(w.timeline()->owner(), dock);
  for (QDockWidget* other : w.docks())
    if (other != dock && other->objectName() == QLatin1String("LandmarkDock")) other->raise();
  QCoreApplication::processEvents();
  EXPECT_NE(w.timeline()->owner(), dock);
  EXPECT_FALSE(w.timeline()->playing());
  // Saved and read back: the head is embedded with its shapes and the take.
  const std::string path = dir.file("p.mien");
  saveProject(path, doc->project());
  const Project back = loadProject(path);
  bool found = false;
  for (const Animation& a : back.find("template")->scene->animations) found = found || a.name == "performance";
  EXPECT_TRUE(found);
}

}  // namespace mien::widgets

namespace mien::widgets {

TEST(ExpressionsDock, ShapesComeFromFilesOfTheHeadInOtherPoses) {
  MainWindow w;
  ExpressionsDock* dock = showPanel(w);
  ASSERT_NE(dock, nullptr);
  Document* doc = w.document();
  const MeshPart head = templateHead(doc);
  const int before = static_cast<int>(head.morphTargets.size());
  test::TempDir dir;
  // As ICT-FaceKit ships its expressions: the head in a pose, one OBJ per expression.
  Scene pose;
  pose.meshes.push_back(head);
  pose.meshes[0].morphTargets.clear();
  pose.meshes[0].skin = {};
  pose.meshes[0].positions += 0.5 * head.morphTargets[0].deltas;
  exportScene(pose, dir.file("halfJaw.obj"));
  // And a file that is not this head.
  SampleHeadOptions o;
  o.tessellation = SampleTessellation::Target;
  exportScene(makeSampleHead(o).scene, dir.file("otherHead.obj"));
  const int steps = doc->undoStack()->count();
  EXPECT_EQ(dock->addShapesFromFiles(
                {QString::fromStdString(dir.file("halfJaw.obj")), QString::fromStdString(dir.file("otherHead.obj"))}),
            1);
  EXPECT_EQ(doc->undoStack()->count(), steps + 1);  // one step for the whole batch
  const int r = row(doc, "halfJaw");
  ASSERT_GE(r, 0);
  EXPECT_EQ(static_cast<int>(templateHead(doc).morphTargets.size()), before + 1);
  EXPECT_LT(
      (templateHead(doc).morphTargets[static_cast<size_t>(r)].deltas - 0.5 * head.morphTargets[0].deltas).cwiseAbs().maxCoeff(),
      1e-4);
  EXPECT_TRUE(dock->status()->text().contains("otherHead.obj")) << dock->status()->text().toStdString();
  EXPECT_TRUE(dock->status()->text().contains("vertices")) << dock->status()->text().toStdString();
  // Nothing usable: no step, the reason said.
  EXPECT_EQ(dock->addShapesFromFiles({QString::fromStdString(dir.file("missing.obj"))}), 0);
  EXPECT_EQ(doc->undoStack()->count(), steps + 1);
  EXPECT_TRUE(dock->status()->text().contains("missing.obj"));
  doc->undoStack()->undo();
  EXPECT_EQ(row(doc, "halfJaw"), -1);
}

}  // namespace mien::widgets
