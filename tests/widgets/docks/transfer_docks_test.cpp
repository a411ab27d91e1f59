// The Correspondence and Transfer panels on the sample project: Fit in the background as one undo
// step, staleness, the fitted view, transfer of every expression, preview and export of the result.
#include "widgets/docks/transfer_docks.h"

#include "core/io/scene_io.h"
#include "tests/support/temp_dir.h"
#include "tests/widgets/widget_test_support.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/document/timeline.h"
#include "widgets/main_window.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace mien::widgets {

namespace {}  // namespace

TEST(CorrespondenceDock, FitIsOneUndoStepAndGoesStaleWhenALandmarkMoves) {
  MainWindow w;
  w.resize(1400, 800);
  w.show();
  ASSERT_TRUE(test::openSampleAndWait(w));
  auto* dock = w.findChild<CorrespondenceDock*>();
  ASSERT_NE(dock, nullptr);
  EXPECT_FALSE(w.document()->project().fit.result);
  QSignalSpy fitted(dock, &CorrespondenceDock::fitted);
  dock->fit();
  ASSERT_TRUE(fitted.wait(30000));
  ASSERT_TRUE(fitted.first().at(0).toBool());
  const Project& p = w.document()->project();
  ASSERT_TRUE(p.fit.result);
  EXPECT_TRUE(p.fitIsCurrent());
  EXPECT_EQ(p.fit.result->refine.after.count(), 0);
  EXPECT_EQ(dock->violations()->count(), 0);
  EXPECT_EQ(w.document()->undoStack()->count(), 1);
  EXPECT_TRUE(dock->summary()->text().contains("fold-overs"));
  EXPECT_EQ(p.fit.targetResidual.size(), static_cast<size_t>(p.find("target")->scene->meshes[0].vertexCount()));

  // The fitted template in the target view, and back.
  Viewport* right = w.splitView()->right();
  dock->setShowFitted(true);
  EXPECT_EQ(right->scene().meshes[0].vertexCount(), p.find("template")->scene->meshes[0].vertexCount());
  dock->setShowFitted(false);
  EXPECT_EQ(right->scene().meshes[0].vertexCount(), p.find("target")->scene->meshes[0].vertexCount());

  // Moving a landmark makes the fit stale; undo makes it current again.
  Project moved = w.document()->project();
  moved.landmarks["target"].landmarks[0].vertex += 1;
  w.document()->undoStack()->push(new ProjectCommand(w.document(), std::move(moved), "move"));
  EXPECT_FALSE(w.document()->project().fitIsCurrent());
  EXPECT_TRUE(dock->summary()->text().contains("Stale"));
  w.document()->undoStack()->undo();
  EXPECT_TRUE(w.document()->project().fitIsCurrent());
  w.document()->undoStack()->undo();  // the fit itself
  EXPECT_FALSE(w.document()->project().fit.result);

  // Mask edits: nothing selected does nothing; a template selection excluded makes a fit stale and
  // the next fit leaves those vertices out.
  EXPECT_EQ(dock->editMask(true), 0);
  dock->fit();
  ASSERT_TRUE(fitted.wait(30000));
  const int before = w.document()->project().fit.result->maskedVertices;
  std::vector<int> chosen;
  for (int v = 100; v < 160; ++v) chosen.push_back(v);
  w.document()->undoStack()->push(new SelectionCommand(w.document(), {"template", 0, chosen, {}}, false, "select"));
  EXPECT_EQ(dock->editMask(true), 60);
  EXPECT_FALSE(w.document()->project().fitIsCurrent());
  dock->fit();
  ASSERT_TRUE(fitted.wait(30000));
  EXPECT_EQ(w.document()->project().fit.result->maskedVertices, before - 60);
  dock->clearMaskEdits();
  EXPECT_TRUE(w.document()->project().maskExclude.empty());
}

TEST(CorrespondenceDock, DraggingAPointOfTheFitPinsItAndReFitsFromTheRefine) {
  MainWindow w;
  w.resize(1400, 800);
  w.show();
  ASSERT_TRUE(test::openSampleAndWait(w));
  auto* dock = w.findChild<CorrespondenceDock*>();
  QSignalSpy fitted(dock, &CorrespondenceDock::fitted);
  Viewport* right = w.splitView()->right();
  w.setTool(MainWindow::Tool::Pins);
  // Before a fit the tool refuses and says why.
  const QPoint centre(right->width() / 2, right->height() / 2);
  QTest::mouseClick(right, Qt::LeftButton, {}, centre);
  EXPECT_TRUE(dock->summary()->text().contains("Fit first"));
  dock->fit();
  ASSERT_TRUE(fitted.wait(30000));
  dock->setShowFitted(true);
  right->frameAll();
  QCoreApplication::processEvents();
  const int steps = w.document()->undoStack()->count();
  const auto before = w.document()->project().fit.result;
  // Drag from the middle of the face up by 2 % of the head's size (however many pixels that is in
  // this view), in real mouse events.
  const auto pressed = right->pickSurface(centre);
  ASSERT_TRUE(pressed);
  const int up =
      std::max(6, static_cast<int>(std::lround(0.02 * before->targetDiagonal / right->worldPerPixel(pressed->position))));
  QTest::mousePress(right, Qt::LeftButton, {}, centre);
  for (int i = 1; i <= 6; ++i) {
    const QPoint p = centre - QPoint(0, up * i / 6);
    QMouseEvent move(QEvent::MouseMove, QPointF(p), right->mapToGlobal(QPointF(p)), Qt::NoButton, Qt::LeftButton, {});
    QApplication::sendEvent(right, &move);
  }
  QTest::mouseRelease(right, Qt::LeftButton, {}, centre - QPoint(0, up));
  ASSERT_TRUE(fitted.wait(30000));
  const Project& p = w.document()->project();
  ASSERT_EQ(p.fitPins.size(), 1u);
  const FitPin pin = p.fitPins[0];
  EXPECT_TRUE(p.fitIsCurrent());
  EXPECT_EQ(p.fit.result->firstRun, FitStage::Refine);
  EXPECT_EQ(p.fit.result->refine.after.count(), 0);
  const double diag = p.fit.result->targetDiagonal;
  // The vertex moved up to where it was dropped (on the target surface).
  const Vec3 was = before->fitted.row(pin.vertex).transpose(), now = p.fit.result->fitted.row(pin.vertex).transpose();
  EXPECT_GT((now - was).norm(), 0.005 * diag);
  EXPECT_LT((now - pin.position).norm(), 0.002 * diag);
  EXPECT_TRUE(dock->summary()->text().contains("pinned"));
  EXPECT_EQ(w.document()->undoStack()->count(), steps + 1);
  // Undo takes the pin and its fit back at once.
  w.document()->undoStack()->undo();
  EXPECT_TRUE(w.document()->project().fitPins.empty());
  EXPECT_EQ(w.document()->project().fit.result, before);
  w.document()->undoStack()->redo();
  // Ctrl+click on the pin removes it.
  QTest::mouseClick(right, Qt::LeftButton, Qt::ControlModifier, right->project(pin.position).toPoint());
  ASSERT_TRUE(fitted.wait(30000));
  EXPECT_TRUE(w.document()->project().fitPins.empty());
  EXPECT_TRUE(w.document()->project().fitIsCurrent());
}

TEST(TransferDock, TransfersEveryExpressionPreviewsAndExports) {
  MainWindow w;
  w.resize(1400, 800);
  w.show();
  ASSERT_TRUE(test::openSampleAndWait(w));
  auto* transfer = w.findChild<TransferDock*>();
  auto* correspondence = w.findChild<CorrespondenceDock*>();
  ASSERT_NE(transfer, nullptr);
  QSignalSpy done(transfer, &TransferDock::transferred);
  transfer->transferAll();  // no fit yet: refused with a message
  ASSERT_EQ(done.count(), 1);
  EXPECT_FALSE(done.takeFirst().at(0).toBool());
  QSignalSpy fitted(correspondence, &CorrespondenceDock::fitted);
  correspondence->fit();
  ASSERT_TRUE(fitted.wait(30000));
  transfer->transferAll();
  ASSERT_TRUE(done.wait(30000));
  ASSERT_TRUE(done.first().at(0).toBool());
  const SourceMesh* result = w.document()->project().find("result");
  ASSERT_NE(result, nullptr);
  const MeshPart& r = result->scene->meshes[0];
  EXPECT_EQ(r.morphTargets.size(), w.document()->project().find("template")->scene->meshes[0].morphTargets.size());
  EXPECT_EQ(r.vertexCount(), w.document()->project().find("target")->scene->meshes[0].vertexCount());
  for (const auto& m : r.morphTargets)
    EXPECT_GT(m.deltas.rowwise().norm().maxCoeff(), 0.1) << m.name;  // each one moves something
  EXPECT_EQ(w.document()->undoStack()->count(), 2);
  // The result plays the copied expressions in turn (neutral -> expression -> neutral).
  const Animation* clip = nullptr;
  for (const auto& a : result->scene->animations)
    if (a.name == "expressions") clip = &a;
  ASSERT_NE(clip, nullptr);
  ASSERT_EQ(clip->morphChannels.size(), 1u);
  EXPECT_EQ(clip->morphChannels[0].weights.cols(), static_cast<Eigen::Index>(r.morphTargets.size()));
  EXPECT_NO_THROW(validateScene(*result->scene));

  // Preview: jawOpen at full weight moves the result in the target view.
  const auto items = transfer->expressions()->findItems("jawOpen", Qt::MatchExactly);
  ASSERT_EQ(items.size(), 1);
  transfer->expressions()->setCurrentItem(items.first());
  transfer->preview(1.0);
  Viewport* right = w.splitView()->right();
  const double moved = (right->scene().meshes[0].positions - r.positions).rowwise().norm().maxCoeff();
  EXPECT_GT(moved, 0.5);
  transfer->preview(0.0);
  EXPECT_LT((right->scene().meshes[0].positions - r.positions).cwiseAbs().maxCoeff(), 1e-12);
  // The self-check of the selected expression: its line, and the template coloured by it.
  const QString line = transfer->selfCheckText();
  EXPECT_TRUE(line.contains("(mouth)")) << line.toStdString();
  transfer->selfCheckColours()->setChecked(true);
  Viewport* left = w.splitView()->left();
  EXPECT_TRUE(left->scalarFieldLabel().contains("self-check")) << left->scalarFieldLabel().toStdString();
  transfer->selfCheckColours()->setChecked(false);
  // Undone, the result is gone and so is the self-check.
  w.document()->undoStack()->undo();
  EXPECT_TRUE(transfer->selfCheckText().isEmpty());
  w.document()->undoStack()->redo();
  EXPECT_EQ(transfer->selfCheckText(), line);
  // A second transfer (deformation transfer); undo goes back to the first result and its own check.
  transfer->findChild<QComboBox*>()->setCurrentIndex(1);
  transfer->transferAll();
  ASSERT_TRUE(done.wait(30000));
  const QString second = transfer->selfCheckText();
  EXPECT_FALSE(second.isEmpty());
  w.document()->undoStack()->undo();
  EXPECT_EQ(transfer->selfCheckText(), line);
  w.document()->undoStack()->redo();
  EXPECT_EQ(transfer->selfCheckText(), second);
  transfer->findChild<QComboBox*>()->setCurrentIndex(0);

  // The result exports like any mesh of the project.
  test::TempDir dir;
  QSignalSpy exported(&w, &MainWindow::exported);
  ExportSettings settings;
  settings.role = "result";
  w.exportTo(QString::fromStdString(dir.file("result.glb")), settings);
  ASSERT_TRUE(exported.wait(20000));
  EXPECT_TRUE(exported.first().at(0).toBool()) << exported.first().at(1).toString().toStdString();
  // The message says the file's size.
  const QString size =
      QLocale().toString(static_cast<double>(std::filesystem::file_size(dir.file("result.glb"))) / 1000.0, 'f', 0);
  EXPECT_TRUE(exported.first().at(1).toString().contains(size + QStringLiteral(" kB")))
      << exported.first().at(1).toString().toStdString();
  const Scene back = importScene(dir.file("result.glb")).scene;
  bool animated = false;
  for (const auto& a : back.animations) animated = animated || (a.name == "expressions" && !a.morphChannels.empty());
  EXPECT_TRUE(animated);
  // Dense blend shapes on request: a larger file, the same shapes.
  settings.options.sparseMorphs = false;
  w.exportTo(QString::fromStdString(dir.file("dense.glb")), settings);
  ASSERT_TRUE(exported.wait(20000));
  EXPECT_TRUE(exported.last().at(0).toBool()) << exported.last().at(1).toString().toStdString();
  EXPECT_GT(std::filesystem::file_size(dir.file("dense.glb")), std::filesystem::file_size(dir.file("result.glb")));
  EXPECT_EQ(importScene(dir.file("dense.glb")).scene.meshes[0].morphTargets.size(), back.meshes[0].morphTargets.size());
}

}  // namespace mien::widgets

namespace mien::widgets {

TEST(TransferDock, PlayRunsOnTheTimelineAndStopLeavesNoPartWayWeight) {
  MainWindow w;
  w.resize(1400, 800);
  w.show();
  ASSERT_TRUE(test::openSampleAndWait(w));
  auto* transfer = w.findChild<TransferDock*>();
  auto* correspondence = w.findChild<CorrespondenceDock*>();
  QSignalSpy fitted(correspondence, &CorrespondenceDock::fitted);
  correspondence->fit();
  ASSERT_TRUE(fitted.wait(30000));
  QSignalSpy done(transfer, &TransferDock::transferred);
  transfer->transferAll();
  ASSERT_TRUE(done.wait(30000));
  transfer->show();
  transfer->raise();
  const auto items = transfer->expressions()->findItems("jawOpen", Qt::MatchExactly);
  ASSERT_EQ(items.size(), 1);
  transfer->expressions()->setCurrentItem(items.first());
  const MeshPart& rest = w.document()->project().find("result")->scene->meshes[0];
  Viewport* right = w.splitView()->right();
  auto offRest = [&] { return (right->scene().meshes[0].positions - rest.positions).rowwise().norm().maxCoeff(); };

  // Play (a real click) takes the Timeline: the button reads Stop, the Timeline names the clip and plays.
  QTest::mouseClick(transfer->playButton(), Qt::LeftButton);
  Timeline* timeline = w.timeline();
  EXPECT_EQ(timeline->owner(), transfer);
  EXPECT_TRUE(timeline->playing());
  EXPECT_TRUE(timeline->label().contains("jawOpen")) << timeline->label().toStdString();
  EXPECT_EQ(transfer->playButton()->text(), TransferDock::tr("Stop"));
  // Half way through the clip the expression is at full weight.
  timeline->setPlaying(false);
  EXPECT_FALSE(transfer->playing());  // the Timeline's Stop stops the panel too
  EXPECT_LT(offRest(), 1e-12);        // and leaves the slider's weight (0), not a part-way one
  QTest::mouseClick(transfer->playButton(), Qt::LeftButton);
  timeline->setTime(timeline->duration() / 2.0);
  EXPECT_GT(offRest(), 0.5);
  // Stop in the middle: back to the slider's weight.
  QTest::mouseClick(transfer->playButton(), Qt::LeftButton);
  EXPECT_EQ(transfer->playButton()->text(), TransferDock::tr("Play"));
  EXPECT_NE(timeline->owner(), transfer);
  EXPECT_LT(offRest(), 1e-12);

  // Another panel taking the Timeline stops this one the same way.
  QTest::mouseClick(transfer->playButton(), Qt::LeftButton);
  timeline->setTime(timeline->duration() / 2.0);
  QObject other;
  timeline->claim(&other, QStringLiteral("another panel"));
  EXPECT_FALSE(transfer->playing());
  EXPECT_LT(offRest(), 1e-12);
  timeline->release(&other);
  // So does leaving the panel.
  QTest::mouseClick(transfer->playButton(), Qt::LeftButton);
  ASSERT_TRUE(transfer->playing());
  transfer->hide();
  EXPECT_FALSE(transfer->playing());
  EXPECT_FALSE(timeline->playing());
}

}  // namespace mien::widgets

namespace mien::widgets {

TEST(CorrespondenceDock, TheDistanceMapIsInMillimetresOverTheFittedPartAndSurvivesARefit) {
  MainWindow w;
  w.resize(1280, 720);
  w.show();
  ASSERT_TRUE(test::openSampleAndWait(w));
  auto* dock = w.findChild<CorrespondenceDock*>();
  QSignalSpy fitted(dock, &CorrespondenceDock::fitted);
  dock->fit();
  ASSERT_TRUE(fitted.wait(30000));
  dock->distanceColours()->setChecked(true);
  Viewport* right = w.splitView()->right();
  EXPECT_TRUE(right->scalarFieldLabel().contains("target")) << right->scalarFieldLabel().toStdString();
  // The ramp ends at the 99th percentile of the covered vertices, in millimetres: the summary's mean
  // (also in mm) lies inside it.
  const Project& p = w.document()->project();
  const FitResult& r = *p.fit.result;
  const double meanMm = r.residualMean * r.targetDiagonal * 10.0;
  EXPECT_EQ(right->scalarLow(), 0.0f);
  EXPECT_GT(right->scalarHigh(), meanMm);
  EXPECT_LT(right->scalarHigh(), 100.0 * meanMm);
  EXPECT_TRUE(dock->summary()->text().contains("mm")) << dock->summary()->text().toStdString();
  // Vertices the fit does not reach carry no value, and are not coloured.
  int uncovered = 0;
  for (float v : p.fit.targetResidual) uncovered += v < 0.0f;
  int covered = static_cast<int>(p.fit.targetResidual.size()) - uncovered;
  EXPECT_GT(covered, 0);
  // Shown on the fitted template, the map stays (the fitted vertices' distance to the target).
  dock->setShowFitted(true);
  EXPECT_TRUE(right->scalarFieldLabel().contains("fitted")) << right->scalarFieldLabel().toStdString();
  EXPECT_EQ(p.fit.fittedResidual.size(), static_cast<size_t>(p.find("template")->scene->meshes[0].vertexCount()));
  dock->setShowFitted(false);
  // A re-fit (another refine) keeps the box and the colours.
  dock->fit();
  ASSERT_TRUE(fitted.wait(30000));
  EXPECT_TRUE(dock->distanceColours()->isChecked());
  EXPECT_FALSE(right->scalarFieldLabel().isEmpty());
  // The summary of a re-fit of nothing changed says so plainly.
  EXPECT_FALSE(dock->summary()->text().contains("the no stage")) << dock->summary()->text().toStdString();
}

}  // namespace mien::widgets

namespace mien::widgets {

TEST(TransferDock, ATemplateWithoutExpressionsIsToldSoAndNothingIsAdded) {
  MainWindow w;
  w.resize(1280, 720);
  w.show();
  ASSERT_TRUE(test::openSampleAndWait(w));
  Project p = w.document()->project();
  auto bare = std::make_shared<Scene>(*p.find("template")->scene);
  for (MeshPart& m : bare->meshes) m.morphTargets.clear();
  p.setMesh({"template", "", true, bare});
  w.document()->reset(std::move(p), QString());
  auto* correspondence = w.findChild<CorrespondenceDock*>();
  QSignalSpy fitted(correspondence, &CorrespondenceDock::fitted);
  correspondence->fit();
  ASSERT_TRUE(fitted.wait(30000));
  auto* transfer = w.findChild<TransferDock*>();
  QSignalSpy done(transfer, &TransferDock::transferred);
  const int steps = w.document()->undoStack()->count();
  transfer->transferAll();
  ASSERT_EQ(done.count(), 1);
  EXPECT_FALSE(done.first().at(0).toBool());
  EXPECT_TRUE(transfer->status()->text().contains("no expressions")) << transfer->status()->text().toStdString();
  EXPECT_EQ(w.document()->undoStack()->count(), steps);
  EXPECT_EQ(w.document()->project().find("result"), nullptr);
  // Play has nothing to play either, and says so.
  transfer->setPlaying(true);
  EXPECT_FALSE(transfer->playing());
}

}  // namespace mien::widgets
