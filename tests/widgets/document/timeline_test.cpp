// The shared timeline: its clock (clamping, stepping, looping, stopping at the end, playback at the wall
// clock's pace), the claim that hands it from one panel to another, and the Timeline panel's controls.
#include "widgets/document/timeline.h"

#include "widgets/docks/timeline_dock.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QMainWindow>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTest>
#include <QToolButton>

#include <gtest/gtest.h>

namespace mien::widgets {

TEST(Timeline, ClampsStepsLoopsAndStopsAtTheEnd) {
  Timeline t;
  t.setFrames(48);
  t.setFps(24);
  EXPECT_DOUBLE_EQ(t.duration(), 2.0);
  QSignalSpy times(&t, &Timeline::timeChanged);
  t.setTime(5.0);
  EXPECT_DOUBLE_EQ(t.time(), 2.0);
  EXPECT_EQ(t.frame(), 48);
  t.setTime(-1.0);
  EXPECT_DOUBLE_EQ(t.time(), 0.0);
  t.setTime(std::numeric_limits<double>::quiet_NaN());
  EXPECT_DOUBLE_EQ(t.time(), 0.0);
  EXPECT_EQ(times.count(), 2);  // 5 → 2 s, then back to 0; NaN at 0 is no change
  t.setFrame(12);
  EXPECT_DOUBLE_EQ(t.time(), 0.5);
  t.step(1);
  EXPECT_EQ(t.frame(), 13);
  // Looping, a step back from frame 0 is the last frame; advancing past the end wraps.
  t.setFrame(0);
  t.step(-1);
  EXPECT_EQ(t.frame(), 48);
  t.setTime(1.9);
  t.advance(0.3);
  EXPECT_NEAR(t.time(), 0.2, 1e-12);
  // Without the loop, playback stops at the last frame.
  t.setLoop(false);
  QSignalSpy playing(&t, &Timeline::playingChanged);
  t.setPlaying(true);
  t.setTime(1.9);
  t.advance(0.3);
  EXPECT_DOUBLE_EQ(t.time(), 2.0);
  EXPECT_FALSE(t.playing());
  ASSERT_EQ(playing.count(), 2);
  // Play at the end starts over.
  t.setPlaying(true);
  EXPECT_DOUBLE_EQ(t.time(), 0.0);
  t.setPlaying(false);
  // Shortening the clip pulls the time into it; frames and fps have floors.
  t.setTime(2.0);
  t.setFrames(12);
  EXPECT_DOUBLE_EQ(t.time(), 0.5);
  t.setFrames(0);
  EXPECT_EQ(t.frames(), 1);
  t.setFps(0);
  EXPECT_EQ(t.fps(), 1.0);
  t.setFps(1000);
  EXPECT_EQ(t.fps(), 240.0);
}

TEST(Timeline, PlaysAtTheWallClocksPace) {
  Timeline t;
  t.setFrames(240);
  t.setFps(24);
  QElapsedTimer wall;
  wall.start();
  t.setPlaying(true);
  QTest::qWait(300);
  t.setPlaying(false);
  const double elapsed = static_cast<double>(wall.elapsed()) / 1000.0;
  // The clip moved on, never faster than the wall clock (a slow machine skips, it does not speed up).
  EXPECT_GT(t.time(), 0.0);
  EXPECT_LE(t.time(), elapsed + 1e-3);
}

TEST(Timeline, AClaimHandsItFromOnePanelToAnother) {
  Timeline t;
  QObject detail, bones;
  QSignalSpy claimed(&t, &Timeline::claimed);
  t.claim(&detail, "Detail", 24, 24);
  EXPECT_EQ(t.owner(), &detail);
  t.setPlaying(true);
  t.setTime(0.5);
  // Another panel takes it with its clip: playback stops, the time is kept when it fits.
  t.claim(&bones, "Rig clip chew", 48, 30);
  EXPECT_EQ(t.owner(), &bones);
  EXPECT_EQ(t.label(), "Rig clip chew");
  EXPECT_FALSE(t.playing());
  EXPECT_EQ(t.frames(), 48);
  EXPECT_EQ(t.fps(), 30.0);
  EXPECT_DOUBLE_EQ(t.time(), 0.5);
  ASSERT_EQ(claimed.count(), 2);
  EXPECT_EQ(claimed.last().at(0).value<QObject*>(), &bones);
  // Only the owner can give it back; a claim by the owner again is not a new owner.
  t.release(&detail);
  EXPECT_EQ(t.owner(), &bones);
  t.claim(&bones, "Rig clip blink");
  EXPECT_EQ(claimed.count(), 2);
  EXPECT_EQ(t.frames(), 48);
  t.release(&bones);
  EXPECT_EQ(t.owner(), nullptr);
  EXPECT_EQ(claimed.count(), 3);
  // An owner that goes away leaves the timeline free.
  {
    QObject brief;
    t.claim(&brief, "Brief");
  }
  EXPECT_EQ(t.owner(), nullptr);
}

TEST(TimelineDock, TheControlsDriveTheClockAndFollowIt) {
  QMainWindow window;
  Timeline t;
  auto* dock = new TimelineDock(&t, &window);
  window.addDockWidget(Qt::BottomDockWidgetArea, dock);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QObject owner;
  t.claim(&owner, "Detail", 30, 24);
  EXPECT_EQ(dock->scrubBar()->maximum(), 30);
  EXPECT_EQ(dock->framesBox()->value(), 30);
  EXPECT_EQ(dock->ownerLabel()->text(), "Detail");
  dock->scrubBar()->setValue(12);
  EXPECT_EQ(t.frame(), 12);
  t.setFrame(6);
  EXPECT_EQ(dock->scrubBar()->value(), 6);
  dock->framesBox()->setValue(60);
  EXPECT_EQ(t.frames(), 60);
  dock->fpsBox()->setValue(30);
  EXPECT_EQ(t.fps(), 30.0);
  t.setFrame(6);
  // The shortcuts work anywhere in the window: a frame on, a frame back, to the start, play.
  window.activateWindow();
  QTest::keyClick(&window, Qt::Key_Period);
  EXPECT_EQ(t.frame(), 7);
  QTest::keyClick(&window, Qt::Key_Comma);
  QTest::keyClick(&window, Qt::Key_Comma);
  EXPECT_EQ(t.frame(), 5);
  QTest::keyClick(&window, Qt::Key_Home);
  EXPECT_EQ(t.frame(), 0);
  QTest::keyClick(&window, Qt::Key_Space);
  EXPECT_TRUE(t.playing());
  EXPECT_TRUE(dock->playButton()->isChecked());
  dock->playButton()->click();
  EXPECT_FALSE(t.playing());
  t.release(&owner);
  EXPECT_EQ(dock->ownerLabel()->text(), "Nothing to play");
}

}  // namespace mien::widgets
