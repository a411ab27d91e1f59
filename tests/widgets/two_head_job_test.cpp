// A whole two-head job as a rigger does it, with mouse and key events where a user would use them
// (file dialogs aside: their paths are given): over the sample, import the ICT-FaceKit neutral as the
// template and facecap as the target, bring in landmarks and fix one by hand, fit, add expressions,
// transfer, play and stop, rig, export; then undo to the start and redo to the end. After every step
// each panel and view shows exactly what a window freshly opened on the same document shows
// (tests/widgets/panel_state.h). Registered with the real heads of ../shared/data (label real-data).
#include "core/io/scene_io.h"
#include "tests/support/fixtures.h"
#include "tests/support/temp_dir.h"
#include "tests/widgets/panel_state.h"
#include "tests/widgets/widget_test_support.h"
#include "widgets/docks/bones_dock.h"
#include "widgets/docks/expressions_dock.h"
#include "widgets/docks/landmark_dock.h"
#include "widgets/docks/transfer_docks.h"
#include "widgets/document/document.h"
#include "widgets/main_window.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QAbstractButton>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <memory>

namespace mien::widgets {

namespace {

// Lets queued updates land (views, panels, the workflow bar).
void settle() {
  for (int k = 0; k < 5; ++k) {
    QCoreApplication::processEvents();
    QTest::qWait(20);
  }
}

// Each panel and view of `shown` against a fresh window on its document.
void expectAsFresh(MainWindow& shown, const std::string& step) {
  settle();
  const test::WindowState now = test::windowState(shown);
  const std::unique_ptr<MainWindow> fresh = test::freshWindowOn(shown);
  const std::string difference = test::stateDifference(now, test::windowState(*fresh));
  EXPECT_TRUE(difference.empty()) << "after " << step << ", what differs from a fresh window:\n" << difference;
  fresh.get()->hide();
  shown.activateWindow();
  (void)QTest::qWaitForWindowActive(&shown);
}

QPushButton* buttonOf(QWidget* panel, const QString& text) {
  for (QPushButton* b : panel->findChildren<QPushButton*>())
    if (b->text() == text) return b;
  ADD_FAILURE() << "no button " << text.toStdString();
  return nullptr;
}

// Clicks the workflow bar's step (1 landmarks .. 5 export).
void clickWorkflowStep(MainWindow& w, int step) {
  auto* bar = w.findChild<QToolBar*>(QStringLiteral("WorkflowToolBar"));
  ASSERT_NE(bar, nullptr);
  auto* action = bar->findChild<QAction*>(QStringLiteral("WorkflowStep%1").arg(step));
  ASSERT_NE(action, nullptr);
  QWidget* button = bar->widgetForAction(action);
  ASSERT_NE(button, nullptr);
  QTest::mouseClick(button, Qt::LeftButton);
  settle();
}

const Landmark* landmarkOf(const Document& doc, const std::string& role, const std::string& name) {
  const auto it = doc.project().landmarks.find(role);
  if (it == doc.project().landmarks.end()) return nullptr;
  for (const Landmark& l : it->second.landmarks)
    if (l.name == name) return &l;
  return nullptr;
}

// Presses a key in `target` until `done` holds (three tries), else clicks `button`, which does the
// same. A shortcut fires only in the active window, and on a display shared with other tests'
// windows (ctest runs them side by side, with no window manager) another one may hold the focus: the
// press is then lost, not late (QTest sends it at once), so trying again never acts twice.
template <class Done>
bool pressOrClick(MainWindow& w, QWidget* target, Qt::Key key, Qt::KeyboardModifiers mods, QWidget* button, Done done) {
  for (int attempt = 0; attempt < 3 && !done(); ++attempt) {
    w.activateWindow();
    (void)QTest::qWaitForWindowActive(&w, 1000);
    target->setFocus();
    QTest::keyClick(target, key, mods);
    QCoreApplication::processEvents();
  }
  if (!done() && button) QTest::mouseClick(button, Qt::LeftButton);
  return done();
}

QWidget* toolbarButton(MainWindow& w, const char* action) {
  auto* a = w.findChild<QAction*>(QString::fromLatin1(action));
  if (!a) return nullptr;
  for (auto* bar : w.findChildren<QToolBar*>())
    if (QWidget* b = bar->widgetForAction(a)) return b;
  return nullptr;
}

// Clicks a landmark's row in the Landmarks panel (which arms the place tool).
void clickRow(LandmarkDock& dock, const QString& name) {
  QTreeWidget* list = dock.list();
  const auto rows = list->findItems(name, Qt::MatchExactly, 0);
  ASSERT_EQ(rows.size(), 1) << name.toStdString();
  list->scrollToItem(rows.front());
  QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(rows.front()).center());
}

}  // namespace

TEST(RealData, TwoHeadJobLeavesEveryPanelAsAFreshOneWouldShowIt) {
  test::TempDir dir;
  MainWindow w;
  w.setErrorDialogs(false);
  w.resize(1280, 720);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  w.resetLayout();  // the default panels, whatever layout another test saved
  w.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
  ASSERT_TRUE(test::openSampleAndWait(w));
  expectAsFresh(w, "opening the sample");
  QUndoStack* undo = w.document()->undoStack();
  std::vector<Project> states{w.document()->project()};
  std::vector<std::string> steps{"the sample"};
  const auto done = [&](const std::string& step) {
    states.push_back(w.document()->project());
    steps.push_back(step);
    expectAsFresh(w, step);
  };

  // Import ICT as the template and facecap as the target: each replaces a sample head, and Clear drops
  // what belonged to the old one.
  for (const auto& [role, file] : {std::pair<std::string, std::string>{"template", "ict-facekit/generic_neutral_mesh.obj"},
                                   {"target", "facecap/facecap_head_neutral.obj"}}) {
    QSignalSpy loaded(&w, &MainWindow::sceneLoaded);
    test::answerNextBox(MainWindow::tr("Clear"));
    ImportSettings settings;
    settings.role = role;
    w.importFile(QString::fromStdString(test::sharedData(file)), settings);
    ASSERT_TRUE(loaded.wait(60000));
    ASSERT_TRUE(loaded.first().at(0).toBool()) << loaded.first().at(1).toString().toStdString();
    EXPECT_EQ(w.document()->project().landmarks.count(role), 0u) << role;
    done("importing the " + role);
  }
  EXPECT_EQ(w.document()->project().find("rig"), nullptr);  // the sample's rig went with its head

  // Landmarks: the heads' own files, then one fixed by hand on the target: choose its row (arming the
  // place tool), remove it with Delete, choose it again and click its place in the target view.
  clickWorkflowStep(w, 1);
  auto* landmarks = w.findChild<LandmarkDock*>();
  ASSERT_NE(landmarks, nullptr);
  emit w.splitView()->left()->activated();
  ASSERT_EQ(landmarks->importFile("template", QString::fromStdString(test::sharedData("ict-facekit/vertex_indices.json"))),
            QString());
  done("importing the template's landmarks");
  emit w.splitView()->right()->activated();
  ASSERT_EQ(landmarks->importFile("target", QStringLiteral(MIEN_SOURCE_DIR "/resources/landmarks/facecap-68.json")), QString());
  done("importing the target's landmarks");
  const Landmark* noseTip = landmarkOf(*w.document(), "target", "ict_30");
  ASSERT_NE(noseTip, nullptr);
  const int noseVertex = noseTip->vertex;
  // The target view is the one the panel works on: a middle click in it (the pan button, no drag)
  // says so, as a rigger's first click there does.
  Viewport* right = w.splitView()->right();
  QTest::mouseClick(right, Qt::MiddleButton, {}, right->rect().center());
  ASSERT_EQ(w.splitView()->active(), right);
  clickRow(*landmarks, QStringLiteral("ict_30"));
  EXPECT_TRUE(pressOrClick(w, landmarks->list(), Qt::Key_Delete, {}, buttonOf(landmarks, LandmarkDock::tr("Remove")),
                           [&] { return landmarkOf(*w.document(), "target", "ict_30") == nullptr; }));
  done("removing a target landmark with Delete");
  clickRow(*landmarks, QStringLiteral("ict_30"));
  settle();
  const Vec3 at = w.document()->project().find("target")->scene->meshes[0].positions.row(noseVertex).transpose();
  QTest::mouseClick(right, Qt::LeftButton, {}, right->project(at).toPoint());
  const Landmark* placed = landmarkOf(*w.document(), "target", "ict_30");
  ASSERT_NE(placed, nullptr) << "the click on the nose tip placed nothing";
  const double diagonal = w.document()->project().find("target")->scene->bounds().diagonal();
  EXPECT_LT((w.document()->project().find("target")->scene->meshes[0].positions.row(placed->vertex).transpose() - at).norm(),
            0.01 * diagonal);
  done("placing a target landmark with a click");

  // Fit (the workflow bar leads to the panel).
  clickWorkflowStep(w, 2);
  auto* fit = w.findChild<CorrespondenceDock*>();
  ASSERT_NE(fit, nullptr);
  {
    QSignalSpy fitted(fit, &CorrespondenceDock::fitted);
    QTest::mouseClick(buttonOf(fit, CorrespondenceDock::tr("Fit")), Qt::LeftButton);
    ASSERT_TRUE(!fitted.isEmpty() || fitted.wait(300000));
    ASSERT_TRUE(fitted.first().at(0).toBool()) << fit->summary()->text().toStdString();
  }
  EXPECT_TRUE(w.document()->project().fitIsCurrent());
  done("fitting");

  // Expressions from ICT's own files onto the template.
  auto* expressions = w.findChild<ExpressionsDock*>();
  ASSERT_NE(expressions, nullptr);
  expressions->show();
  expressions->raise();
  emit w.splitView()->left()->activated();
  QStringList files;
  for (const char* name : {"eyeBlink_L", "jawOpen", "mouthSmile_R"})
    files << QString::fromStdString(test::sharedData(std::string("ict-facekit/") + name + ".obj"));
  ASSERT_EQ(expressions->addShapesFromFiles(files), 3);
  done("adding three expressions from files");

  // Transfer them, play one and stop.
  clickWorkflowStep(w, 3);
  auto* transfer = w.findChild<TransferDock*>();
  ASSERT_NE(transfer, nullptr);
  {
    QSignalSpy transferred(transfer, &TransferDock::transferred);
    QTest::mouseClick(buttonOf(transfer, TransferDock::tr("Transfer All Expressions")), Qt::LeftButton);
    ASSERT_TRUE(!transferred.isEmpty() || transferred.wait(300000));
    ASSERT_TRUE(transferred.first().at(0).toBool()) << transfer->status()->text().toStdString();
  }
  ASSERT_NE(w.document()->project().find("result"), nullptr);
  done("transferring");
  QTest::mouseClick(transfer->playButton(), Qt::LeftButton);
  EXPECT_TRUE(transfer->playing());
  QTest::qWait(400);
  QTest::mouseClick(transfer->playButton(), Qt::LeftButton);
  EXPECT_FALSE(transfer->playing());
  expectAsFresh(w, "playing and stopping the transfer");

  // Rig the template.
  clickWorkflowStep(w, 4);
  auto* bones = w.findChild<BonesDock*>();
  ASSERT_NE(bones, nullptr);
  {
    QSignalSpy rigged(bones, &BonesDock::rigged);
    QTest::mouseClick(buttonOf(bones, BonesDock::tr("Auto-Rig")), Qt::LeftButton);
    ASSERT_TRUE(!rigged.isEmpty() || rigged.wait(300000));
    ASSERT_TRUE(rigged.first().at(0).toBool()) << bones->status()->text().toStdString();
  }
  ASSERT_NE(w.document()->project().find("rig"), nullptr);
  EXPECT_GE(w.document()->project().find("rig")->scene->skeleton.find("jaw"), 0);
  done("rigging");

  // Export the rig (the path the export dialog would give).
  {
    QSignalSpy exported(&w, &MainWindow::exported);
    ExportSettings settings;
    settings.role = "rig";
    w.exportTo(QString::fromStdString(dir.file("job.glb")), settings);
    ASSERT_TRUE(exported.wait(120000));
    ASSERT_TRUE(exported.first().at(0).toBool()) << exported.first().at(1).toString().toStdString();
    EXPECT_FALSE(importScene(dir.file("job.glb")).scene.skeleton.joints.empty());
  }
  expectAsFresh(w, "exporting");

  // Undo to the start with Ctrl+Z, then redo to the end, the panels as fresh ones after each.
  const int end = undo->index();
  ASSERT_EQ(end, static_cast<int>(states.size()) - 1);
  for (int k = end - 1; k >= 0; --k) {
    ASSERT_TRUE(
        pressOrClick(w, &w, Qt::Key_Z, Qt::ControlModifier, toolbarButton(w, "ToolbarUndo"), [&] { return undo->index() == k; }));
    EXPECT_EQ(w.document()->project(), states[static_cast<size_t>(k)]) << "undone to " << steps[static_cast<size_t>(k)];
    expectAsFresh(w, "undoing to " + steps[static_cast<size_t>(k)]);
  }
  for (int k = 1; k <= end; ++k) {
    ASSERT_TRUE(pressOrClick(w, &w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier, toolbarButton(w, "ToolbarRedo"),
                             [&] { return undo->index() == k; }));
    EXPECT_EQ(w.document()->project(), states[static_cast<size_t>(k)]) << "redone to " << steps[static_cast<size_t>(k)];
    expectAsFresh(w, "redoing " + steps[static_cast<size_t>(k)]);
  }
}

}  // namespace mien::widgets
