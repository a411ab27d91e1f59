#pragma once
/// \file
/// The viewport's active tool. Navigation (Alt + mouse, middle mouse, the wheel) always belongs to
/// the viewport; every other mouse and key event goes to the one active tool, so selection, landmark
/// picking, painting and posing live in their own classes and the viewport stays small.

#include <QObject>
#include <QPointF>
#include <QString>

#include <algorithm>
#include <cmath>

class QKeyEvent;
class QMouseEvent;
class QPainter;

namespace mien::widgets {

class Viewport;

/// How near, in pixels, the pointer must come to a drawn handle (a ring, an outline) to take it.
constexpr double kPickPixels = 7.0;

/// Pixels from `p` to the segment a–b (for picking drawn handles: rings, outlines).
inline double distanceToSegment(const QPointF& p, const QPointF& a, const QPointF& b) {
  const QPointF ab = b - a;
  const double len2 = QPointF::dotProduct(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  const QPointF q = a + t * ab;
  return std::hypot(p.x() - q.x(), p.y() - q.y());
}

class ViewportTool : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;
  /// Shown in the status bar ("Select vertices").
  [[nodiscard]] virtual QString name() const = 0;
  /// One line on how to use it, shown in the status bar while the tool is active.
  [[nodiscard]] virtual QString hint() const { return {}; }
  /// Left-button press, move (with or without a button: hover too) and release, without Alt.
  virtual void mousePress(Viewport& view, QMouseEvent& e) {
    (void)view;
    (void)e;
  }
  virtual void mouseMove(Viewport& view, QMouseEvent& e) {
    (void)view;
    (void)e;
  }
  virtual void mouseRelease(Viewport& view, QMouseEvent& e) {
    (void)view;
    (void)e;
  }
  /// A key the viewport does not use itself; return true when handled.
  virtual bool keyPress(Viewport& view, QKeyEvent& e) {
    (void)view;
    (void)e;
    return false;
  }
  /// Draws over the 3-D picture (a brush circle, a rubber band).
  virtual void paintOverlay(Viewport& view, QPainter& painter) {
    (void)view;
    (void)painter;
  }
  /// The pointer left the viewport.
  virtual void leave(Viewport& view) { (void)view; }

 signals:
  /// The hint or overlay changed (the brush radius): repaint and refresh the status bar.
  void changed();
};

}  // namespace mien::widgets
