// The workstation as a user drives it: import a template and a target into the split view, link the
// cameras, pick tools, export with options and the read-back check, translations and preferences.
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "tests/support/temp_dir.h"
#include "tests/widgets/widget_test_support.h"
#include "widgets/dialogs/preferences_dialog.h"
#include "widgets/docks/expressions_dock.h"
#include "widgets/docks/transfer_docks.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/main_window.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/tool.h"
#include "widgets/viewport/viewport.h"

#include <QAbstractButton>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QTranslator>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <filesystem>

namespace mien::widgets {

namespace {
std::string writeHead(const test::TempDir& dir, const std::string& name, SampleTessellation tessellation) {
  SampleHeadOptions o;
  o.tessellation = tessellation;
  o.rig = false;
  o.eyeballs = false;
  Scene s = makeSampleHead(o).scene;
  const std::string p = dir.file(name);
  exportScene(s, p);
  return p;
}

bool importAndWait(MainWindow& w, const std::string& path, const ImportSettings& settings) {
  QSignalSpy loaded(&w, &MainWindow::sceneLoaded);
  w.importFile(QString::fromStdString(path), settings);
  return loaded.wait(20000) && loaded.first().at(0).toBool();
}
int landmarksOn(const MainWindow& w, const std::string& role) {
  const auto& l = w.document()->project().landmarks;
  const auto it = l.find(role);
  return it == l.end() ? 0 : static_cast<int>(it->second.landmarks.size());
}
}  // namespace

TEST(Workstation, ANewHeadDoesNotInheritTheOldHeadsLandmarks) {
  test::TempDir dir;
  const std::string other = writeHead(dir, "other.glb", SampleTessellation::Target);
  MainWindow w;
  w.resize(1280, 720);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(test::openSampleAndWait(w));
  const int before = landmarksOn(w, "template");
  ASSERT_GT(before, 10);
  QUndoStack* undo = w.document()->undoStack();
  const Project sample = w.document()->project();

  // Cancel: nothing changes, no step.
  test::answerNextBox(QStringLiteral("Cancel"));
  EXPECT_FALSE(importAndWait(w, other, {}));
  EXPECT_EQ(w.document()->project(), sample);
  EXPECT_EQ(undo->count(), 0);

  // Clear: the new template starts afresh, the target keeps its own; one step, undone exactly.
  test::answerNextBox(MainWindow::tr("Clear"));
  ASSERT_TRUE(importAndWait(w, other, {}));
  EXPECT_EQ(landmarksOn(w, "template"), 0);
  EXPECT_EQ(w.document()->project().landmarks.at("target"), sample.landmarks.at("target"));
  EXPECT_EQ(undo->count(), 1);
  undo->undo();
  EXPECT_EQ(w.document()->project(), sample);
  undo->redo();

  // The same vertices again (a re-sculpt): nothing is asked, the landmarks stay.
  undo->undo();
  const std::string same = dir.file("same.glb");
  exportScene(*sample.find("template")->scene, same);
  ASSERT_TRUE(importAndWait(w, same, {}));
  EXPECT_EQ(landmarksOn(w, "template"), before);

  // Told in the settings (as a script does): no question.
  ImportSettings keep;
  keep.belongings = Belongings::Keep;
  ASSERT_TRUE(importAndWait(w, other, keep));
  EXPECT_GT(landmarksOn(w, "template"), 0);
  EXPECT_LE(landmarksOn(w, "template"), before);
}

TEST(Workstation, QuittingWithUnsavedWorkOffersSave) {
  test::TempDir dir;
  const std::string path = dir.file("job.mien");
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(test::openSampleAndWait(w));
  Project p = w.document()->project();
  w.document()->reset(p, QString::fromStdString(path));  // a project that has a file
  p.landmarks.erase("target");
  w.document()->undoStack()->push(new ProjectCommand(w.document(), p, QStringLiteral("an edit")));
  ASSERT_TRUE(w.document()->isModified());

  // Cancel keeps the window and the work.
  test::answerNextBox(QStringLiteral("Cancel"));
  EXPECT_FALSE(w.close());
  EXPECT_TRUE(w.isVisible());
  EXPECT_FALSE(std::filesystem::exists(path));

  // Save writes the project, then the window closes.
  QSignalSpy saved(&w, &MainWindow::projectSaved);
  test::answerNextBox(QStringLiteral("Save"));
  EXPECT_FALSE(w.close());  // not yet: the save runs in the background
  ASSERT_TRUE(saved.wait(20000));
  EXPECT_TRUE(saved.first().at(0).toBool());
  QTest::qWait(50);
  EXPECT_FALSE(w.isVisible());
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(w.document()->isModified());
}

TEST(Workstation, TemplateAndTargetSideBySideWithLinkedCameras) {
  test::TempDir dir;
  const std::string tmpl = writeHead(dir, "template.obj", SampleTessellation::Template);
  const std::string target = writeHead(dir, "target.glb", SampleTessellation::Target);
  MainWindow w;
  w.resize(1400, 800);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(importAndWait(w, tmpl, {}));
  EXPECT_FALSE(w.splitView()->isSplit());
  ImportSettings asTarget;
  asTarget.role = "target";
  ASSERT_TRUE(importAndWait(w, target, asTarget));
  SplitView* split = w.splitView();
  EXPECT_TRUE(split->isSplit());  // a target opens the split view
  EXPECT_EQ(split->left()->scene().totalVertices(), w.document()->project().find("template")->scene->totalVertices());
  EXPECT_EQ(split->right()->scene().totalVertices(), w.document()->project().find("target")->scene->totalVertices());
  EXPECT_NE(split->left()->scene().totalVertices(), split->right()->scene().totalVertices());
  EXPECT_EQ(w.document()->undoStack()->count(), 2);

  // Orbiting the target view with Alt+drag moves the template view with it.
  Viewport* right = split->right();
  const QPoint c = right->rect().center();
  QTest::mousePress(right, Qt::LeftButton, Qt::AltModifier, c);
  QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(80, 20)), right->mapToGlobal(QPointF(c + QPoint(80, 20))), Qt::NoButton,
                   Qt::LeftButton, Qt::AltModifier);
  QApplication::sendEvent(right, &move);
  QTest::mouseRelease(right, Qt::LeftButton, Qt::AltModifier, c + QPoint(80, 20));
  EXPECT_LT((split->left()->camera().eye() - right->camera().eye()).length(), 1e-4f);
  const QVector3D linkedEye = split->left()->camera().eye();
  // Unlinked, the views move on their own.
  split->setLinked(false);
  right->viewSide();
  EXPECT_LT((split->left()->camera().eye() - linkedEye).length(), 1e-4f);
  EXPECT_GT((right->camera().eye() - linkedEye).length(), 1.0f);

  // Selecting in the target view selects on the target.
  w.setTool(MainWindow::Tool::SelectVertices);
  right->viewFront();
  right->frameAll();
  QTest::mouseClick(right, Qt::LeftButton, {}, right->rect().center());
  EXPECT_EQ(w.document()->selection().role, "target");
  EXPECT_FALSE(w.document()->selection().vertices.empty());

  // The window with both views is not blank on either side.
  const QImage shot = w.grab().toImage();
  EXPECT_FALSE(shot.isNull());
  const QImage l = split->left()->grabFramebuffer(), r = right->grabFramebuffer();
  EXPECT_NE(l.pixel(l.width() / 2, l.height() / 2), l.pixel(2, 2));
  EXPECT_NE(r.pixel(r.width() / 2, r.height() / 2), r.pixel(2, 2));
  // Each view says what it shows, in its top-left corner.
  auto captionPixels = [](const QImage& img) {
    int n = 0;
    for (int y = 8; y < 28; ++y)
      for (int x = 10; x < 90; ++x) n += qGray(img.pixel(x, y)) > 150;
    return n;
  };
  EXPECT_GT(captionPixels(l), 10);
  EXPECT_GT(captionPixels(r), 10);

  // Undo the target import: the target view empties, the template stays.
  w.document()->undoStack()->undo();  // the selection
  w.document()->undoStack()->undo();  // the import
  EXPECT_EQ(w.document()->project().find("target"), nullptr);
  EXPECT_EQ(right->scene().totalVertices(), 0);
  EXPECT_GT(split->left()->scene().totalVertices(), 0);
}

TEST(Workstation, ToolsSwitchByShortcutAndShowInTheStatusBar) {
  MainWindow w;
  w.show();
  w.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
  EXPECT_EQ(w.viewport()->tool(), w.tool(MainWindow::Tool::SelectVertices));
  QTest::keyClick(&w, Qt::Key_B);
  EXPECT_EQ(w.viewport()->tool(), w.tool(MainWindow::Tool::Brush));
  EXPECT_EQ(w.splitView()->right()->tool(), w.tool(MainWindow::Tool::Brush));
  QTest::keyClick(&w, Qt::Key_G);
  EXPECT_EQ(w.viewport()->tool(), w.tool(MainWindow::Tool::SelectFaces));
  bool shown = false;
  for (QLabel* label : w.findChildren<QLabel*>()) shown = shown || label->text() == w.tool(MainWindow::Tool::SelectFaces)->name();
  EXPECT_TRUE(shown);
}

TEST(Workstation, ImportAndExportWithUnitsAndUpAxis) {
  test::TempDir dir;
  const std::string tmpl = writeHead(dir, "template.obj", SampleTessellation::Template);
  MainWindow w;
  w.show();
  ImportSettings metres;
  metres.options.scale = 0.01;  // read the centimetre file as if it had been metres the other way
  ASSERT_TRUE(importAndWait(w, tmpl, metres));
  const Box3 small = w.document()->project().find("template")->scene->bounds();
  const Box3 original = importScene(tmpl).scene.bounds();
  EXPECT_NEAR(small.diagonal(), 0.01 * original.diagonal(), 1e-9 * original.diagonal());

  QSignalSpy exported(&w, &MainWindow::exported);
  ExportSettings out;
  out.options.upAxis = UpAxis::Z;
  const QString glb = QString::fromStdString(dir.file("out.glb"));
  w.exportTo(glb, out);
  ASSERT_TRUE(exported.wait(20000));
  auto args = exported.takeFirst();
  EXPECT_TRUE(args.at(0).toBool()) << args.at(1).toString().toStdString();
  EXPECT_TRUE(args.at(1).toString().contains("read back"));
  const Box3 zUp = importScene(glb.toStdString()).scene.bounds();
  EXPECT_NEAR(zUp.max.z() - zUp.min.z(), small.max.y() - small.min.y(), 1e-6);

  // No target in the project: a clear refusal and no file.
  ExportSettings target;
  target.role = "target";
  w.exportTo(QString::fromStdString(dir.file("none.glb")), target);
  ASSERT_EQ(exported.count(), 1);
  EXPECT_FALSE(exported.takeFirst().at(0).toBool());
  EXPECT_FALSE(QFileInfo::exists(QString::fromStdString(dir.file("none.glb"))));

  // An unwritable place: the error reaches the user and nothing is left behind.
  test::closeMessageBoxesSoon();
  w.exportTo(QString::fromStdString(dir.file("missing/dir/out.glb")), out);
  ASSERT_TRUE(exported.wait(20000));
  EXPECT_FALSE(exported.takeFirst().at(0).toBool());
  EXPECT_FALSE(QFileInfo::exists(QString::fromStdString(dir.file("missing"))));
}

TEST(Translations, SimplifiedChineseIsBuiltInAndPreferencesChooseTheLanguage) {
  QTranslator t;
  ASSERT_TRUE(t.load(QStringLiteral(":/i18n/mien_zh_CN.qm")));
  EXPECT_EQ(t.translate("mien::widgets::MainWindow", "&File"), QStringLiteral("文件(&F)"));
  EXPECT_EQ(t.translate("mien::widgets::MainWindow", "Cancel"), QStringLiteral("取消"));
  QSettings settings;
  settings.setValue("ui/language", "zh_CN");
  EXPECT_EQ(interfaceLocale().name(), QStringLiteral("zh_CN"));
  settings.setValue("ui/language", "de");
  EXPECT_EQ(interfaceLocale().language(), QLocale::German);
  settings.remove("ui/language");
  EXPECT_EQ(interfaceLocale(), QLocale::system());
}

}  // namespace mien::widgets

namespace mien::widgets {

TEST(Workstation, EverySliderOfThePanelsShowsItsValue) {
  MainWindow w;
  w.resize(1280, 720);
  w.show();
  ASSERT_TRUE(test::openSampleAndWait(w));
  int checked = 0;
  for (QDockWidget* d : w.docks()) {
    for (QSlider* s : d->findChildren<QSlider*>()) {
      // The shape list's sliders sit in a table whose rows name them; the Timeline's has its frame box.
      if (qobject_cast<QTableWidget*>(s->parentWidget()) || s->parentWidget()->inherits("QTableWidget") ||
          d->objectName() == QStringLiteral("TimelineDock"))
        continue;
      if (s->parentWidget() && s->parentWidget()->parentWidget() &&
          qobject_cast<QTableWidget*>(s->parentWidget()->parentWidget()))
        continue;
      const QSignalBlocker block(d);
      const int v = s->minimum() + (s->maximum() - s->minimum()) / 3 + 1;
      s->setValue(v);
      bool shown = false;
      for (QLabel* l : s->parentWidget()->findChildren<QLabel*>(Qt::FindDirectChildrenOnly))
        shown = shown || l->text().contains(QString::number(v));
      EXPECT_TRUE(shown) << d->objectName().toStdString() << ": a slider at " << v << " shows no value";
      ++checked;
    }
  }
  EXPECT_GE(checked, 5);  // facial bones, three turns, the transfer weight
  // The shape list's sliders: the row's % column.
  auto* expressions = w.findChild<ExpressionsDock*>();
  ASSERT_NE(expressions, nullptr);
  QTableWidget* table = expressions->list();
  ASSERT_GT(table->rowCount(), 0);
  auto* slider = qobject_cast<QSlider*>(table->cellWidget(0, 1));
  ASSERT_NE(slider, nullptr);
  slider->setValue(37);
  EXPECT_EQ(table->item(0, 2)->text(), QStringLiteral("37"));
  EXPECT_EQ(table->horizontalHeaderItem(2)->text(), QStringLiteral("%"));
}

}  // namespace mien::widgets

namespace mien::widgets {

TEST(Workstation, TheWorkflowBarTicksEachStepAndLeadsToItsPanel) {
  MainWindow w;
  w.resize(1280, 720);
  w.show();
  ASSERT_TRUE(test::openSampleAndWait(w));
  auto text = [&](int i) { return w.workflowStep(i)->text(); };
  EXPECT_TRUE(text(0).startsWith(QStringLiteral("✓"))) << text(0).toStdString();  // the sample's landmarks
  EXPECT_TRUE(text(1).startsWith(QStringLiteral("▶"))) << text(1).toStdString();  // the fit is next
  EXPECT_TRUE(w.workflowStep(1)->toolTip().contains("Fit")) << w.workflowStep(1)->toolTip().toStdString();
  // Clicking a step brings its panel to the front.
  auto* transfer = w.findChild<TransferDock*>();
  auto* fit = w.findChild<CorrespondenceDock*>();
  QToolButton* fitButton = nullptr;
  for (QToolButton* b : w.findChildren<QToolButton*>())
    if (b->defaultAction() == w.workflowStep(1)) fitButton = b;
  ASSERT_NE(fitButton, nullptr);
  QTest::mouseClick(fitButton, Qt::LeftButton);
  QCoreApplication::processEvents();
  EXPECT_FALSE(fit->visibleRegion().isEmpty());
  QSignalSpy fitted(fit, &CorrespondenceDock::fitted);
  fit->fit();
  ASSERT_TRUE(fitted.wait(30000));
  EXPECT_TRUE(text(1).startsWith(QStringLiteral("✓")));
  EXPECT_TRUE(text(2).startsWith(QStringLiteral("▶")));
  QSignalSpy done(transfer, &TransferDock::transferred);
  transfer->transferAll();
  ASSERT_TRUE(done.wait(30000));
  EXPECT_TRUE(text(2).startsWith(QStringLiteral("✓")));
  EXPECT_TRUE(text(3).startsWith(QStringLiteral("▶")));
  // Undo goes back along it.
  w.document()->undoStack()->undo();
  EXPECT_TRUE(text(2).startsWith(QStringLiteral("▶")));
  // An export ticks the last step until the next change.
  test::TempDir dir;
  QSignalSpy exported(&w, &MainWindow::exported);
  w.exportTo(QString::fromStdString(dir.file("head.glb")), {});
  ASSERT_TRUE(exported.wait(20000));
  EXPECT_TRUE(text(4).startsWith(QStringLiteral("✓"))) << text(4).toStdString();
  w.document()->undoStack()->redo();
  EXPECT_FALSE(text(4).startsWith(QStringLiteral("✓")));
}

}  // namespace mien::widgets
