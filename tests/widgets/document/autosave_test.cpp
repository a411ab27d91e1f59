#include "widgets/document/autosave.h"

#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "tests/support/temp_dir.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/main_window.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include <csignal>

namespace mien::widgets {

namespace {
std::string writeHead(const test::TempDir& dir) {
  SampleHeadOptions o;
  o.vertices = 2000;
  o.rig = false;
  Scene s;
  s.meshes.push_back(makeSampleHead(o).scene.meshes[0]);
  const std::string p = dir.file("head.obj");
  exportScene(s, p);
  return p;
}
}  // namespace

TEST(Autosave, WritesWhileModifiedAndRemovesAfterSave) {
  test::TempDir dir;
  Document doc;
  Autosave autosave(&doc, QString::fromStdString(dir.file("rec/recovery.mien")), 3600000);
  QSignalSpy saved(&autosave, &Autosave::saved);
  autosave.saveNow();
  EXPECT_EQ(saved.count(), 0);  // nothing to save yet
  Project p;
  p.setMesh({"template", "", true, std::make_shared<const Scene>(makeSampleHead().scene)});
  doc.undoStack()->push(new ProjectCommand(&doc, p, "open"));
  autosave.saveNow();
  ASSERT_TRUE(saved.wait(20000));
  EXPECT_TRUE(saved.takeFirst().at(0).toBool());
  EXPECT_TRUE(QFileInfo::exists(autosave.recoveryPath()));
  doc.markSaved(QString::fromStdString(dir.file("p.mien")));
  EXPECT_FALSE(QFileInfo::exists(autosave.recoveryPath()));
}

TEST(Autosave, AKilledRunIsRestoredOnTheNextStart) {
  test::TempDir dir;
  const std::string head = writeHead(dir);
  QProcess child;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("MIEN_RECOVERY_DIR", QString::fromStdString(dir.path()));
  env.insert("MIEN_AUTOSAVE_SECONDS", "1");
  child.setProcessEnvironment(env);
  child.start(QStringLiteral(MIEN_GUI), {QStringLiteral("--open"), QString::fromStdString(head)});
  ASSERT_TRUE(child.waitForStarted(10000));
  const QString recovery = QString::fromStdString(dir.file("recovery.mien"));
  QElapsedTimer t;
  t.start();
  while (!QFileInfo::exists(recovery) && t.elapsed() < 60000) QTest::qWait(100);
  ASSERT_TRUE(QFileInfo::exists(recovery)) << "the child never autosaved";
  QTest::qWait(300);  // let a write in flight finish (it is atomic either way)
  ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
  child.waitForFinished(10000);
  ASSERT_TRUE(QFileInfo::exists(recovery));

  qputenv("MIEN_RECOVERY_DIR", QByteArray::fromStdString(dir.path()));
  MainWindow w;
  qunsetenv("MIEN_RECOVERY_DIR");
  ASSERT_TRUE(w.recoveryAvailable());
  QSignalSpy loaded(&w, &MainWindow::sceneLoaded);
  w.restoreRecovery();
  ASSERT_TRUE(loaded.wait(20000));
  ASSERT_NE(w.document()->primaryMesh(), nullptr);
  EXPECT_EQ(w.document()->primaryMesh()->path, head);  // the edit (opening head.obj) is back
  EXPECT_TRUE(w.document()->isModified());
}

}  // namespace mien::widgets
