#pragma once
/// \file
/// Posing by hand: three rings around the joint selected in the Bones panel, one per turn
/// slider (red X, green Y, blue Z). Drag a ring to turn the joint about that ring's axis; the panel's
/// slider follows, and the preview deforms as it does from the slider.
///
/// The rings are gimbal rings: the panel turns a joint by q = Ry(y)·Rx(x)·Rz(z) in its bind frame, so
/// the Y ring lies in the bind frame, the X ring turned by the Y angle, the Z ring by both. Dragging
/// ring i changes angle i alone and turns the joint exactly about the axis that ring shows.
/// The drag angle is the pointer's angle around the joint's projected centre; it is counted
/// counter-clockwise when the axis points toward the viewer, clockwise when it points away.

#include "core/base/types.h"
#include "widgets/viewport/tool.h"

#include <QPointF>

#include <array>
#include <functional>
#include <optional>

namespace mien::widgets {

/// Where the rings are: in world units.
struct PoseGizmo {
  Vec3 centre = Vec3::Zero();
  std::array<Vec3, 3> axes = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};  ///< unit, of the X, Y and Z rings
  double radius = 1.0;
};

class PoseTool : public ViewportTool {
  Q_OBJECT
 public:
  /// The gizmo for a view, or nothing (no rig, no joint selected, another view).
  using GizmoFn = std::function<std::optional<PoseGizmo>(const Viewport&)>;
  explicit PoseTool(QObject* parent = nullptr);
  void setGizmo(GizmoFn gizmo) { m_gizmo = std::move(gizmo); }
  [[nodiscard]] QString name() const override;
  [[nodiscard]] QString hint() const override;
  void mousePress(Viewport& view, QMouseEvent& e) override;
  void mouseMove(Viewport& view, QMouseEvent& e) override;
  void mouseRelease(Viewport& view, QMouseEvent& e) override;
  void paintOverlay(Viewport& view, QPainter& painter) override;
  void leave(Viewport& view) override;
  /// The ring (0..2) within a few pixels of `pixel` in `view`, or -1.
  [[nodiscard]] int ringAt(const Viewport& view, const QPointF& pixel) const;
  /// A ring's points on the screen (closed polyline).
  [[nodiscard]] std::vector<QPointF> ringOnScreen(const Viewport& view, int ring) const;
  [[nodiscard]] int active() const { return m_axis; }

 signals:
  /// A drag on ring `axis` started.
  void started(int axis);
  /// The pointer has turned `degrees` about the ring's axis since the drag started.
  void dragged(int axis, double degrees);
  void finished(int axis);
  /// A press found no ring (`why` says what to do).
  void refused(const QString& why);

 private:
  [[nodiscard]] double screenAngle(const Viewport& view, const QPointF& pixel) const;
  GizmoFn m_gizmo;
  std::optional<PoseGizmo> m_pressed;  // the gizmo as it was at the press
  int m_axis = -1, m_hover = -1;
  double m_lastAngle = 0.0, m_turned = 0.0, m_sign = 1.0;
};

}  // namespace mien::widgets
