#pragma once
/// \file
/// Sculpting an expression by handles (core/anim/handle_deform.h), driven by the Expressions panel:
/// press on the head to grab the vertex under the pointer (or, when it is selected, all the selected
/// vertices) and drag: the grabbed vertices follow the pointer in the view plane and the surface within
/// the panel's radius follows smoothly; release to keep the edit (one undo step). The radius is drawn
/// around the pointer.

#include "core/base/types.h"
#include "widgets/viewport/tool.h"

#include <QPoint>

namespace mien::widgets {

class SculptTool : public ViewportTool {
  Q_OBJECT
 public:
  explicit SculptTool(QObject* parent = nullptr);
  [[nodiscard]] QString name() const override;
  [[nodiscard]] QString hint() const override;
  /// The world radius of the region that follows (drawn as a circle at the pointer).
  void setRadius(double radius);
  [[nodiscard]] double radius() const { return m_radius; }
  /// The view the panel edits (presses in other views are refused).
  void setView(const Viewport* view) { m_view = view; }
  void mousePress(Viewport& view, QMouseEvent& e) override;
  void mouseMove(Viewport& view, QMouseEvent& e) override;
  void mouseRelease(Viewport& view, QMouseEvent& e) override;
  void paintOverlay(Viewport& view, QPainter& painter) override;
  void leave(Viewport& view) override;
  [[nodiscard]] bool dragging() const { return m_part >= 0; }

 signals:
  /// A drag started at vertex `vertex` of mesh `part` of the view's scene.
  void started(int part, int vertex);
  /// The pointer has moved the grabbed vertices by this offset (world units, in the view plane).
  void dragged(const Vec3& offset);
  void finished();
  /// A press found nothing to grab (`why` says what to do).
  void refused(const QString& why);

 private:
  const Viewport* m_view = nullptr;
  double m_radius = 1.0;
  int m_part = -1;
  Vec3 m_anchor = Vec3::Zero();
  QPoint m_press, m_hover;
  bool m_hovering = false;
};

}  // namespace mien::widgets
