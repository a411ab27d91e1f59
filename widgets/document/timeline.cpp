#include "widgets/document/timeline.h"

#include <algorithm>
#include <cmath>

namespace mien::widgets {

Timeline::Timeline(QObject* parent) : QObject(parent) {
  m_timer.setInterval(16);
  connect(&m_timer, &QTimer::timeout, this, [this] {
    const double elapsed = static_cast<double>(m_clock.restart()) / 1000.0;
    advance(std::min(elapsed, 0.25));  // after a long stall, a quarter second at most
  });
}

int Timeline::frame() const { return std::clamp(static_cast<int>(std::floor(m_time * m_fps + 1e-9)), 0, m_frames); }

void Timeline::claim(QObject* owner, const QString& label, int frames, double fps) {
  const bool changedOwner = owner != m_owner;
  m_owner = owner;
  m_label = label;
  if (changedOwner) setPlaying(false);
  if (fps > 0.0) m_fps = std::clamp(fps, 1.0, 240.0);
  if (frames > 0) m_frames = frames;
  emit rangeChanged();
  if (changedOwner) emit claimed(owner);
  setTime(m_time);
}

void Timeline::release(QObject* owner) {
  if (!m_owner || owner != m_owner) return;
  setPlaying(false);
  m_owner = nullptr;
  m_label.clear();
  // Back to rest, as a window opened now shows it: nothing to play, at the start.
  m_frames = kRestFrames;
  m_fps = kRestFps;
  emit rangeChanged();
  emit claimed(nullptr);
  setTime(0.0);
}

void Timeline::setTime(double seconds) {
  const double t = std::isfinite(seconds) ? std::clamp(seconds, 0.0, duration()) : 0.0;
  if (t == m_time) return;
  m_time = t;
  emit timeChanged(m_time);
}

void Timeline::setFrame(int f) { setTime(std::clamp(f, 0, m_frames) / m_fps); }

void Timeline::step(int frames) {
  int f = frame() + frames;
  if (m_loop) f = ((f % (m_frames + 1)) + (m_frames + 1)) % (m_frames + 1);
  setFrame(f);
}

void Timeline::setFrames(int frames) {
  frames = std::max(frames, 1);
  if (frames == m_frames) return;
  m_frames = frames;
  emit rangeChanged();
  setTime(m_time);
}

void Timeline::setFps(double fps) {
  fps = std::clamp(std::isfinite(fps) ? fps : 24.0, 1.0, 240.0);
  if (fps == m_fps) return;
  m_fps = fps;
  emit rangeChanged();
  setTime(m_time);
}

void Timeline::setLoop(bool on) {
  if (on == m_loop) return;
  m_loop = on;
  emit loopChanged(on);
}

void Timeline::setPlaying(bool on) {
  if (on == playing()) return;
  if (on) {
    if (!m_loop && m_time >= duration()) setTime(0.0);  // Play at the end starts over
    m_clock.start();
    m_timer.start();
  } else {
    m_timer.stop();
  }
  emit playingChanged(on);
}

void Timeline::advance(double seconds) {
  if (!(seconds > 0.0)) return;
  const double d = duration();
  double t = m_time + seconds;
  if (t > d) {
    if (m_loop) {
      t = std::fmod(t, d);
    } else {
      setTime(d);
      setPlaying(false);
      return;
    }
  }
  setTime(t);
}

}  // namespace mien::widgets
