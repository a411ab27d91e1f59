#include "widgets/main_window.h"

#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "tests/support/temp_dir.h"
#include "tests/widgets/widget_test_support.h"
#include "widgets/document/document.h"
#include "widgets/viewport/viewport.h"

#include <QDockWidget>

#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <QTranslator>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace mien::widgets {

namespace {
// The sample skin alone, without the rig (whose joints a lone mesh cannot carry).
MeshPart sampleSkin() {
  SampleHeadOptions o;
  o.rig = false;
  return makeSampleHead(o).scene.meshes[0];
}

}  // namespace

TEST(MainWindow, OpensTheSampleAndAFile) {
  MainWindow w;
  w.show();
  ASSERT_TRUE(test::openSampleAndWait(w));
  QSignalSpy loaded(&w, &MainWindow::sceneLoaded);
  EXPECT_EQ(w.viewport()->scene().meshes.size(), 3u);

  test::TempDir dir;
  const std::string p = dir.file("head.obj");
  Scene s;
  s.meshes.push_back(sampleSkin());
  exportScene(s, p);
  w.openFile(QString::fromStdString(p));
  ASSERT_TRUE(loaded.wait(20000));
  EXPECT_TRUE(loaded.takeFirst().at(0).toBool());
  EXPECT_EQ(w.viewport()->scene().meshes.size(), 1u);
  ASSERT_NE(w.document()->primaryMesh(), nullptr);
  EXPECT_EQ(w.document()->primaryMesh()->path, p);
  EXPECT_TRUE(w.document()->isModified());
  EXPECT_TRUE(w.windowTitle().contains("*"));
  w.document()->undoStack()->undo();  // back to the sample
  EXPECT_EQ(w.viewport()->scene().meshes.size(), 3u);
}

TEST(MainWindow, ABadFileKeepsTheSceneAndSaysWhy) {
  MainWindow w;
  w.show();
  ASSERT_TRUE(test::openSampleAndWait(w));
  QSignalSpy loaded(&w, &MainWindow::sceneLoaded);
  test::TempDir dir;
  test::writeText(dir.file("broken.obj"), "v 0 0 0\nf 1 2 3\n");
  test::closeMessageBoxesSoon();
  w.openFile(QString::fromStdString(dir.file("broken.obj")));
  ASSERT_TRUE(loaded.wait(20000));
  const auto args = loaded.takeFirst();
  EXPECT_FALSE(args.at(0).toBool());
  EXPECT_TRUE(args.at(1).toString().contains("broken.obj"));
  EXPECT_EQ(w.viewport()->scene().meshes.size(), 3u);  // the sample is still shown
}

}  // namespace mien::widgets

namespace mien::widgets {

TEST(Translations, GermanIsBuiltIn) {
  QTranslator t;
  ASSERT_TRUE(t.load(QStringLiteral(":/i18n/mien_de.qm")));
  EXPECT_EQ(t.translate("mien::widgets::MainWindow", "&File"), QStringLiteral("&Datei"));
  EXPECT_EQ(t.translate("mien::widgets::MainWindow", "Cancel"), QStringLiteral("Abbrechen"));
}

}  // namespace mien::widgets

namespace mien::widgets {

TEST(MainWindow, HasTheDocksAndPicksTheVertexUnderTheCursorWithUndo) {
  MainWindow w;
  w.resize(1200, 800);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  QStringList names;
  for (QDockWidget* d : w.docks()) names << d->objectName();
  EXPECT_TRUE(names.contains("SceneDock"));
  EXPECT_TRUE(names.contains("UndoDock"));
  ASSERT_TRUE(test::openSampleAndWait(w));
  Viewport* v = w.viewport();
  v->viewFront();
  v->frameAll();
  // Click where the nose tip of the sample is drawn: the picked vertex must be the nose tip or a
  // neighbour on the surface.
  const SampleHead head = makeSampleHead();
  int noseVertex = -1;
  for (const auto& l : head.landmarks)
    if (l.name == "nose_tip") noseVertex = l.vertex;
  const Vec3 nose = head.scene.meshes[0].positions.row(noseVertex);
  const QPoint at = v->project(nose).toPoint();
  const auto hit = v->pick(at);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->first, 0);
  EXPECT_LT((Vec3(head.scene.meshes[0].positions.row(hit->second)) - nose).norm(), 0.6);  // within a cell of the nose tip
  QTest::mouseClick(v, Qt::LeftButton, {}, at);
  ASSERT_FALSE(w.document()->selection().empty());
  EXPECT_EQ(w.document()->selection().vertices.front(), hit->second);
  w.document()->undoStack()->undo();
  EXPECT_TRUE(w.document()->selection().empty());
  w.document()->undoStack()->redo();
  EXPECT_EQ(w.document()->selection().vertices.front(), hit->second);
  EXPECT_EQ(v->pick(QPoint(3, 3)), std::nullopt);  // the background
  const float before = v->camera().distance();
  v->frameSelected();  // F: close in on the selected vertex
  EXPECT_LT(v->camera().distance(), 0.5f * before);
}

TEST(MainWindow, SavesAndReopensAProject) {
  test::TempDir dir;
  MainWindow w;
  w.show();
  QSignalSpy loaded(&w, &MainWindow::sceneLoaded);
  QSignalSpy saved(&w, &MainWindow::projectSaved);
  const std::string obj = dir.file("head.obj");
  Scene s;
  s.meshes.push_back(sampleSkin());
  exportScene(s, obj);
  w.openFile(QString::fromStdString(obj));
  ASSERT_TRUE(loaded.wait(20000));
  const QString project = QString::fromStdString(dir.file("p.mien"));
  w.saveProjectAs(project);
  ASSERT_TRUE(saved.wait(20000));
  EXPECT_TRUE(saved.takeFirst().at(0).toBool());
  EXPECT_FALSE(w.document()->isModified());
  EXPECT_EQ(w.document()->filePath(), project);
  EXPECT_EQ(QSettings().value("files/recent").toStringList().value(0), QFileInfo(project).absoluteFilePath());
  MainWindow other;
  QSignalSpy otherLoaded(&other, &MainWindow::sceneLoaded);
  other.openFile(project);
  ASSERT_TRUE(otherLoaded.wait(20000));
  ASSERT_NE(other.document()->primaryMesh(), nullptr);
  EXPECT_EQ(other.document()->primaryMesh()->scene->totalVertices(), s.totalVertices());
  EXPECT_EQ(other.document()->undoStack()->count(), 0);
}

}  // namespace mien::widgets

namespace mien::widgets {

// A job run with JobPolicy::Replace while one of its label runs cancels that one and runs once it has
// stopped, the newest of several waiting; the cancelled one's result is dropped. A job of another
// label is refused, as every job is under the default policy.
TEST(MainWindow, ANewerJobOfTheSameLabelReplacesTheRunningOne) {
  MainWindow w;
  std::atomic<int> started{0};
  std::vector<int> applied;
  const auto job = [&](int id) {
    return [&started, &applied, id](Progress* progress) {
      ++started;
      for (;;) {  // until cancelled, or 0.3 s for the last one
        checkpoint(progress, 0.5, "waiting");
        if (id == 3) {
          std::this_thread::sleep_for(std::chrono::milliseconds(300));
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      return JobResult{true, QStringLiteral("done"), [&applied, id] { applied.push_back(id); }};
    };
  };
  w.runJob(QStringLiteral("Rigging"), job(1), JobPolicy::Replace);
  ASSERT_TRUE(w.busy());
  ASSERT_TRUE(QTest::qWaitFor([&] { return started.load() == 1; }, 5000));
  w.runJob(QStringLiteral("Rigging"), job(2), JobPolicy::Replace);  // waits, then is replaced by 3
  w.runJob(QStringLiteral("Rigging"), job(3), JobPolicy::Replace);
  w.runJob(QStringLiteral("Exporting"), job(4), JobPolicy::Replace);  // another kind: refused
  w.runJob(QStringLiteral("Rigging"), job(5));                        // the default: refused
  ASSERT_TRUE(QTest::qWaitFor([&] { return !w.busy() && !applied.empty(); }, 10000));
  EXPECT_EQ(applied, std::vector<int>{3});
  EXPECT_EQ(started.load(), 2);  // 1, cancelled, and 3
}

}  // namespace mien::widgets
