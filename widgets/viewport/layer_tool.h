#pragma once
/// \file
/// The pattern layer's gizmo (Lin 2011 §2.3: "moving the layer refines the location"): the
/// Detail panel's current region shows its layer as a square on the skin (red x, green y axis) with a
/// ring around it and a handle at each corner. Drag inside the square to move the layer, drag the ring
/// to turn it about the region's normal, drag a corner to scale it; Shift+drag turns and Ctrl+drag
/// scales from anywhere. The panel's layer fields follow; each drag is one undo step.
///
/// A move is measured in the layer's own units: the screen motion is taken back through the projection
/// of the layer's two half-axes (exact in an orthographic view, to first order in a perspective one).
/// A turn is the pointer's angle around the square's projected centre, counter-clockwise seen from
/// outside the skin; a scale is the ratio of the pointer's distances from that centre.

#include "core/base/types.h"
#include "widgets/viewport/tool.h"

#include <QPointF>

#include <functional>
#include <optional>
#include <vector>

namespace mien::widgets {

/// Where the layer's square is, in world units.
struct LayerGizmo {
  Vec3 centre = Vec3::Zero();  ///< the pattern's origin (x = y = 0)
  Vec3 axisX = Vec3::UnitX();  ///< half the square along x (world length = the layer's half-width)
  Vec3 axisY = Vec3::UnitY();
  Vec3 normal = Vec3::UnitZ();  ///< out of the skin
};

class LayerTool : public ViewportTool {
  Q_OBJECT
 public:
  enum class Mode { None, Move, Turn, Scale };
  /// The gizmo for a view, or nothing (no region, the Detail panel hidden, another view).
  using GizmoFn = std::function<std::optional<LayerGizmo>(const Viewport&)>;
  explicit LayerTool(QObject* parent = nullptr);
  void setGizmo(GizmoFn gizmo) { m_gizmo = std::move(gizmo); }
  [[nodiscard]] QString name() const override;
  [[nodiscard]] QString hint() const override;
  void mousePress(Viewport& view, QMouseEvent& e) override;
  void mouseMove(Viewport& view, QMouseEvent& e) override;
  void mouseRelease(Viewport& view, QMouseEvent& e) override;
  void paintOverlay(Viewport& view, QPainter& painter) override;
  void leave(Viewport& view) override;
  /// What a press at `pixel` with `modifiers` would do.
  [[nodiscard]] Mode modeAt(const Viewport& view, const QPointF& pixel, Qt::KeyboardModifiers modifiers) const;
  /// The square's corners and the ring on the screen.
  [[nodiscard]] std::vector<QPointF> squareOnScreen(const Viewport& view) const;
  [[nodiscard]] std::vector<QPointF> ringOnScreen(const Viewport& view) const;

 signals:
  void started(LayerTool::Mode mode);
  /// Since the press: moved by (dx, dy) layer units, turned by `degrees`, scaled by `ratio`.
  void dragged(LayerTool::Mode mode, double dx, double dy, double degrees, double ratio);
  void finished();
  /// A press found no layer (`why` says what to do).
  void refused(const QString& why);

 private:
  [[nodiscard]] std::optional<LayerGizmo> gizmo(const Viewport& view) const;
  GizmoFn m_gizmo;
  std::optional<LayerGizmo> m_pressed;
  Mode m_mode = Mode::None, m_hover = Mode::None;
  QPointF m_from;
  double m_lastAngle = 0.0, m_turned = 0.0, m_sign = 1.0;
};

}  // namespace mien::widgets
