#include "widgets/main_window.h"

#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "tests/support/temp_dir.h"
#include "widgets/viewport/viewport.h"

#include <QMessageBox>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <QTranslator>

#include <gtest/gtest.h>

namespace mien::widgets {

namespace {
// The sample skin alone, without the rig (whose joints a lone mesh cannot carry).
MeshPart sampleSkin() {
  SampleHeadOptions o;
  o.rig = false;
  return makeSampleHead(o).scene.meshes[0];
}

// Closes the warning box a failed import opens, so the test does not block.
void closeMessageBoxesSoon() {
  QTimer::singleShot(200, [] {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* box = qobject_cast<QMessageBox*>(w)) box->accept();
  });
}
}  // namespace

TEST(MainWindow, OpensTheSampleAndAFile) {
  MainWindow w;
  w.show();
  QSignalSpy loaded(&w, &MainWindow::sceneLoaded);
  w.openSample();
  ASSERT_TRUE(loaded.wait(20000));
  EXPECT_TRUE(loaded.takeFirst().at(0).toBool());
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
  EXPECT_TRUE(w.windowTitle().contains("head.obj"));
}

TEST(MainWindow, ABadFileKeepsTheSceneAndSaysWhy) {
  MainWindow w;
  w.show();
  QSignalSpy loaded(&w, &MainWindow::sceneLoaded);
  w.openSample();
  ASSERT_TRUE(loaded.wait(20000));
  loaded.clear();
  test::TempDir dir;
  test::writeText(dir.file("broken.obj"), "v 0 0 0\nf 1 2 3\n");
  closeMessageBoxesSoon();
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
