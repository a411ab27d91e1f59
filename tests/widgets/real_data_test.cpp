// Widget tests on the real heads of ../shared/data (registered only when it is here, label real-data).
#include <QTableWidget>
#include "core/io/scene_io.h"
#include "core/rig/auto_rig.h"
#include "tests/core/rig/rig_test_support.h"
#include "tests/support/fixtures.h"
#include "tests/support/ict_landmarks.h"
#include "tests/support/temp_dir.h"
#include "tests/widgets/widget_test_support.h"
#include "widgets/docks/bones_dock.h"
#include "widgets/docks/expressions_dock.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/main_window.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <iostream>
#include <map>

namespace mien::widgets {

namespace {
// Opens the ICT-FaceKit neutral in a shown window; false (with the reason) when it did not load.
::testing::AssertionResult openIct(MainWindow& w) {
  w.resize(1400, 800);
  w.show();
  QSignalSpy loaded(&w, &MainWindow::sceneLoaded);
  w.openFile(QString::fromStdString(test::sharedData("ict-facekit/generic_neutral_mesh.obj")));
  if (!loaded.wait(60000)) return ::testing::AssertionFailure() << "the ICT head did not load within 60 s";
  return ::testing::AssertionSuccess();
}
}  // namespace

// A static head to a posable rig in a file, in three actions: open the ICT-FaceKit neutral (26,719
// vertices, eyeballs, teeth and lashes as separate pieces), Auto-Rig, export GLB. The time is printed
// (the figure in docs/user-guide.md), not asserted.
TEST(RealData, AStaticHeadBecomesAnExportedRigInThreeActions) {
  MainWindow w;
  w.resize(1400, 800);
  w.show();
  test::TempDir dir;
  const std::string out = dir.file("ict_rig.glb");
  auto* dock = w.findChild<BonesDock*>();
  ASSERT_NE(dock, nullptr);
  QSignalSpy loaded(&w, &MainWindow::sceneLoaded);
  QSignalSpy rigged(dock, &BonesDock::rigged);
  QSignalSpy exported(&w, &MainWindow::exported);
  QElapsedTimer clock;
  clock.start();
  w.openFile(QString::fromStdString(test::sharedData("ict-facekit/generic_neutral_mesh.obj")));  // 1
  ASSERT_TRUE(loaded.wait(60000));
  ASSERT_TRUE(loaded.first().at(0).toBool()) << loaded.first().at(1).toString().toStdString();
  const double openSeconds = clock.elapsed() / 1e3;
  const int steps = w.document()->undoStack()->count();
  dock->autoRig();  // 2
  ASSERT_TRUE(rigged.wait(60000));
  ASSERT_TRUE(rigged.first().at(0).toBool());
  const double rigSeconds = clock.elapsed() / 1e3 - openSeconds;
  ExportSettings settings;
  settings.role = "rig";
  w.exportTo(QString::fromStdString(out), settings);  // 3
  ASSERT_TRUE(exported.wait(60000));
  ASSERT_TRUE(exported.first().at(0).toBool()) << exported.first().at(1).toString().toStdString();
  const double total = clock.elapsed() / 1e3;
  std::cout << "ICT static head -> exported rig: open " << openSeconds << " s, auto-rig " << rigSeconds << " s, export "
            << total - openSeconds - rigSeconds << " s; total " << total << " s\n";
  // The file holds the rig: every vertex weighted, the facial bones, and a clip that poses the head.
  const Scene back = importScene(out).scene;
  EXPECT_GE(back.skeleton.joints.size(), 36u);  // root, neck, head, head_end + 32 facial (no landmarks: no eyes, no jaw)
  EXPECT_GE(back.skeleton.find("face_31"), 0);
  test::expectValidWeights(back);
  bool turns = false;
  for (const Animation& a : back.animations) turns |= a.name == "head_turn" && !a.jointChannels.empty();
  EXPECT_TRUE(turns);
  EXPECT_EQ(w.document()->undoStack()->count(), steps + 1);  // the rig is one undo step
}

// Sculpting on the ICT head (26,719 vertices) in the Expressions panel: a drag at the left mouth
// corner, symmetric, reaches the mirrored corner; the panel's whole update (solve and view) is timed
// and printed (tests never assert a time; bench_anim has the solve alone).
TEST(RealData, SculptingTheIctHeadIsInteractive) {
  MainWindow w;
  ASSERT_TRUE(openIct(w));
  auto* dock = w.findChild<ExpressionsDock*>();
  ASSERT_NE(dock, nullptr);
  dock->raise();
  QCoreApplication::processEvents();
  dock->addShape();
  dock->setCurrent(dock->list()->rowCount() - 1);
  dock->setSymmetric(true);
  dock->setRadius(0.15);
  const std::vector<Landmark> marks = test::ictLandmarks(test::sharedData("ict-facekit/vertex_indices.json"));
  int corner = -1, twin = -1;
  for (const Landmark& l : marks) {
    if (l.name == "mouth_corner_L") corner = l.vertex;
    if (l.name == "mouth_corner_R") twin = l.vertex;
  }
  ASSERT_GE(corner, 0);
  QElapsedTimer clock;
  clock.start();
  dock->beginSculpt(corner);
  const double factorMs = clock.nsecsElapsed() / 1e6;
  clock.restart();
  const int updates = 20;
  QSignalSpy drawn(w.findChild<SplitView*>()->left(), &Viewport::frameDrawn);
  for (int k = 1; k <= updates; ++k) {
    dock->dragSculpt(Vec3(0.02 * k, 0.03 * k, 0.0));
    w.findChild<SplitView*>()->left()->repaint();  // drawn now, as the next frame would draw it
  }
  const double updateMs = clock.nsecsElapsed() / 1e6 / updates;
  dock->endSculpt();
  std::cout << "ICT sculpt: grab (factorise) " << factorMs << " ms, each drag update (solve and draw) " << updateMs << " ms, "
            << drawn.count() << " frames drawn\n";
  const MeshPart& head = w.document()->project().find("template")->scene->meshes[0];
  const MatrixX3d& d = head.morphTargets.back().deltas;
  EXPECT_LT((d.row(corner) - Eigen::RowVector3d(0.4, 0.6, 0.0)).norm(), 1e-9);
  EXPECT_GT(d(twin, 1), 0.3);  // the other corner follows, mirrored
  EXPECT_LT(d(twin, 0), -0.2);
}

// The Bones panel's density slider on the ICT head (26,719 vertices, its 68 landmarks; 8,481-vertex
// facial mask): while it moves, each value's bones reach the view off the GUI thread; released, the
// released value's previewed bones show before the re-rig's weights, which follow in the background
// while the view keeps drawing. The times (from the value's request to its bones drawn) are printed
// for docs/rig.md, not asserted.
TEST(RealData, TheDensitySliderShowsTheIctHeadsNewBonesWhileItsWeightsFollow) {
  MainWindow w;
  ASSERT_TRUE(openIct(w));
  Project p = w.document()->project();
  p.landmarks["template"].landmarks = test::ictLandmarks(test::sharedData("ict-facekit/vertex_indices.json"));
  w.document()->undoStack()->push(new ProjectCommand(w.document(), std::move(p), QStringLiteral("ICT landmarks")));
  auto* dock = w.findChild<BonesDock*>();
  ASSERT_NE(dock, nullptr);
  dock->raise();
  QSignalSpy rigged(dock, &BonesDock::rigged);
  dock->autoRig();
  ASSERT_TRUE(rigged.wait(60000));
  ASSERT_TRUE(rigged.first().at(0).toBool());
  Viewport* left = w.findChild<SplitView*>()->left();
  const auto facial = [&] { return facialJointCount(left->scene().skeleton); };
  // Times are taken in the signals' handlers (the first frame drawn with the bones asked), the event
  // loop running freely meanwhile.
  QElapsedTimer clock;
  int want = 0;
  double drawnMs = -1.0;
  std::vector<double> frames;  // when each frame was drawn
  const QObject scope;         // ends the connections below before the values they write
  QObject::connect(left, &Viewport::frameDrawn, &scope, [&] {
    frames.push_back(clock.nsecsElapsed() / 1e6);
    if (drawnMs < 0.0 && facial() == want) drawnMs = frames.back();
  });
  const auto waitUntil = [](const std::function<bool()>& done, const auto* sender, auto signal) {
    QEventLoop loop;
    QObject::connect(sender, signal, &loop, [&] {
      if (done()) loop.quit();
    });
    QTimer::singleShot(30000, &loop, &QEventLoop::quit);
    if (!done()) loop.exec();
    return done();
  };
  QSlider* slider = dock->boneSlider();
  slider->setSliderDown(true);
  std::map<int, double> movingMs;
  for (int bones : {16, 24, 32, 48, 64}) {
    want = bones;
    drawnMs = -1.0;
    clock.start();
    slider->setValue(bones);
    ASSERT_TRUE(waitUntil([&] { return drawnMs >= 0.0; }, left, &Viewport::frameDrawn)) << bones;
    movingMs[bones] = drawnMs;
  }
  // Released at 40: the bones drawn at once, the weights in the background while the view is
  // orbited (a frame asked every 16 ms): the longest time between two frames drawn meanwhile.
  rigged.clear();
  want = 40;
  drawnMs = -1.0;
  frames.clear();
  clock.start();
  slider->setValue(40);
  slider->setSliderDown(false);
  EXPECT_TRUE(w.busy());
  QTimer orbit;
  orbit.setInterval(16);
  QObject::connect(&orbit, &QTimer::timeout, [&] {
    left->camera().orbit(2.0f, 0.0f);
    left->update();
  });
  orbit.start();
  ASSERT_TRUE(waitUntil([&] { return !rigged.isEmpty(); }, dock, &BonesDock::rigged));
  const double riggedMs = clock.nsecsElapsed() / 1e6;
  orbit.stop();
  ASSERT_TRUE(rigged.first().at(0).toBool());
  EXPECT_GE(drawnMs, 0.0);  // the 40 bones were drawn before the rig came in
  EXPECT_EQ(facialJointCount(w.document()->project().find("rig")->scene->skeleton), 40);
  ASSERT_GE(frames.size(), 2u);
  double longest = 0.0;
  for (size_t k = 1; k < frames.size(); ++k) longest = std::max(longest, frames[k] - frames[k - 1]);
  std::cout << "ICT density slider, moving (value to its bones drawn):";
  for (const auto& [bones, ms] : movingMs) std::cout << " " << bones << " bones " << ms << " ms;";
  std::cout << " released at 40: bones drawn " << drawnMs << " ms, the rig with weights " << riggedMs << " ms, " << frames.size()
            << " frames drawn meanwhile while orbiting, the longest gap " << longest << " ms\n";
}

}  // namespace mien::widgets
