// The Detail panel on the sample head: a region from the selection, pattern edits as undo steps that
// merge, grow / shrink / mirror, the live preview on the subdivided region, a refused formula, the
// bake into the project's Detail mesh and its export.
#include "widgets/docks/detail_dock.h"

#include "widgets/docks/bones_dock.h"

#include "core/detail/region.h"
#include "core/io/scene_io.h"
#include "core/spatial/point_index.h"
#include "tests/support/temp_dir.h"
#include "tests/widgets/widget_test_support.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/document/timeline.h"
#include "widgets/main_window.h"
#include "widgets/viewport/layer_tool.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

namespace mien::widgets {

namespace {
// A patch of the sample head's forehead, as the vertex tools would select it.
VertexRegion foreheadPatch(const MeshPart& head) {
  const Vec3 top = head.positions.colwise().maxCoeff().transpose();
  const int forehead = PointIndex(head.positions).nearest(Vec3(0.0, 0.6 * top.y(), top.z()));
  return regionAround(head, head.positions.row(forehead).transpose(), 0.25 * top.y(), "patch");
}
// The main window on the sample head with the Detail panel in front; null when either fails.
DetailDock* showDetailPanel(MainWindow& w) {
  w.resize(1400, 800);
  w.show();
  if (!test::openSampleAndWait(w)) return nullptr;
  auto* dock = w.findChild<DetailDock*>();
  if (!dock) return nullptr;
  dock->raise();
  QCoreApplication::processEvents();
  return dock;
}
}  // namespace

TEST(DetailDock, RegionsPatternsPreviewAndBakeWithUndo) {
  MainWindow w;
  DetailDock* dock = showDetailPanel(w);
  ASSERT_NE(dock, nullptr);
  Document* doc = w.document();
  QUndoStack* undo = doc->undoStack();
  // Without a selection: refused, with the reason.
  EXPECT_FALSE(dock->addRegionFromSelection());
  EXPECT_TRUE(dock->status()->text().contains("Select at least 3 vertices"));
  // A forehead patch selected as the vertex tools would.
  const MeshPart& head = doc->project().find("template")->scene->meshes[0];
  const VertexRegion patch = foreheadPatch(head);
  Selection sel;
  sel.role = "template";
  sel.part = 0;
  sel.vertices = patch.vertices;
  undo->push(new SelectionCommand(doc, sel, false, "select"));
  const int before = undo->count();
  ASSERT_TRUE(dock->addRegionFromSelection());
  EXPECT_EQ(undo->count(), before + 1);
  ASSERT_EQ(dock->regions().size(), 1u);
  EXPECT_EQ(dock->regions()[0].region.vertices, patch.vertices);
  EXPECT_EQ(dock->regionList()->count(), 1);
  // The preview shows the subdivided, displaced region in the template view.
  Viewport* left = w.splitView()->left();
  dock->setTime(0.5);
  ASSERT_GT(left->scene().meshes[0].vertexCount(), head.vertexCount());
  const MatrixX3d shown = left->scene().meshes[0].positions.topRows(head.vertexCount());
  EXPECT_GT((shown - head.positions).rowwise().norm().maxCoeff(), 1e-4);
  dock->setTime(0.0);  // intensity 0 at the start: the rest shape
  EXPECT_LT((left->scene().meshes[0].positions.topRows(head.vertexCount()) - head.positions).cwiseAbs().maxCoeff(), 1e-12);
  // Edits: a run of amplitude changes is one undo step; another field is another.
  const int edits = undo->count();
  dock->amplitudeBox()->setValue(3.0);
  dock->amplitudeBox()->setValue(3.5);
  EXPECT_EQ(undo->count(), edits + 1);
  EXPECT_NEAR(dock->regions()[0].patterns[0].amplitude, 0.0035, 1e-12);
  dock->validBox()->setValue(40.0);
  EXPECT_EQ(undo->count(), edits + 2);
  EXPECT_EQ(dock->regions()[0].options.validPercent, 40.0);
  undo->undo();
  EXPECT_EQ(dock->regions()[0].options.validPercent, 100.0);
  // A formula that does not parse is not applied, and says why.
  dock->patternBox()->setCurrentIndex(6);  // Formula
  dock->formulaEdit()->setText("sin(x");
  emit dock->formulaEdit()->returnPressed();
  EXPECT_TRUE(dock->status()->text().contains("Not applied")) << dock->status()->text().toStdString();
  dock->formulaEdit()->setText("alpha * sin(10 * x) * t");
  emit dock->formulaEdit()->returnPressed();
  EXPECT_EQ(dock->regions()[0].patterns[0].kind, PatternKind::Formula);
  EXPECT_EQ(dock->regions()[0].patterns[0].formula, "alpha * sin(10 * x) * t");
  // Driven by the jaw's turn in the sample's clip: closed at 0 s, open at 0.9 s.
  const int jawDriver = dock->driverBox()->findData(QStringLiteral("joint:jaw"));
  ASSERT_GE(jawDriver, 0);
  dock->driverBox()->setCurrentIndex(jawDriver);
  dock->setTime(0.0);
  EXPECT_LT((left->scene().meshes[0].positions.topRows(head.vertexCount()) - head.positions).cwiseAbs().maxCoeff(), 1e-12);
  dock->setTime(0.9);
  EXPECT_GT((left->scene().meshes[0].positions.topRows(head.vertexCount()) - head.positions).rowwise().norm().maxCoeff(), 1e-4);
  dock->driverBox()->setCurrentIndex(0);
  // Grow, shrink, mirror.
  dock->regionList()->setCurrentRow(0);
  dock->growCurrent(1);
  EXPECT_GT(dock->regions()[0].region.vertices.size(), patch.vertices.size());
  dock->growCurrent(-1);
  EXPECT_EQ(dock->regions()[0].region.vertices.size(), patch.vertices.size());
  dock->mirrorCurrent();
  ASSERT_EQ(dock->regions().size(), 2u);
  EXPECT_EQ(dock->regions()[1].region.name, dock->regions()[0].region.name + "_mirror");
  // Bake: the project's Detail mesh with one morph target per frame, exported like any mesh.
  QSignalSpy baked(dock, &DetailDock::baked);
  dock->bake();
  ASSERT_TRUE(baked.wait(30000));
  ASSERT_TRUE(baked.first().at(0).toBool());
  const SourceMesh* detail = doc->project().find("detail");
  ASSERT_NE(detail, nullptr);
  EXPECT_EQ(detail->scene->meshes[0].morphTargets.size(), head.morphTargets.size() + 24);
  test::TempDir dir;
  QSignalSpy exported(&w, &MainWindow::exported);
  ExportSettings settings;
  settings.role = "detail";
  w.exportTo(QString::fromStdString(dir.file("detail.glb")), settings);
  ASSERT_TRUE(exported.wait(20000));
  ASSERT_TRUE(exported.first().at(0).toBool()) << exported.first().at(1).toString().toStdString();
  EXPECT_EQ(importScene(dir.file("detail.glb")).scene.meshes[0].morphTargets.size(), head.morphTargets.size() + 24);
  // Behind another tab the panel gives the template view back.
  w.findChild<BonesDock*>()->raise();
  QCoreApplication::processEvents();
  EXPECT_FALSE(dock->shown());
  EXPECT_EQ(left->scene().meshes[0].vertexCount(), head.vertexCount());
  dock->raise();
  QCoreApplication::processEvents();
  EXPECT_GT(left->scene().meshes[0].vertexCount(), head.vertexCount());
  // Undo the bake, then every region away.
  undo->undo();
  EXPECT_EQ(doc->project().find("detail"), nullptr);
  dock->regionList()->setCurrentRow(1);
  dock->removeCurrent();
  dock->regionList()->setCurrentRow(0);
  dock->removeCurrent();
  EXPECT_TRUE(dock->regions().empty());
  EXPECT_TRUE(dock->status()->text().contains("No regions"));
}

TEST(DetailDock, PlaysInTheSharedTimelineAndGivesTheViewBackToAnotherPanel) {
  MainWindow w;
  DetailDock* dock = showDetailPanel(w);
  ASSERT_NE(dock, nullptr);
  Document* doc = w.document();
  const MeshPart& head = doc->project().find("template")->scene->meshes[0];
  Selection sel{"template", 0, foreheadPatch(head).vertices, {}};
  doc->undoStack()->push(new SelectionCommand(doc, sel, false, "select"));
  Timeline* timeline = w.timeline();
  EXPECT_EQ(timeline->owner(), nullptr);  // nothing to play yet
  ASSERT_TRUE(dock->addRegionFromSelection());
  EXPECT_EQ(timeline->owner(), dock);
  // Scrubbing the timeline moves the preview; its frames are what Bake makes.
  Viewport* left = w.splitView()->left();
  timeline->setTime(0.0);
  const MatrixX3d rest = left->scene().meshes[0].positions;
  timeline->setTime(0.5);
  EXPECT_GT((left->scene().meshes[0].positions - rest).cwiseAbs().maxCoeff(), 1e-6);
  timeline->setFrames(12);
  QSignalSpy baked(dock, &DetailDock::baked);
  dock->bake();
  ASSERT_TRUE(baked.wait(30000));
  EXPECT_EQ(doc->project().find("detail")->scene->meshes[0].morphTargets.size(), head.morphTargets.size() + 12);
  // Maps of the patterns at the timeline's time, in the background; a wrong extension is refused at once.
  test::TempDir maps;
  QSignalSpy mapsBaked(dock, &DetailDock::mapsBaked);
  dock->bakeMaps(QString::fromStdString(maps.file("face.jpg")), 64);
  EXPECT_TRUE(dock->status()->text().contains(".png or .exr"));
  ASSERT_EQ(mapsBaked.count(), 1);
  EXPECT_FALSE(mapsBaked.takeFirst().at(0).toBool());
  dock->bakeMaps(QString::fromStdString(maps.file("face_normal.png")), 256);
  ASSERT_TRUE(mapsBaked.wait(30000));
  EXPECT_TRUE(mapsBaked.first().at(0).toBool());
  EXPECT_TRUE(std::filesystem::exists(maps.file("face_normal.png")));
  EXPECT_TRUE(std::filesystem::exists(maps.file("face_displacement.png")));
  EXPECT_FALSE(std::filesystem::exists(maps.file("face.jpg")));
  // Another panel takes the timeline: the template view shows the head as it is, and scrubbing
  // leaves it alone.
  QObject other;
  timeline->claim(&other, "Other");
  EXPECT_EQ(left->scene().meshes[0].vertexCount(), head.vertexCount());
  timeline->setTime(0.2);
  EXPECT_EQ(left->scene().meshes[0].vertexCount(), head.vertexCount());
  // Raising the panel again takes it back.
  w.findChild<BonesDock*>()->raise();
  QCoreApplication::processEvents();
  dock->raise();
  QCoreApplication::processEvents();
  EXPECT_EQ(timeline->owner(), dock);
  EXPECT_GT(left->scene().meshes[0].vertexCount(), head.vertexCount());
}

namespace {
void dragInView(Viewport* view, QPointF from, QPointF to, Qt::KeyboardModifiers mods = {}) {
  QTest::mousePress(view, Qt::LeftButton, mods, from.toPoint());
  for (int k = 1; k <= 10; ++k) {
    const QPointF p = from + (to - from) * k / 10.0;
    QMouseEvent move(QEvent::MouseMove, p, view->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, mods);
    QApplication::sendEvent(view, &move);
  }
  QTest::mouseRelease(view, Qt::LeftButton, mods, to.toPoint());
}
}  // namespace

TEST(DetailDock, TheLayerGizmoMovesTurnsAndScalesThePatternLayer) {
  MainWindow w;
  DetailDock* dock = showDetailPanel(w);
  ASSERT_NE(dock, nullptr);
  Document* doc = w.document();
  QUndoStack* undo = doc->undoStack();
  const MeshPart& head = doc->project().find("template")->scene->meshes[0];
  Selection sel{"template", 0, foreheadPatch(head).vertices, {}};
  undo->push(new SelectionCommand(doc, sel, false, "select"));
  w.setTool(MainWindow::Tool::Layer);
  auto* tool = static_cast<LayerTool*>(w.tool(MainWindow::Tool::Layer));
  Viewport* left = w.splitView()->left();
  // Without a region the tool says what to do.
  QSignalSpy refused(tool, &LayerTool::refused);
  QTest::mouseClick(left, Qt::LeftButton, {}, left->rect().center());
  EXPECT_EQ(refused.count(), 1);
  ASSERT_TRUE(dock->addRegionFromSelection());
  dock->setTime(0.5);
  left->viewFront();
  QCoreApplication::processEvents();
  std::optional<LayerGizmo> g = dock->layerGizmo();
  ASSERT_TRUE(g.has_value());
  // Seen from the front the layer's x axis points right on the screen and its y axis up.
  const QPointF c = left->project(g->centre), ax = left->project(g->centre + g->axisX) - c,
                ay = left->project(g->centre + g->axisY) - c;
  ASSERT_GT(ax.x(), 5.0);
  ASSERT_LT(ay.y(), -5.0);
  EXPECT_EQ(tool->modeAt(*left, c, {}), LayerTool::Mode::Move);
  // Move: a drag by a quarter of the half-width to the right is +0.25 in x, one undo step.
  const int before = undo->count();
  dragInView(left, c, c + 0.25 * ax);
  EXPECT_EQ(undo->count(), before + 1);
  EXPECT_NEAR(dock->regions()[0].layer.offsetX, 0.25, 0.03);
  EXPECT_NEAR(dock->regions()[0].layer.offsetY, 0.0, 0.03);
  // The square follows: its centre is where the drag ended.
  g = dock->layerGizmo();
  EXPECT_LT(QLineF(left->project(g->centre), c + 0.25 * ax).length(), 3.0);
  // Turn: Shift+drag a quarter turn counter-clockwise on the screen about the centre.
  const QPointF c2 = left->project(g->centre);
  const double r = 0.8 * std::hypot(ax.x(), ax.y());
  QTest::mousePress(left, Qt::LeftButton, Qt::ShiftModifier, (c2 + QPointF(r, 0)).toPoint());
  for (int k = 1; k <= 12; ++k) {
    const double a = std::numbers::pi / 2 * k / 12;
    const QPointF p = c2 + QPointF(r * std::cos(a), -r * std::sin(a));
    QMouseEvent move(QEvent::MouseMove, p, left->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, Qt::ShiftModifier);
    QApplication::sendEvent(left, &move);
  }
  QTest::mouseRelease(left, Qt::LeftButton, Qt::ShiftModifier, (c2 + QPointF(0, -r)).toPoint());
  EXPECT_EQ(undo->count(), before + 2);
  EXPECT_NEAR(dock->regions()[0].layer.rotation, 90.0, 4.0);
  // The pattern's origin stayed put while the layer turned about it.
  EXPECT_LT(QLineF(left->project(dock->layerGizmo()->centre), c2).length(), 3.0);
  // Scale: Ctrl+drag away to twice the distance doubles the layer.
  dragInView(left, c2 + QPointF(20, 0), c2 + QPointF(40, 0), Qt::ControlModifier);
  EXPECT_NEAR(dock->regions()[0].layer.scale, 2.0, 0.1);
  EXPECT_LT(QLineF(left->project(dock->layerGizmo()->centre), c2).length(), 3.0);
  EXPECT_NEAR(dock->layerScaleBox()->value(), dock->regions()[0].layer.scale, 0.005);  // the panel follows (2 decimals)
  EXPECT_EQ(undo->count(), before + 3);
  undo->undo();
  EXPECT_NEAR(dock->regions()[0].layer.scale, 1.0, 1e-12);
}

TEST(DetailDock, SeveralPatternsPerRegionAddRemoveReorderEnable) {
  MainWindow w;
  DetailDock* dock = showDetailPanel(w);
  ASSERT_NE(dock, nullptr);
  Document* doc = w.document();
  QUndoStack* undo = doc->undoStack();
  const MeshPart& head = doc->project().find("template")->scene->meshes[0];
  Selection sel{"template", 0, foreheadPatch(head).vertices, {}};
  undo->push(new SelectionCommand(doc, sel, false, "select"));
  // Without a region there is nothing to add a pattern to.
  dock->addPattern();
  EXPECT_TRUE(dock->status()->text().contains("Add a region first"));
  ASSERT_TRUE(dock->addRegionFromSelection());
  ASSERT_EQ(dock->patternList()->count(), 1);
  Viewport* left = w.splitView()->left();
  dock->setTime(0.5);
  const MatrixX3d one = left->scene().meshes[0].positions;
  // A second pattern: a frown; the controls now edit it, not the first.
  const int steps = undo->count();
  dock->addPattern();
  EXPECT_EQ(undo->count(), steps + 1);
  ASSERT_EQ(dock->regions()[0].patterns.size(), 2u);
  EXPECT_EQ(dock->patternList()->currentRow(), 1);
  dock->patternBox()->setCurrentIndex(3);  // Frown
  dock->amplitudeBox()->setValue(2.0);
  ASSERT_EQ(dock->regions()[0].patterns.size(), 2u);
  EXPECT_EQ(dock->regions()[0].patterns[0].kind, PatternKind::ForeheadWrinkles);
  EXPECT_NEAR(dock->regions()[0].patterns[0].amplitude, DetailPattern{}.amplitude, 1e-12);
  EXPECT_EQ(dock->regions()[0].patterns[1].kind, PatternKind::Frown);
  EXPECT_NEAR(dock->regions()[0].patterns[1].amplitude, 0.002, 1e-12);
  EXPECT_TRUE(dock->regionList()->item(0)->text().contains("+")) << dock->regionList()->item(0)->text().toStdString();
  // The preview sums both: it differs from the forehead pattern alone.
  dock->setTime(0.5);
  const MatrixX3d both = left->scene().meshes[0].positions;
  ASSERT_EQ(both.rows(), one.rows());
  EXPECT_GT((both - one).cwiseAbs().maxCoeff(), 1e-6);
  // Untick the frown: the preview is the forehead pattern's again; one undo step brings it back.
  dock->patternList()->item(1)->setCheckState(Qt::Unchecked);
  EXPECT_FALSE(dock->regions()[0].patterns[1].enabled);
  dock->setTime(0.5);
  EXPECT_LT((left->scene().meshes[0].positions - one).cwiseAbs().maxCoeff(), 1e-12);
  undo->undo();
  EXPECT_TRUE(dock->regions()[0].patterns[1].enabled);
  EXPECT_EQ(dock->patternList()->item(1)->checkState(), Qt::Checked);
  // Reorder: the frown goes first; Up at the top does nothing.
  dock->patternList()->setCurrentRow(1);
  dock->movePattern(-1);
  EXPECT_EQ(dock->regions()[0].patterns[0].kind, PatternKind::Frown);
  EXPECT_EQ(dock->patternList()->currentRow(), 0);
  const int atTop = undo->count();
  dock->movePattern(-1);
  EXPECT_EQ(undo->count(), atTop);
  // The layer's scale and the border falloff are the region's.
  dock->setTime(0.5);
  const MatrixX3d fitted = left->scene().meshes[0].positions;
  dock->layerScaleBox()->setValue(2.0);
  dock->falloffBox()->setValue(0.1);
  EXPECT_EQ(dock->regions()[0].layer.scale, 2.0);
  EXPECT_EQ(dock->regions()[0].options.dampingWidth, 0.1);
  dock->setTime(0.5);
  EXPECT_GT((left->scene().meshes[0].positions - fitted).cwiseAbs().maxCoeff(), 1e-6);
  // Remove the frown; the last pattern stays (the status says why).
  dock->removePattern();
  ASSERT_EQ(dock->regions()[0].patterns.size(), 1u);
  EXPECT_EQ(dock->regions()[0].patterns[0].kind, PatternKind::ForeheadWrinkles);
  dock->removePattern();
  EXPECT_EQ(dock->regions()[0].patterns.size(), 1u);
  EXPECT_TRUE(dock->status()->text().contains("at least one pattern"));
}

}  // namespace mien::widgets
