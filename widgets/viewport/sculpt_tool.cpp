#include "widgets/viewport/sculpt_tool.h"

#include "widgets/viewport/viewport.h"

#include <QMouseEvent>
#include <QPainter>

namespace mien::widgets {

SculptTool::SculptTool(QObject* parent) : ViewportTool(parent) {}

QString SculptTool::name() const { return tr("Sculpt expression"); }

QString SculptTool::hint() const {
  return tr("Drag a point of the head (or of the selection) to shape the expression; the circle is the region that follows");
}

void SculptTool::setRadius(double radius) {
  m_radius = radius;
  emit changed();
}

void SculptTool::mousePress(Viewport& view, QMouseEvent& e) {
  m_part = -1;
  if (e.button() != Qt::LeftButton) return;
  if (m_view && &view != m_view) {
    emit refused(tr("Sculpt in the template view"));
    return;
  }
  const auto hit = view.pick(e.position().toPoint());
  if (!hit || hit->first != 0) {
    emit refused(tr("Press on the head"));
    return;
  }
  m_part = hit->first;
  m_anchor = view.scene().meshes[static_cast<size_t>(m_part)].positions.row(hit->second).transpose();
  m_press = e.position().toPoint();
  emit started(hit->first, hit->second);
}

void SculptTool::mouseMove(Viewport& view, QMouseEvent& e) {
  m_hover = e.position().toPoint();
  m_hovering = true;
  if (m_part >= 0 && (e.buttons() & Qt::LeftButton)) {
    // The offset in the view plane through the grabbed point: the camera's right and up axes.
    const QMatrix4x4 v = view.camera().view();
    const Vec3 right(v(0, 0), v(0, 1), v(0, 2)), up(v(1, 0), v(1, 1), v(1, 2));
    const double k = view.worldPerPixel(m_anchor);
    const QPoint d = m_hover - m_press;
    emit dragged(k * (d.x() * right - d.y() * up));
  }
  view.update();
}

void SculptTool::mouseRelease(Viewport& view, QMouseEvent& e) {
  if (e.button() != Qt::LeftButton || m_part < 0) return;
  m_part = -1;
  emit finished();
  view.update();
}

void SculptTool::leave(Viewport& view) {
  m_hovering = false;
  view.update();
}

void SculptTool::paintOverlay(Viewport& view, QPainter& painter) {
  if (!m_hovering || (m_view && &view != m_view)) return;
  const QPoint at = m_part >= 0 ? m_press : m_hover;
  const auto hit = m_part >= 0 ? std::optional<Vec3>(m_anchor) : std::optional<Vec3>();
  const Vec3 where = hit ? *hit : Vec3(view.camera().target().x(), view.camera().target().y(), view.camera().target().z());
  const double pixels = m_radius / std::max(view.worldPerPixel(where), 1e-12);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(QColor(255, 170, 60), 1.5));
  painter.setBrush(Qt::NoBrush);
  painter.drawEllipse(QPointF(at), pixels, pixels);
}

}  // namespace mien::widgets
