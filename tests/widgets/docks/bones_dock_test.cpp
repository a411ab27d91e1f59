// The Bones panel on the sample head: Auto-Rig in the background as one undo step, the joint tree,
// weights colour map, posing preview, clips, re-rig from the bone-count slider, and the rig's export.
#include "widgets/docks/bones_dock.h"

#include "core/io/scene_io.h"
#include "tests/support/temp_dir.h"
#include "tests/widgets/widget_test_support.h"
#include "widgets/document/document.h"
#include "widgets/document/timeline.h"
#include "widgets/main_window.h"
#include "widgets/viewport/pose_tool.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>

#include <gtest/gtest.h>

namespace mien::widgets {

TEST(BonesDock, AutoRigIsOneUndoStepAndThePanelPosesAndPlaysTheRig) {
  MainWindow w;
  w.resize(1400, 800);
  w.show();
  ASSERT_TRUE(test::openSampleAndWait(w));
  auto* dock = w.findChild<BonesDock*>();
  ASSERT_NE(dock, nullptr);
  EXPECT_TRUE(dock->status()->text().contains("No rig yet"));
  QSignalSpy rigged(dock, &BonesDock::rigged);
  dock->autoRig();
  ASSERT_TRUE(rigged.wait(30000));
  ASSERT_TRUE(rigged.first().at(0).toBool());
  const SourceMesh* rig = w.document()->project().find("rig");
  ASSERT_NE(rig, nullptr);
  EXPECT_EQ(rig->scene->skeleton.joints.size(), 40u);  // 8 structural + 32 facial
  EXPECT_EQ(w.document()->undoStack()->count(), 1);
  EXPECT_TRUE(dock->status()->text().contains("40 joints"));
  // The view shows the rig; the tree holds every joint, nested under root.
  Viewport* left = w.splitView()->left();
  EXPECT_EQ(left->scene().skeleton.joints.size(), 40u);
  ASSERT_EQ(dock->joints()->topLevelItemCount(), 1);
  EXPECT_EQ(dock->joints()->topLevelItem(0)->text(0), "root");
  // Selecting the jaw colours by its weights and turning it opens the mouth in the preview.
  const auto jaw = dock->joints()->findItems("jaw", Qt::MatchExactly | Qt::MatchRecursive);
  ASSERT_EQ(jaw.size(), 1);
  dock->joints()->setCurrentItem(jaw.first());
  const MatrixX3d rest = rig->scene->meshes[0].positions;
  dock->poseSelected(25.0, 0.0, 0.0);
  const double moved = (left->scene().meshes[0].positions - rest).rowwise().norm().maxCoeff();
  EXPECT_GT(moved, 1.0);
  // That pose kept as a blend shape of the rig: one undo step; the shape is the pose.
  const MatrixX3d posed = left->scene().meshes[0].positions;
  const int before = w.document()->undoStack()->count();
  ASSERT_TRUE(dock->savePoseAsShape());
  EXPECT_EQ(w.document()->undoStack()->count(), before + 1);
  {
    const MeshPart& skin = w.document()->project().find("rig")->scene->meshes[0];
    ASSERT_FALSE(skin.morphTargets.empty());
    EXPECT_EQ(skin.morphTargets.back().name, "jaw_pose");
    EXPECT_LT((skin.positions + skin.morphTargets.back().deltas - posed).cwiseAbs().maxCoeff(), 1e-9);
  }
  w.document()->undoStack()->undo();
  rig = w.document()->project().find("rig");
  dock->joints()->setCurrentItem(dock->joints()->findItems("jaw", Qt::MatchExactly | Qt::MatchRecursive).first());
  dock->poseSelected(0.0, 0.0, 0.0);
  EXPECT_LT((left->scene().meshes[0].positions - rest).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_FALSE(dock->savePoseAsShape());  // no turn: nothing to keep
  EXPECT_TRUE(dock->status()->text().contains("turn it first"));
  // A clip at its middle moves the head.
  dock->showClip("head_turn", 0.75);
  EXPECT_GT((left->scene().meshes[0].positions - rest).rowwise().norm().maxCoeff(), 1.0);
  // Play Clip takes the shared timeline with the clip's length; scrubbing it poses the head.
  Timeline* timeline = w.timeline();
  dock->playClip("head_turn");
  EXPECT_EQ(timeline->owner(), dock);
  EXPECT_TRUE(timeline->playing());
  double clipLength = 0.0;
  for (const Animation& a : rig->scene->animations)
    if (a.name == "head_turn") clipLength = a.duration();
  EXPECT_EQ(timeline->frames(), static_cast<int>(std::lround(clipLength * timeline->fps())));
  timeline->setPlaying(false);
  timeline->setTime(0.0);
  const MatrixX3d atStart = left->scene().meshes[0].positions;
  timeline->setTime(0.75);
  EXPECT_GT((left->scene().meshes[0].positions - atStart).rowwise().norm().maxCoeff(), 1.0);
  timeline->release(dock);
  // Leaving the panel stops a clip and shows the rig at rest.
  dock->show();
  dock->raise();
  QCoreApplication::processEvents();
  dock->playClip("head_turn");
  timeline->setPlaying(false);
  timeline->setTime(0.75);
  ASSERT_EQ(timeline->owner(), dock);
  for (QDockWidget* other : w.docks())
    if (other->objectName() == QLatin1String("LandmarkDock")) other->raise();
  QCoreApplication::processEvents();
  EXPECT_NE(timeline->owner(), dock);
  EXPECT_LT((left->scene().meshes[0].positions - rest).cwiseAbs().maxCoeff(), 1e-9);
  dock->raise();
  QCoreApplication::processEvents();
  // Dragging the slider re-places the facial bones live in the view, off the GUI thread, without a
  // rig or an undo step; releasing it re-rigs in the background, the new bones in the view meanwhile.
  QSlider* slider = dock->boneSlider();
  const auto placed = [&] { return QTest::qWaitFor([&] { return !dock->placing(); }, 20000); };
  slider->setSliderDown(true);
  slider->setValue(20);
  ASSERT_TRUE(placed());
  EXPECT_EQ(left->scene().skeleton.joints.size(), 28u);
  EXPECT_EQ(left->scene().meshes[0].vertexCount(), rig->scene->meshes[0].vertexCount());
  EXPECT_GT(dock->lastPlacementMs(), 0.0);
  // Values asked faster than they are placed: the latest wins, the ones between are skipped.
  QSignalSpy shown(dock, &BonesDock::bonesShown);
  for (int v = 21; v <= 50; ++v) slider->setValue(v);
  ASSERT_TRUE(placed());
  EXPECT_EQ(left->scene().skeleton.joints.size(), 58u);
  ASSERT_GE(shown.count(), 1);
  EXPECT_LT(shown.count(), 30);
  EXPECT_EQ(shown.last().at(0).toInt(), 50);
  EXPECT_TRUE(dock->status()->text().contains("preview"));
  EXPECT_EQ(w.document()->undoStack()->index(), 1);  // the rig; the preview is no step (the pose shape was undone)
  EXPECT_EQ(w.document()->project().find("rig")->scene->skeleton.joints.size(), 40u);
  EXPECT_FALSE(dock->previewBoneCount(0));  // refused with the reason, the view left as it was
  EXPECT_TRUE(dock->status()->text().contains("Cannot place 0"));
  EXPECT_EQ(left->scene().skeleton.joints.size(), 58u);
  // Released at 16: the re-rig runs in the background, the view shows the 16 bones meanwhile; then
  // at once released at 12: the project ends with the 12-bone rig (a re-rig still running gives way
  // to the newer one: MainWindow's test).
  slider->setValue(16);
  slider->setSliderDown(false);  // the release
  EXPECT_TRUE(w.busy());
  ASSERT_TRUE(placed());
  EXPECT_EQ(left->scene().skeleton.joints.size(), 24u);  // the preview's (or the rig's, if it came in first)
  EXPECT_TRUE(dock->status()->text().contains("facial bones"));
  slider->setSliderDown(true);
  slider->setValue(12);
  slider->setSliderDown(false);
  const auto rigJoints = [&] { return w.document()->project().find("rig")->scene->skeleton.joints.size(); };
  ASSERT_TRUE(QTest::qWaitFor([&] { return !w.busy() && !dock->placing() && rigJoints() == 20u; }, 30000));
  EXPECT_EQ(left->scene().skeleton.joints.size(), 20u);
  EXPECT_FALSE(left->scene().meshes[0].skin.empty());  // the rig itself, weighted
  // The re-rigs are undo steps after the first rig; undo goes back to it.
  EXPECT_GE(w.document()->undoStack()->count(), 2);
  EXPECT_LE(w.document()->undoStack()->count(), 3);
  w.document()->undoStack()->setIndex(1);
  EXPECT_EQ(rigJoints(), 40u);
  // The rig exports like any mesh of the project, with its bones and clips.
  test::TempDir dir;
  QSignalSpy exported(&w, &MainWindow::exported);
  ExportSettings settings;
  settings.role = "rig";
  w.exportTo(QString::fromStdString(dir.file("rig.glb")), settings);
  ASSERT_TRUE(exported.wait(20000));
  ASSERT_TRUE(exported.first().at(0).toBool()) << exported.first().at(1).toString().toStdString();
  const Scene back = importScene(dir.file("rig.glb")).scene;
  EXPECT_EQ(back.skeleton.joints.size(), 40u);
  EXPECT_GE(back.animations.size(), 3u);
  // Undoing the rig leaves the panel empty and the view on the head again.
  w.document()->undoStack()->undo();
  EXPECT_EQ(w.document()->project().find("rig"), nullptr);
  EXPECT_TRUE(dock->status()->text().contains("No rig yet"));
  EXPECT_EQ(left->scene().skeleton.joints.size(), w.document()->project().find("template")->scene->skeleton.joints.size());
}

// Tools > Pose Bones: the rings sit on the selected joint; dragging the Z ring (seen head-on from
// the front) a quarter of the way round turns the joint by that angle, through the Z turn slider.
TEST(BonesDock, DraggingARingOfThePoseGizmoTurnsTheSelectedJoint) {
  MainWindow w;
  w.resize(1400, 800);
  w.show();
  ASSERT_TRUE(test::openSampleAndWait(w));
  auto* dock = w.findChild<BonesDock*>();
  QSignalSpy rigged(dock, &BonesDock::rigged);
  dock->autoRig();
  ASSERT_TRUE(rigged.wait(30000));
  w.setTool(MainWindow::Tool::Pose);
  auto* tool = static_cast<PoseTool*>(w.tool(MainWindow::Tool::Pose));
  Viewport* left = w.splitView()->left();
  left->viewFront();
  QCoreApplication::processEvents();
  // No joint selected: no rings, and a press says what to do.
  dock->joints()->setCurrentItem(nullptr);
  EXPECT_FALSE(dock->gizmo(*left));
  QSignalSpy refused(tool, &PoseTool::refused);
  QTest::mouseClick(left, Qt::LeftButton, {}, QPoint(left->width() / 2, left->height() / 2));
  EXPECT_EQ(refused.count(), 1);
  const auto jaw = dock->joints()->findItems("jaw", Qt::MatchExactly | Qt::MatchRecursive);
  ASSERT_EQ(jaw.size(), 1);
  dock->joints()->setCurrentItem(jaw.first());
  ASSERT_TRUE(dock->gizmo(*left));
  EXPECT_FALSE(dock->gizmo(*w.splitView()->right()));  // only in the view showing the rig
  const std::vector<QPointF> ring = tool->ringOnScreen(*left, 2);
  ASSERT_EQ(ring.size(), 65u);
  // A press off the rings does nothing (inside the Z ring, off the X and Y rings seen edge-on).
  const QPointF centre = left->project(dock->gizmo(*left)->centre);
  const double radius = QLineF(centre, ring[0]).length();
  ASSERT_GT(radius, 30.0);
  const QPoint inside = (centre + QPointF(0.35 * radius, 0.35 * radius)).toPoint();
  QTest::mousePress(left, Qt::LeftButton, {}, inside);
  EXPECT_EQ(tool->active(), -1);
  QTest::mouseRelease(left, Qt::LeftButton, {}, inside);
  const MatrixX3d rest = left->scene().meshes[0].positions;
  // From a point of the Z ring away from where the X and Y rings (edge-on lines) cross it.
  QTest::mousePress(left, Qt::LeftButton, {}, ring[4].toPoint());
  ASSERT_EQ(tool->active(), 2);
  for (int i = 5; i <= 12; ++i) {  // 8 of 64 steps: 45 degrees along the ring
    const QPointF p = ring[static_cast<size_t>(i)];
    QMouseEvent move(QEvent::MouseMove, p, left->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, {});
    QApplication::sendEvent(left, &move);
  }
  QTest::mouseRelease(left, Qt::LeftButton, {}, ring[12].toPoint());
  EXPECT_EQ(tool->active(), -1);
  EXPECT_NEAR(dock->turnSlider(2)->value(), 45, 3);
  EXPECT_EQ(dock->turnSlider(0)->value(), 0);
  EXPECT_EQ(dock->turnSlider(1)->value(), 0);
  EXPECT_GT((left->scene().meshes[0].positions - rest).rowwise().norm().maxCoeff(), 1.0);
  // The other rings follow the turn (gimbal): the X ring's axis is still X after a Z turn, the Y one too.
  EXPECT_NEAR(dock->gizmo(*left)->axes[0].dot(Vec3::UnitX()), 1.0, 1e-9);
}

TEST(BonesDock, TheDendrogramShowsTheDepthMergesAndAClickChoosesTheHeadGroups) {
  MainWindow w;
  w.resize(1400, 800);
  w.show();
  ASSERT_TRUE(test::openSampleAndWait(w));
  auto* dock = w.findChild<BonesDock*>();
  dock->raise();
  EXPECT_TRUE(dock->dendrogram()->heights().empty());
  QSignalSpy rigged(dock, &BonesDock::rigged);
  dock->autoRig();
  ASSERT_TRUE(rigged.wait(30000));
  const std::vector<double> heights = dock->dendrogram()->heights();
  ASSERT_EQ(heights.size(), 12u);
  for (size_t k = 1; k < heights.size(); ++k) EXPECT_LE(heights[k], heights[k - 1]);  // fewer groups, higher merges
  // A click on the bar of 5 groups re-rigs with 5 depth groups, as a new undo step.
  QCoreApplication::processEvents();
  DendrogramView* view = dock->dendrogram();
  ASSERT_GT(view->width(), 40);
  const double bar = (view->width() - 8) / 12.0;
  QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(static_cast<int>(4 + 4.5 * bar), view->height() / 2));
  ASSERT_TRUE(rigged.wait(30000));
  EXPECT_EQ(w.document()->undoStack()->count(), 2);
  EXPECT_EQ(w.document()->project().find("rig")->scene->skeleton.joints.size(), 40u);
  const std::vector<double> second = dock->dendrogram()->heights();
  const QString secondStatus = dock->status()->text();
  // Undo goes back to the first rig: its own plot and notes, exactly as when it was made.
  w.document()->undoStack()->undo();
  EXPECT_EQ(dock->dendrogram()->heights(), heights);
  EXPECT_EQ(dock->joints()->topLevelItemCount() > 0, true);
  // Redo: the second rig's again (the plot was empty here after a redo before).
  w.document()->undoStack()->redo();
  EXPECT_EQ(dock->dendrogram()->heights(), second);
  EXPECT_EQ(dock->status()->text(), secondStatus);
  // Undo to before any rig: no plot, no notes, no joints.
  w.document()->undoStack()->setIndex(0);
  EXPECT_TRUE(dock->dendrogram()->heights().empty());
  EXPECT_EQ(dock->joints()->topLevelItemCount(), 0);
  EXPECT_FALSE(dock->status()->text().contains("Note"));
}

}  // namespace mien::widgets
