#include "widgets/viewport/selection_tools.h"

#include "core/sample/sample_head.h"
#include "widgets/document/document.h"
#include "widgets/viewport/viewport.h"

#include <QTest>

#include <gtest/gtest.h>

namespace mien::widgets {

namespace {
struct Fixture {
  Document doc;
  Viewport view;
  SampleHead head = makeSampleHead();
  Fixture() {
    view.resize(500, 500);
    view.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&view));
    view.setScene(head.scene);
    view.viewFront();
    view.frameAll();
  }
  QPoint landmark(const char* name) const {
    for (const auto& l : head.landmarks)
      if (l.name == name) return view.project(head.scene.meshes[0].positions.row(l.vertex)).toPoint();
    return {};
  }
};
}  // namespace

TEST(SelectTool, FacesByClickWithShiftAddAndCtrlRemove) {
  Fixture f;
  SelectTool tool(&f.doc, SelectTool::Mode::Faces);
  f.view.setTool(&tool);
  const QPoint nose = f.landmark("nose_tip"), chin = f.landmark("chin");
  const auto hitNose = f.view.pickSurface(nose);
  ASSERT_TRUE(hitNose.has_value());
  QTest::mouseClick(&f.view, Qt::LeftButton, {}, nose);
  const Selection& s = f.doc.selection();
  ASSERT_EQ(s.faces.size(), 1u);
  EXPECT_TRUE(s.vertices.empty());
  EXPECT_EQ(s.faces[0], hitNose->face);
  // The picked polygon is under the cursor: it holds the picked vertex.
  const auto corners = f.head.scene.meshes[0].faces.face(hitNose->face);
  EXPECT_NE(std::find(corners.begin(), corners.end(), hitNose->vertex), corners.end());
  QTest::mouseClick(&f.view, Qt::LeftButton, Qt::ShiftModifier, chin);
  EXPECT_EQ(f.doc.selection().faces.size(), 2u);
  QTest::mouseClick(&f.view, Qt::LeftButton, Qt::ControlModifier, nose);
  ASSERT_EQ(f.doc.selection().faces.size(), 1u);
  EXPECT_NE(f.doc.selection().faces[0], hitNose->face);
  QTest::mouseClick(&f.view, Qt::LeftButton, {}, QPoint(3, 3));  // the background clears
  EXPECT_TRUE(f.doc.selection().empty());
  EXPECT_EQ(f.doc.undoStack()->count(), 4);
  f.doc.undoStack()->undo();
  EXPECT_EQ(f.doc.selection().faces.size(), 1u);
}

TEST(BrushSelectTool, AStrokeIsOneUndoStepOnTheVisibleSide) {
  Fixture f;
  BrushSelectTool brush(&f.doc);
  brush.setRadius(30);
  f.view.setTool(&brush);
  const QPoint from = f.landmark("mouth_corner_R"), to = f.landmark("mouth_corner_L");
  QTest::mousePress(&f.view, Qt::LeftButton, {}, from);
  for (int i = 1; i <= 10; ++i) {
    const QPoint p = from + (to - from) * i / 10;
    QMouseEvent move(QEvent::MouseMove, QPointF(p), f.view.mapToGlobal(QPointF(p)), Qt::NoButton, Qt::LeftButton, {});
    QApplication::sendEvent(&f.view, &move);
  }
  QTest::mouseRelease(&f.view, Qt::LeftButton, {}, to);
  const Selection painted = f.doc.selection();
  EXPECT_EQ(f.doc.undoStack()->count(), 1);  // the whole stroke
  ASSERT_GT(painted.vertices.size(), 20u);
  EXPECT_EQ(painted.part, 0);
  // Everything painted faces the camera (front view: +Z) and lies near the mouth.
  const MatrixX3d& N = f.view.vertexNormals(0);
  const MatrixX3d& V = f.head.scene.meshes[0].positions;
  const double diag = f.head.scene.bounds().diagonal();
  Vec3 mouth = Vec3::Zero();
  for (const auto& l : f.head.landmarks)
    if (l.name == "lip_upper") mouth = V.row(l.vertex);
  for (int v : painted.vertices) {
    EXPECT_GT(N(v, 2), 0.0) << v;
    EXPECT_LT((Vec3(V.row(v)) - mouth).norm(), 0.3 * diag) << v;
  }
  // No duplicates.
  std::vector<int> sorted = painted.vertices;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
  // Ctrl erases where it passes; a bigger brush covers more.
  QTest::mousePress(&f.view, Qt::LeftButton, Qt::ControlModifier, from);
  QTest::mouseRelease(&f.view, Qt::LeftButton, Qt::ControlModifier, from);
  EXPECT_LT(f.doc.selection().vertices.size(), painted.vertices.size());
  EXPECT_EQ(f.doc.undoStack()->count(), 2);
  f.doc.undoStack()->undo();
  EXPECT_EQ(f.doc.selection(), painted);
  QTest::keyClick(&f.view, Qt::Key_BracketRight);
  EXPECT_NEAR(brush.radius(), 30 * 1.25, 1e-9);
  brush.setRadius(1e6);
  EXPECT_EQ(brush.radius(), 400.0);
}

TEST(BrushSelectTool, MissingTheSurfacePaintsNothing) {
  Fixture f;
  BrushSelectTool brush(&f.doc);
  f.view.setTool(&brush);
  QTest::mousePress(&f.view, Qt::LeftButton, {}, QPoint(4, 4));
  QTest::mouseRelease(&f.view, Qt::LeftButton, {}, QPoint(4, 4));
  EXPECT_TRUE(f.doc.selection().empty());
  EXPECT_EQ(f.doc.undoStack()->count(), 0);
}

namespace {
void drag(Viewport& view, const std::vector<QPoint>& points, Qt::KeyboardModifiers mods = {}) {
  QTest::mousePress(&view, Qt::LeftButton, mods, points.front());
  for (size_t i = 1; i < points.size(); ++i) {
    // Steps of a few pixels, as a hand draws.
    const QPoint a = points[i - 1], b = points[i];
    for (int k = 1; k <= 8; ++k) {
      const QPoint p = a + (b - a) * k / 8;
      QMouseEvent move(QEvent::MouseMove, QPointF(p), view.mapToGlobal(QPointF(p)), Qt::NoButton, Qt::LeftButton, mods);
      QApplication::sendEvent(&view, &move);
    }
  }
  QTest::mouseRelease(&view, Qt::LeftButton, mods, points.back());
}
}  // namespace

TEST(LassoSelectTool, ALoopSelectsTheFacingVerticesInsideIt) {
  Fixture f;
  LassoSelectTool lasso(&f.doc);
  f.view.setTool(&lasso);
  // A box around the mouth, drawn as a loop.
  const QPoint l = f.landmark("mouth_corner_R"), r = f.landmark("mouth_corner_L");
  const int x0 = std::min(l.x(), r.x()) - 6, x1 = std::max(l.x(), r.x()) + 6, y0 = std::min(l.y(), r.y()) - 15,
            y1 = std::max(l.y(), r.y()) + 15;
  drag(f.view, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0 + 1}});
  const Selection inside = f.doc.selection();
  ASSERT_GT(inside.vertices.size(), 10u);
  EXPECT_EQ(f.doc.undoStack()->count(), 1);
  const MatrixX3d& V = f.head.scene.meshes[0].positions;
  const MatrixX3d& N = f.view.vertexNormals(0);
  std::vector<char> chosen(static_cast<size_t>(V.rows()), 0);
  for (int v : inside.vertices) chosen[static_cast<size_t>(v)] = 1;
  // Exactly the facing vertices drawn inside the box (its edges left out: the loop's points are rounded).
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const QPointF p = f.view.project(V.row(v).transpose());
    const bool facing = N(v, 2) > 0.05;
    if (p.x() > x0 + 1 && p.x() < x1 - 1 && p.y() > y0 + 1 && p.y() < y1 - 1 && facing) {
      EXPECT_TRUE(chosen[v]) << v;
    }
    if (p.x() < x0 - 1 || p.x() > x1 + 1 || p.y() < y0 - 1 || p.y() > y1 + 1) {
      EXPECT_FALSE(chosen[v]) << v;
    }
    if (chosen[v]) {
      EXPECT_GT(N(v, 2), 0.0) << v;  // never the back of the head
    }
  }
  // Shift adds a second loop, Ctrl takes a loop away; each one undo step.
  const QPoint nose = f.landmark("nose_tip");
  drag(f.view, {nose + QPoint(-8, -8), nose + QPoint(8, -8), nose + QPoint(8, 8), nose + QPoint(-8, 8)}, Qt::ShiftModifier);
  const size_t both = f.doc.selection().vertices.size();
  EXPECT_GT(both, inside.vertices.size());
  drag(f.view, {nose + QPoint(-9, -9), nose + QPoint(9, -9), nose + QPoint(9, 9), nose + QPoint(-9, 9)}, Qt::ControlModifier);
  std::vector<int> a = f.doc.selection().vertices, b = inside.vertices;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
  EXPECT_EQ(f.doc.undoStack()->count(), 3);
  f.doc.undoStack()->undo();
  EXPECT_EQ(f.doc.selection().vertices.size(), both);
}

TEST(LassoSelectTool, EscapeOrATinyLoopSelectsNothing) {
  Fixture f;
  LassoSelectTool lasso(&f.doc);
  f.view.setTool(&lasso);
  const QPoint nose = f.landmark("nose_tip");
  QTest::mousePress(&f.view, Qt::LeftButton, {}, nose);
  for (const QPoint d : {QPoint(40, 0), QPoint(40, 40), QPoint(0, 40)}) {
    QMouseEvent move(QEvent::MouseMove, QPointF(nose + d), f.view.mapToGlobal(QPointF(nose + d)), Qt::NoButton, Qt::LeftButton,
                     {});
    QApplication::sendEvent(&f.view, &move);
  }
  QTest::keyClick(&f.view, Qt::Key_Escape);
  QTest::mouseRelease(&f.view, Qt::LeftButton, {}, nose);
  EXPECT_TRUE(f.doc.selection().empty());
  QTest::mouseClick(&f.view, Qt::LeftButton, {}, nose);  // a click is no loop
  EXPECT_TRUE(f.doc.selection().empty());
  EXPECT_EQ(f.doc.undoStack()->count(), 0);
}

TEST(Viewport, WorldPerPixelMatchesTheProjection) {
  Fixture f;
  const Vec3 c = f.head.scene.bounds().center();
  const double wpp = f.view.worldPerPixel(c);
  ASSERT_GT(wpp, 0.0);
  const double px = QLineF(f.view.project(c), f.view.project(c + Vec3(1, 0, 0))).length();  // front view: +X is right
  EXPECT_NEAR(wpp * px, 1.0, 1e-3);
}

}  // namespace mien::widgets
