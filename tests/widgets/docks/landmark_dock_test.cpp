// The Landmarks panel and the Place Landmarks tool, driven as a rigger does: click, drag, mirror,
// suggest, import and export, each one undo step.
#include "widgets/docks/landmark_dock.h"

#include "core/io/landmarks_io.h"
#include "core/sample/sample_head.h"
#include "tests/support/temp_dir.h"
#include "widgets/document/document.h"
#include "widgets/main_window.h"
#include "widgets/viewport/landmark_tool.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QFileInfo>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QTreeWidget>

#include <gtest/gtest.h>

#include <cmath>

namespace mien::widgets {

namespace {
struct Heads {
  SampleHead tmpl, target;
  Heads() {
    SampleHeadOptions o;
    o.rig = false;
    tmpl = makeSampleHead(o);
    o.tessellation = SampleTessellation::Target;
    o.identity = sampleTargetIdentity();
    target = makeSampleHead(o);
  }
};

const Landmark* named(const std::vector<Landmark>& ls, const std::string& n) {
  for (const auto& l : ls)
    if (l.name == n) return &l;
  return nullptr;
}

const Landmark* placed(const Document& doc, const std::string& role, const std::string& n) {
  const auto it = doc.project().landmarks.find(role);
  return it == doc.project().landmarks.end() ? nullptr : named(it->second.landmarks, n);
}

// A window showing both heads without landmarks, the tool active, front views.
struct Fixture {
  Heads heads;
  MainWindow w;
  LandmarkDock* dock = nullptr;
  Fixture() {
    w.resize(1400, 800);
    w.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&w));
    Project p;
    p.setMesh({"template", "", true, std::make_shared<const Scene>(heads.tmpl.scene)});
    p.setMesh({"target", "", true, std::make_shared<const Scene>(heads.target.scene)});
    w.document()->reset(std::move(p), QString());
    w.setTool(MainWindow::Tool::Landmarks);
    dock = w.findChild<LandmarkDock*>();
    for (Viewport* v : w.splitView()->viewports()) {
      v->viewFront();
      v->frameAll();
    }
    w.splitView()->setLinked(false);
  }
  QPoint at(Viewport* v, const SampleHead& h, const char* name) const {
    return v->project(h.scene.meshes[0].positions.row(named(h.landmarks, name)->vertex)).toPoint();
  }
};
}  // namespace

TEST(LandmarkDock, AClickPlacesTheActiveLandmarkAndTheNextOneBecomesActive) {
  Fixture f;
  ASSERT_NE(f.dock, nullptr);
  Viewport* left = f.w.splitView()->left();
  f.dock->setActive("nose_tip");
  EXPECT_EQ(static_cast<LandmarkTool*>(f.w.tool(MainWindow::Tool::Landmarks))->active(), "nose_tip");
  QTest::mouseClick(left, Qt::LeftButton, {}, f.at(left, f.heads.tmpl, "nose_tip"));
  const Landmark* nose = placed(*f.w.document(), "template", "nose_tip");
  ASSERT_NE(nose, nullptr);
  const Vec3 truth = f.heads.tmpl.scene.meshes[0].positions.row(named(f.heads.tmpl.landmarks, "nose_tip")->vertex);
  EXPECT_LT((nose->position - truth).norm(), 0.6);
  EXPECT_EQ(f.w.document()->undoStack()->count(), 1);
  // The next landmark of the schema not yet placed on the template is active now.
  const auto* tool = static_cast<LandmarkTool*>(f.w.tool(MainWindow::Tool::Landmarks));
  EXPECT_EQ(tool->active(), "nose_wing_L");
  EXPECT_EQ(left->markers().size(), 1u);

  // Dragging the marker moves the landmark; the whole drag is one undo step.
  const QPoint from = left->project(nose->position).toPoint();
  const int vertexBefore = nose->vertex;
  QTest::mousePress(left, Qt::LeftButton, {}, from);
  for (int i = 1; i <= 6; ++i) {
    const QPoint p = from + QPoint(0, 6 * i);
    QMouseEvent move(QEvent::MouseMove, QPointF(p), left->mapToGlobal(QPointF(p)), Qt::NoButton, Qt::LeftButton, {});
    QApplication::sendEvent(left, &move);
  }
  QTest::mouseRelease(left, Qt::LeftButton, {}, from + QPoint(0, 36));
  EXPECT_NE(placed(*f.w.document(), "template", "nose_tip")->vertex, vertexBefore);
  EXPECT_EQ(f.w.document()->undoStack()->count(), 2);
  EXPECT_EQ(tool->active(), "nose_tip");  // grabbing a marker makes its landmark active
  f.w.document()->undoStack()->undo();
  EXPECT_EQ(placed(*f.w.document(), "template", "nose_tip")->vertex, vertexBefore);
  f.w.document()->undoStack()->undo();
  EXPECT_EQ(placed(*f.w.document(), "template", "nose_tip"), nullptr);
}

TEST(LandmarkDock, MirrorAndSuggestFillTheRest) {
  Fixture f;
  Viewport* right = f.w.splitView()->right();
  // Four landmarks on the target by clicking, the template's all imported from a file.
  for (const char* name : {"nose_tip", "chin", "eye_outer_L", "eye_outer_R"}) {
    f.dock->setActive(name);
    QTest::mouseClick(right, Qt::LeftButton, {}, f.at(right, f.heads.target, name));
    ASSERT_NE(placed(*f.w.document(), "target", name), nullptr) << name;
    EXPECT_LT((placed(*f.w.document(), "target", name)->position - named(f.heads.target.landmarks, name)->position).norm(), 0.6)
        << name;
  }
  test::TempDir dir;
  saveLandmarks(dir.file("t.json"), {"mien-face-25", f.heads.tmpl.landmarks});
  EXPECT_TRUE(f.dock->importFile("template", QString::fromStdString(dir.file("t.json"))).isEmpty());
  const int steps = f.w.document()->undoStack()->count();
  const int added = f.dock->suggestFromOther("target");
  EXPECT_EQ(added, static_cast<int>(f.heads.tmpl.landmarks.size()) - 4);
  EXPECT_EQ(f.w.document()->undoStack()->count(), steps + 1);
  const double diag = f.heads.target.scene.bounds().diagonal();
  for (const auto& l : f.heads.target.landmarks)
    EXPECT_LT((placed(*f.w.document(), "target", l.name)->position - l.position).norm(), 0.08 * diag) << l.name;
  // Mirror: remove the right-side landmarks of the template by importing only the left ones.
  std::vector<Landmark> left;
  for (const auto& l : f.heads.tmpl.landmarks)
    if (l.name.back() != 'R') left.push_back(l);
  saveLandmarks(dir.file("left.json"), {"mien-face-25", left});
  EXPECT_TRUE(f.dock->importFile("template", QString::fromStdString(dir.file("left.json"))).isEmpty());
  EXPECT_EQ(placed(*f.w.document(), "template", "eye_outer_R"), nullptr);
  EXPECT_GT(f.dock->suggestMirror("template"), 5);
  EXPECT_NE(placed(*f.w.document(), "template", "eye_outer_R"), nullptr);
  EXPECT_EQ(f.dock->suggestMirror("template"), 0);  // nothing left to mirror
}

TEST(LandmarkDock, ImportRefusesBadFilesAndExportRoundTrips) {
  Fixture f;
  test::TempDir dir;
  test::writeText(dir.file("broken.json"), "{\"schema\": 1");
  const Project before = f.w.document()->project();
  EXPECT_FALSE(f.dock->importFile("template", QString::fromStdString(dir.file("broken.json"))).isEmpty());
  test::writeText(dir.file("range.json"), R"({"schema":"x","landmarks":[{"name":"nose_tip","vertex":99999999}]})");
  const QString range = f.dock->importFile("template", QString::fromStdString(dir.file("range.json")));
  EXPECT_TRUE(range.contains("99999999")) << range.toStdString();
  EXPECT_TRUE(f.w.document()->project() == before);                                                       // nothing changed
  EXPECT_FALSE(f.dock->exportFile("template", QString::fromStdString(dir.file("none.json"))).isEmpty());  // no landmarks yet
  saveLandmarks(dir.file("t.json"), {"mien-face-25", f.heads.tmpl.landmarks});
  ASSERT_TRUE(f.dock->importFile("template", QString::fromStdString(dir.file("t.json"))).isEmpty());
  ASSERT_TRUE(f.dock->exportFile("template", QString::fromStdString(dir.file("out.json"))).isEmpty());
  const LandmarkSet back = loadLandmarks(dir.file("out.json"));
  EXPECT_EQ(back.landmarks.size(), f.heads.tmpl.landmarks.size());
  EXPECT_EQ(back.schema, "mien-face-25");
  // Every schema landmark shows as placed in the template column.
  EXPECT_EQ(f.dock->names().size(), 25u);

  // MeshLab's picked points hold positions: each landmark comes back where its vertex is.
  ASSERT_TRUE(f.dock->exportFile("template", QString::fromStdString(dir.file("out.pp"))).isEmpty());
  ASSERT_TRUE(f.dock->importFile("target", QString::fromStdString(dir.file("out.pp"))).isEmpty());
  const MatrixX3d& V = f.heads.tmpl.scene.meshes[0].positions;
  const LandmarkSet pp = loadLandmarks(dir.file("out.pp"));
  for (const Landmark& l : pp.landmarks)
    EXPECT_LT((l.position - V.row(named(f.heads.tmpl.landmarks, l.name)->vertex).transpose()).norm(), 1e-9) << l.name;
  // CSV keeps the vertices.
  ASSERT_TRUE(f.dock->exportFile("template", QString::fromStdString(dir.file("out.csv"))).isEmpty());
  EXPECT_EQ(loadLandmarks(dir.file("out.csv")).landmarks[0].vertex, f.heads.tmpl.landmarks[0].vertex);
  // The sample's 25 are not ICT's 68: that form is refused with the reason, nothing written.
  const QString ict =
      f.dock->exportFile("template", QString::fromStdString(dir.file("vertex_indices.json")), LandmarkFormat::IctIndices);
  EXPECT_TRUE(ict.contains("68")) << ict.toStdString();
  EXPECT_FALSE(QFileInfo::exists(QString::fromStdString(dir.file("vertex_indices.json"))));
}

}  // namespace mien::widgets

namespace mien::widgets {

TEST(LandmarkDock, ChoosingARowArmsThePlaceToolAndRowsAreRemovedTogether) {
  Fixture f;
  Document* doc = f.w.document();
  Project p = doc->project();
  p.landmarks["template"] = {"mien-face-25", f.heads.tmpl.landmarks};
  doc->reset(std::move(p), QString());
  const int all = static_cast<int>(f.heads.tmpl.landmarks.size());
  f.w.setTool(MainWindow::Tool::SelectVertices);
  QTreeWidget* list = f.dock->list();
  auto rowAt = [&](int i) { return list->visualItemRect(list->topLevelItem(i)).center(); };
  // A click on a row makes it active and arms the place tool.
  QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, rowAt(2));
  EXPECT_EQ(f.w.splitView()->left()->tool(), f.w.tool(MainWindow::Tool::Landmarks));
  const auto* tool = static_cast<LandmarkTool*>(f.w.tool(MainWindow::Tool::Landmarks));
  EXPECT_EQ(tool->active(), list->topLevelItem(2)->text(0).toStdString());
  // Shift+click selects a run of rows; Remove takes them all, in one step.
  QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::ShiftModifier, rowAt(5));
  ASSERT_EQ(f.dock->selectedNames().size(), 4u);
  const std::vector<std::string> chosen = f.dock->selectedNames();
  QPushButton* remove = nullptr;
  QPushButton* clear = nullptr;
  for (QPushButton* b : f.dock->findChildren<QPushButton*>()) {
    if (b->text() == LandmarkDock::tr("Remove")) remove = b;
    if (b->text() == LandmarkDock::tr("Clear")) clear = b;
  }
  ASSERT_TRUE(remove && clear);
  emit f.w.splitView()->left()->activated();  // as a click in it does
  const int steps = doc->undoStack()->index();
  QTest::mouseClick(remove, Qt::LeftButton);
  EXPECT_EQ(doc->undoStack()->index(), steps + 1);
  for (const std::string& n : chosen) EXPECT_EQ(placed(*doc, "template", n), nullptr) << n;
  EXPECT_EQ(static_cast<int>(doc->project().landmarks.at("template").landmarks.size()), all - 4);
  // Clear takes the rest; one Undo brings them back.
  QTest::mouseClick(clear, Qt::LeftButton);
  EXPECT_EQ(doc->project().landmarks.count("template"), 0u);
  EXPECT_EQ(doc->undoStack()->index(), steps + 2);
  doc->undoStack()->undo();
  EXPECT_EQ(static_cast<int>(doc->project().landmarks.at("template").landmarks.size()), all - 4);
  // Clear on a head without landmarks changes nothing.
  emit f.w.splitView()->right()->activated();
  QTest::mouseClick(clear, Qt::LeftButton);
  EXPECT_EQ(doc->undoStack()->index(), steps + 1);
  // Delete in the list removes the selected rows; pressed in a view, it removes nothing.
  emit f.w.splitView()->left()->activated();
  f.w.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&f.w));
  const int left = static_cast<int>(doc->project().landmarks.at("template").landmarks.size());
  f.w.splitView()->left()->setFocus();
  QTest::keyClick(f.w.splitView()->left(), Qt::Key_Delete);
  EXPECT_EQ(static_cast<int>(doc->project().landmarks.at("template").landmarks.size()), left);
  QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, rowAt(0));
  emit f.w.splitView()->left()->activated();
  list->setFocus();
  QTest::keyClick(list, Qt::Key_Delete);
  EXPECT_EQ(static_cast<int>(doc->project().landmarks.at("template").landmarks.size()), left - 1);
}

}  // namespace mien::widgets

namespace mien::widgets {

// Auto: the target's landmarks placed from the template's in the background, one undo step, each with
// a confidence; the doubtful ones coloured and listed first; a click on one frames it, and a click on
// the surface then moves it and takes the doubt away. Without the template's landmarks it says why.
TEST(LandmarkDock, AutoPlacesEveryMissingLandmarkInTheBackground) {
  Fixture f;
  Viewport* right = f.w.splitView()->right();
  right->setFocus();
  QCoreApplication::processEvents();
  EXPECT_FALSE(f.dock->autoPlace("target"));  // the template has no landmarks yet
  test::TempDir dir;
  saveLandmarks(dir.file("t.json"), {"mien-face-25", f.heads.tmpl.landmarks});
  EXPECT_TRUE(f.dock->importFile("template", QString::fromStdString(dir.file("t.json"))).isEmpty());
  // One landmark the rigger placed stays as it is.
  f.dock->setActive("nose_tip");
  QTest::mouseClick(right, Qt::LeftButton, {}, f.at(right, f.heads.target, "nose_tip"));
  const Vec3 clicked = placed(*f.w.document(), "target", "nose_tip")->position;
  const int steps = f.w.document()->undoStack()->count();
  ASSERT_TRUE(f.dock->autoPlace("target"));
  const auto targetMarks = [&] {  // the project's, as it is now
    const auto& m = f.w.document()->project().landmarks;
    return m.count("target") ? m.at("target") : LandmarkSet();
  };
  ASSERT_TRUE(QTest::qWaitFor([&] { return targetMarks().landmarks.size() == 25; }, 120000));
  EXPECT_EQ(f.w.document()->undoStack()->count(), steps + 1);
  const LandmarkSet set = targetMarks();
  ASSERT_EQ(set.confidence.size(), 25u);
  EXPECT_EQ(placed(*f.w.document(), "target", "nose_tip")->position, clicked);
  const double diag = f.heads.target.scene.bounds().diagonal();
  for (size_t k = 0; k < set.landmarks.size(); ++k) {
    EXPECT_LT((set.landmarks[k].position - named(f.heads.target.landmarks, set.landmarks[k].name)->position).norm(), 0.05 * diag)
        << set.landmarks[k].name;
    EXPECT_GE(set.confidence[k], 0.0);
    EXPECT_LE(set.confidence[k], 1.0);
  }
  // The least sure first in the list, marked in the target's column and red in the view.
  size_t least = 0;
  for (size_t k = 1; k < set.confidence.size(); ++k)
    if (set.confidence[k] < set.confidence[least]) least = k;
  const std::string doubtful = set.landmarks[least].name;
  // On the sample target some are doubtful (the eye corners: the openings' rims are shallower than
  // the template's).
  ASSERT_LT(set.confidence[least], 0.5);
  {
    QTreeWidgetItem* top = f.dock->list()->topLevelItem(0);
    EXPECT_EQ(top->text(0).toStdString(), doubtful);
    EXPECT_NE(top->text(2).indexOf('%'), -1) << top->text(2).toStdString();
    EXPECT_FALSE(f.dock->doubt("target", doubtful).isEmpty());
    bool red = false;
    for (const ViewportMarker& m : right->markers())
      red = red || (m.label.toStdString() == doubtful && m.color == QColor(235, 80, 60));
    EXPECT_TRUE(red);
    // A click on its row frames it in the view.
    const QVector3D before = right->camera().target();
    QTest::mouseClick(f.dock->list()->viewport(), Qt::LeftButton, {}, f.dock->list()->visualItemRect(top).center());
    EXPECT_NE(right->camera().target(), before);
    right->viewFront();
    right->frameAll();
    // A click on the surface moves it: placed by hand, it is sure.
    f.dock->setActive(doubtful);
    // Beside its marker toward the nose, the first pixel on the face clear of every marker (a click
    // on a marker grabs it), whatever size the view has.
    const QPoint mark = f.at(right, f.heads.target, doubtful.c_str()), nose = f.at(right, f.heads.target, "nose_tip");
    const QPointF towards = QPointF(nose - mark) / std::max(1.0, std::hypot(nose.x() - mark.x(), nose.y() - mark.y()));
    QPoint beside;
    for (double step = 10.0; step < 80.0 && beside.isNull(); step += 1.0) {
      const QPoint p = mark + (step * towards).toPoint();
      if (right->markerAt(p) < 0 && right->pickSurface(p)) beside = p;
    }
    ASSERT_FALSE(beside.isNull());
    QTest::mouseClick(right, Qt::LeftButton, {}, beside);
    const LandmarkSet after = targetMarks();
    for (size_t k = 0; k < after.landmarks.size(); ++k)
      if (after.landmarks[k].name == doubtful) {
        EXPECT_EQ(after.confidence[k], 1.0);
        EXPECT_NE(after.landmarks[k].position, set.landmarks[least].position);
      }
  }
  // One undo step takes the automatic ones away again.
  while (f.w.document()->undoStack()->index() > steps) f.w.document()->undoStack()->undo();
  EXPECT_EQ(targetMarks().landmarks.size(), 1u);
}

}  // namespace mien::widgets
