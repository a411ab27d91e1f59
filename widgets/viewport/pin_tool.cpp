#include "widgets/viewport/pin_tool.h"

#include "widgets/document/document.h"
#include "widgets/viewport/viewport.h"

#include <QMouseEvent>
#include <QPainter>

#include <limits>

namespace mien::widgets {

PinTool::PinTool(Document* doc, QObject* parent) : ViewportTool(parent), m_doc(doc) {}

QString PinTool::name() const { return tr("Fix correspondence"); }

QString PinTool::hint() const {
  return tr("In the target view: drag a point of the fit to where it belongs; Ctrl+click a pin to remove it");
}

std::optional<Vec3> PinTool::surfaceAt(Viewport& view, const QPoint& pixel) {
  const auto hit = view.pickSurface(pixel);
  if (!hit || hit->part != 0) return std::nullopt;
  return hit->position;
}

void PinTool::mousePress(Viewport& view, QMouseEvent& e) {
  m_vertex = -1;
  if (e.button() != Qt::LeftButton) return;
  const Project& p = m_doc->project();
  if (view.role() != "target") {
    emit refused(tr("Fix the correspondence in the target view"));
    return;
  }
  if (!p.fitIsCurrent()) {
    emit refused(tr("Fit first (Correspondence panel)"));
    return;
  }
  const QPointF at = e.position();
  if (e.modifiers() & Qt::ControlModifier) {
    for (const FitPin& pin : p.fitPins)
      if (QLineF(view.project(pin.position), at).length() < 8.0) {
        emit pinRemoved(pin.vertex);
        return;
      }
    return;
  }
  const auto point = surfaceAt(view, at.toPoint());
  if (!point) {
    emit refused(tr("Press on the surface"));
    return;
  }
  // The fitted vertex nearest the point pressed.
  const FitResult& r = *p.fit.result;
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < r.fitted.rows(); ++i) {
    if (!r.mask[static_cast<size_t>(i)]) continue;
    const double d = (Vec3(r.fitted.row(i).transpose()) - *point).squaredNorm();
    if (d < best) {
      best = d;
      m_vertex = static_cast<int>(i);
    }
  }
  if (m_vertex < 0) return;
  m_from = r.fitted.row(m_vertex).transpose();
  m_to = m_from;
  emit changed();
}

void PinTool::mouseMove(Viewport& view, QMouseEvent& e) {
  if (m_vertex < 0 || !(e.buttons() & Qt::LeftButton)) return;
  if (const auto point = surfaceAt(view, e.position().toPoint())) {
    m_to = *point;
    view.update();
  }
}

void PinTool::mouseRelease(Viewport& view, QMouseEvent& e) {
  if (e.button() != Qt::LeftButton || m_vertex < 0) return;
  const int vertex = m_vertex;
  m_vertex = -1;
  view.update();
  emit changed();
  // A click without a drag pins the vertex where it is (holds it through later re-fits).
  emit pinDropped(vertex, m_to.x(), m_to.y(), m_to.z());
}

void PinTool::paintOverlay(Viewport& view, QPainter& painter) {
  if (view.role() != "target") return;
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(QColor(20, 20, 20), 1.5));
  painter.setBrush(QColor(255, 120, 40));
  for (const FitPin& pin : m_doc->project().fitPins) {
    const QPointF c = view.project(pin.position);
    painter.drawRect(QRectF(c.x() - 4, c.y() - 4, 8, 8));
  }
  if (m_vertex < 0) return;
  const QPointF a = view.project(m_from), b = view.project(m_to);
  painter.setPen(QPen(QColor(255, 200, 40), 2.0, Qt::DashLine));
  painter.drawLine(a, b);
  painter.setBrush(QColor(255, 200, 40));
  painter.drawEllipse(b, 5.0, 5.0);
}

}  // namespace mien::widgets
