#pragma once
/// \file
/// The Timeline panel: the controls of the shared clock (widgets/document/timeline.h). Play or
/// pause (Space anywhere in the window), to the start (Home), a frame back or on (comma, period), a
/// scrub bar over the clip's frames, the current frame, the clip's length in frames, its frame rate
/// and Loop; the label says which panel's clip is playing.

#include <QDockWidget>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QSpinBox;
class QToolButton;

namespace mien::widgets {

class Timeline;

class TimelineDock : public QDockWidget {
  Q_OBJECT
 public:
  TimelineDock(Timeline* timeline, QWidget* parent = nullptr);
  [[nodiscard]] QSlider* scrubBar() const { return m_scrub; }
  [[nodiscard]] QToolButton* playButton() const { return m_play; }
  [[nodiscard]] QSpinBox* framesBox() const { return m_frames; }
  [[nodiscard]] QDoubleSpinBox* fpsBox() const { return m_fps; }
  [[nodiscard]] QLabel* ownerLabel() const { return m_owner; }

 private:
  void showRange();
  void showTime();
  Timeline* m_timeline;
  QToolButton *m_start, *m_back, *m_play, *m_forward;
  QSlider* m_scrub;
  QSpinBox* m_frame;
  QSpinBox* m_frames;
  QDoubleSpinBox* m_fps;
  QCheckBox* m_loop;
  QLabel* m_owner;
  QLabel* m_clock;
};

}  // namespace mien::widgets
