#pragma once
/// \file
/// The workstation's one clock: the time every animated preview (detail patterns, rig clips,
/// tears) is shown at, with the clip's length in frames and its frame rate, play/pause and loop.
///
/// Panels share it: a panel that wants to animate the view takes the timeline (claim) with its clip's
/// length and a label ("Detail", "Rig clip chew"); from then on only it acts on timeChanged, and the
/// panel that had it before is told (claimed with another owner) and stops. Playback runs at the wall
/// clock's pace (a slow frame skips time rather than slowing the clip), and stops or wraps at the end.

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

namespace mien::widgets {

class Timeline : public QObject {
  Q_OBJECT
 public:
  explicit Timeline(QObject* parent = nullptr);
  /// Seconds from the start of the clip, in [0, duration()].
  [[nodiscard]] double time() const { return m_time; }
  /// The frame shown: time × fps, rounded down, in [0, frames()].
  [[nodiscard]] int frame() const;
  [[nodiscard]] int frames() const { return m_frames; }
  [[nodiscard]] double fps() const { return m_fps; }
  /// frames() / fps() seconds.
  [[nodiscard]] double duration() const { return m_frames / m_fps; }
  [[nodiscard]] bool playing() const { return m_timer.isActive(); }
  [[nodiscard]] bool loop() const { return m_loop; }
  [[nodiscard]] QObject* owner() const { return m_owner; }
  [[nodiscard]] const QString& label() const { return m_label; }

  /// Gives the timeline to `owner` with its clip (`frames` at `fps`; either <= 0 keeps the current one).
  /// The time is kept when it still lies in the clip.
  void claim(QObject* owner, const QString& label, int frames = 0, double fps = 0.0);
  /// `owner` gives the timeline back: playback stops and it returns to rest (1 s at 24 fps, at the
  /// start). Nothing happens when another owns it.
  void release(QObject* owner);
  /// Clamped to [0, duration()].
  void setTime(double seconds);
  void setFrame(int frame);
  /// Moves by whole frames (wraps when looping).
  void step(int frames);
  /// At least 1; the time is clamped into the new length.
  void setFrames(int frames);
  /// In [1, 240].
  void setFps(double fps);
  void setLoop(bool on);
  void setPlaying(bool on);
  void togglePlaying() { setPlaying(!playing()); }
  /// Moves the clock on by `seconds` as playback does: wraps when looping, else stops at the end.
  void advance(double seconds);

 signals:
  void timeChanged(double seconds);
  /// frames, fps or the owner changed.
  void rangeChanged();
  void playingChanged(bool playing);
  void loopChanged(bool on);
  /// The timeline has a new owner (nullptr when released).
  void claimed(QObject* owner);

 private:
  static constexpr int kRestFrames = 24;  // the range with nothing to play (1 s)
  static constexpr double kRestFps = 24.0;
  double m_time = 0.0;
  int m_frames = kRestFrames;
  double m_fps = kRestFps;
  bool m_loop = true;
  QPointer<QObject> m_owner;
  QString m_label;
  QTimer m_timer;
  QElapsedTimer m_clock;
};

}  // namespace mien::widgets
