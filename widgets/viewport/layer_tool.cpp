#include "widgets/viewport/layer_tool.h"

#include "widgets/viewport/viewport.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPolygonF>

#include <cmath>
#include <numbers>

namespace mien::widgets {

namespace {
constexpr int kLayerRingPoints = 72;
constexpr double kRingRadius = 1.35;  // of the square's larger half-extent

}  // namespace

LayerTool::LayerTool(QObject* parent) : ViewportTool(parent) {}

QString LayerTool::name() const { return tr("Move pattern layer"); }

QString LayerTool::hint() const {
  return tr(
      "Drag inside the Detail region's square to move its pattern layer, the ring to turn it, a corner to scale it "
      "(Shift turns, Ctrl scales)");
}

std::optional<LayerGizmo> LayerTool::gizmo(const Viewport& view) const { return m_gizmo ? m_gizmo(view) : std::nullopt; }

std::vector<QPointF> LayerTool::squareOnScreen(const Viewport& view) const {
  const std::optional<LayerGizmo> g = m_pressed ? m_pressed : gizmo(view);
  if (!g) return {};
  return {view.project(g->centre - g->axisX - g->axisY), view.project(g->centre + g->axisX - g->axisY),
          view.project(g->centre + g->axisX + g->axisY), view.project(g->centre - g->axisX + g->axisY)};
}

std::vector<QPointF> LayerTool::ringOnScreen(const Viewport& view) const {
  const std::optional<LayerGizmo> g = m_pressed ? m_pressed : gizmo(view);
  std::vector<QPointF> out;
  if (!g) return out;
  const double r = kRingRadius * std::max(g->axisX.norm(), g->axisY.norm());
  const Vec3 u = g->axisX.normalized(), v = g->axisY.normalized();
  for (int i = 0; i <= kLayerRingPoints; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kLayerRingPoints;
    out.push_back(view.project(g->centre + r * (std::cos(a) * u + std::sin(a) * v)));
  }
  return out;
}

LayerTool::Mode LayerTool::modeAt(const Viewport& view, const QPointF& pixel, Qt::KeyboardModifiers modifiers) const {
  const std::vector<QPointF> square = squareOnScreen(view);
  if (square.empty()) return Mode::None;
  if (modifiers & Qt::ShiftModifier) return Mode::Turn;
  if (modifiers & Qt::ControlModifier) return Mode::Scale;
  for (const QPointF& c : square)
    if (std::hypot(pixel.x() - c.x(), pixel.y() - c.y()) < kPickPixels + 2.0) return Mode::Scale;
  const std::vector<QPointF> ring = ringOnScreen(view);
  for (size_t i = 1; i < ring.size(); ++i)
    if (distanceToSegment(pixel, ring[i - 1], ring[i]) < kPickPixels) return Mode::Turn;
  if (QPolygonF(QList<QPointF>(square.begin(), square.end())).containsPoint(pixel, Qt::OddEvenFill)) return Mode::Move;
  return Mode::None;
}

void LayerTool::mousePress(Viewport& view, QMouseEvent& e) {
  if (e.button() != Qt::LeftButton) return;
  const std::optional<LayerGizmo> g = gizmo(view);
  if (!g) {
    emit refused(tr("Choose a region in the Detail panel, with the panel shown, to move its pattern layer"));
    return;
  }
  const Mode mode = modeAt(view, e.position(), e.modifiers());
  if (mode == Mode::None) return;
  m_pressed = g;
  m_mode = mode;
  m_from = e.position();
  const QPointF c = view.project(g->centre);
  m_lastAngle = std::atan2(-(m_from.y() - c.y()), m_from.x() - c.x());
  m_turned = 0.0;
  // Counter-clockwise on the screen is counter-clockwise about the normal when it points at the viewer.
  const QVector3D eyeQ = view.camera().eye();
  const Vec3 toEye = view.camera().orthographic()
                         ? Vec3(eyeQ.x() - view.camera().target().x(), eyeQ.y() - view.camera().target().y(),
                                eyeQ.z() - view.camera().target().z())
                         : Vec3(Vec3(eyeQ.x(), eyeQ.y(), eyeQ.z()) - g->centre);
  m_sign = g->normal.dot(toEye) >= 0.0 ? 1.0 : -1.0;
  emit started(mode);
}

void LayerTool::mouseMove(Viewport& view, QMouseEvent& e) {
  if (!m_pressed || m_mode == Mode::None) {
    const Mode hover = modeAt(view, e.position(), e.modifiers());
    if (hover != m_hover) {
      m_hover = hover;
      view.update();
    }
    return;
  }
  const LayerGizmo& g = *m_pressed;
  const QPointF c = view.project(g.centre);
  double dx = 0.0, dy = 0.0, degrees = 0.0, ratio = 1.0;
  if (m_mode == Mode::Move) {
    // Screen motion back to the layer's units through the projected half-axes.
    const QPointF ax = view.project(g.centre + g.axisX) - c, ay = view.project(g.centre + g.axisY) - c;
    const double det = ax.x() * ay.y() - ax.y() * ay.x();
    if (std::abs(det) < 1e-9) return;  // the layer seen edge-on
    const QPointF d = e.position() - m_from;
    dx = (d.x() * ay.y() - d.y() * ay.x()) / det;
    dy = (ax.x() * d.y() - ax.y() * d.x()) / det;
  } else if (m_mode == Mode::Turn) {
    const double a = std::atan2(-(e.position().y() - c.y()), e.position().x() - c.x());
    double step = a - m_lastAngle;
    if (step > std::numbers::pi) step -= 2.0 * std::numbers::pi;
    if (step < -std::numbers::pi) step += 2.0 * std::numbers::pi;
    m_lastAngle = a;
    m_turned += step;
    degrees = m_sign * m_turned * 180.0 / std::numbers::pi;
  } else {
    const double from = std::hypot(m_from.x() - c.x(), m_from.y() - c.y());
    const double to = std::hypot(e.position().x() - c.x(), e.position().y() - c.y());
    if (from < 1.0) return;
    ratio = std::clamp(to / from, 0.05, 20.0);
  }
  emit dragged(m_mode, dx, dy, degrees, ratio);
  view.update();
}

void LayerTool::mouseRelease(Viewport& view, QMouseEvent& e) {
  if (e.button() != Qt::LeftButton || !m_pressed) return;
  m_pressed.reset();
  m_mode = Mode::None;
  emit finished();
  view.update();
}

void LayerTool::leave(Viewport& view) {
  m_hover = Mode::None;
  view.update();
}

void LayerTool::paintOverlay(Viewport& view, QPainter& painter) {
  const std::optional<LayerGizmo> g = gizmo(view);  // as it is now: it follows the drag
  if (!g) return;
  painter.setRenderHint(QPainter::Antialiasing);
  const Mode lit = m_mode != Mode::None ? m_mode : m_hover;
  const QPointF c = view.project(g->centre);
  const std::vector<QPointF> sq = {view.project(g->centre - g->axisX - g->axisY), view.project(g->centre + g->axisX - g->axisY),
                                   view.project(g->centre + g->axisX + g->axisY), view.project(g->centre - g->axisX + g->axisY)};
  painter.setPen(QPen(lit == Mode::Move ? QColor(255, 230, 120) : QColor(240, 240, 240, 220), lit == Mode::Move ? 2.0 : 1.3));
  painter.setBrush(QColor(255, 255, 255, lit == Mode::Move ? 30 : 12));
  painter.drawPolygon(QPolygonF(QList<QPointF>(sq.begin(), sq.end())));
  painter.setPen(QPen(QColor(230, 70, 60), 2.0));
  painter.drawLine(c, view.project(g->centre + g->axisX));
  painter.setPen(QPen(QColor(80, 200, 80), 2.0));
  painter.drawLine(c, view.project(g->centre + g->axisY));
  const double r = kRingRadius * std::max(g->axisX.norm(), g->axisY.norm());
  const Vec3 u = g->axisX.normalized(), v = g->axisY.normalized();
  QPolygonF ring;
  for (int i = 0; i <= kLayerRingPoints; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kLayerRingPoints;
    ring << view.project(g->centre + r * (std::cos(a) * u + std::sin(a) * v));
  }
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(lit == Mode::Turn ? QColor(255, 230, 120) : QColor(120, 170, 255, 220), lit == Mode::Turn ? 2.5 : 1.5));
  painter.drawPolyline(ring);
  painter.setPen(QPen(QColor(20, 20, 20), 1.0));
  painter.setBrush(lit == Mode::Scale ? QColor(255, 230, 120) : QColor(240, 240, 240));
  for (const QPointF& p : sq) painter.drawRect(QRectF(p - QPointF(4, 4), QSizeF(8, 8)));
}

}  // namespace mien::widgets
