#include "widgets/viewport/pose_tool.h"

#include "widgets/viewport/viewport.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPolygonF>

#include <cmath>
#include <numbers>

namespace mien::widgets {

namespace {
constexpr int kPoseRingPoints = 64;
const QColor kRingColours[3] = {QColor(230, 70, 60), QColor(80, 200, 80), QColor(70, 130, 240)};

// Two unit vectors spanning the plane normal to `axis`.
void planeOf(const Vec3& axis, Vec3& u, Vec3& v) {
  u = axis.unitOrthogonal();
  v = axis.cross(u).normalized();
}

}  // namespace

PoseTool::PoseTool(QObject* parent) : ViewportTool(parent) {}

QString PoseTool::name() const { return tr("Pose bones"); }

QString PoseTool::hint() const {
  return tr("Select a joint in the Bones panel, then drag a ring around it to turn it (red X, green Y, blue Z)");
}

std::vector<QPointF> PoseTool::ringOnScreen(const Viewport& view, int ring) const {
  const std::optional<PoseGizmo> g = m_gizmo ? m_gizmo(view) : m_pressed;
  std::vector<QPointF> out;
  if (!g || ring < 0 || ring > 2) return out;
  Vec3 u, v;
  planeOf(g->axes[static_cast<size_t>(ring)], u, v);
  for (int i = 0; i <= kPoseRingPoints; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kPoseRingPoints;
    out.push_back(view.project(g->centre + g->radius * (std::cos(a) * u + std::sin(a) * v)));
  }
  return out;
}

int PoseTool::ringAt(const Viewport& view, const QPointF& pixel) const {
  int best = -1;
  double bestDistance = kPickPixels;
  for (int r = 0; r < 3; ++r) {
    const std::vector<QPointF> pts = ringOnScreen(view, r);
    for (size_t i = 1; i < pts.size(); ++i)
      if (const double d = distanceToSegment(pixel, pts[i - 1], pts[i]); d < bestDistance) {
        bestDistance = d;
        best = r;
      }
  }
  return best;
}

double PoseTool::screenAngle(const Viewport& view, const QPointF& pixel) const {
  const QPointF c = view.project(m_pressed->centre);
  return std::atan2(-(pixel.y() - c.y()), pixel.x() - c.x());  // counter-clockwise, y up
}

void PoseTool::mousePress(Viewport& view, QMouseEvent& e) {
  if (e.button() != Qt::LeftButton) return;
  const std::optional<PoseGizmo> g = m_gizmo ? m_gizmo(view) : std::nullopt;
  if (!g) {
    emit refused(tr("Select a joint in the Bones panel, with the rig shown in the template view"));
    return;
  }
  const int ring = ringAt(view, e.position());
  if (ring < 0) return;
  m_pressed = g;
  m_axis = ring;
  const QVector3D eye = view.camera().eye();
  const Vec3 toEye = Vec3(eye.x(), eye.y(), eye.z()) - g->centre;
  m_sign = g->axes[static_cast<size_t>(ring)].dot(toEye) >= 0.0 ? 1.0 : -1.0;
  m_lastAngle = screenAngle(view, e.position());
  m_turned = 0.0;
  emit started(ring);
  emit changed();
}

void PoseTool::mouseMove(Viewport& view, QMouseEvent& e) {
  if (m_axis < 0) {
    const int hover = m_gizmo && m_gizmo(view) ? ringAt(view, e.position()) : -1;
    if (hover != m_hover) {
      m_hover = hover;
      emit changed();
    }
    return;
  }
  const double a = screenAngle(view, e.position());
  double step = a - m_lastAngle;  // unwrapped, so a drag can go round more than once
  if (step > std::numbers::pi) step -= 2.0 * std::numbers::pi;
  if (step < -std::numbers::pi) step += 2.0 * std::numbers::pi;
  m_lastAngle = a;
  m_turned += step;
  emit dragged(m_axis, m_sign * m_turned * 180.0 / std::numbers::pi);
}

void PoseTool::mouseRelease(Viewport& view, QMouseEvent& e) {
  (void)view;
  (void)e;
  if (m_axis < 0) return;
  const int axis = m_axis;
  m_axis = -1;
  m_pressed.reset();
  emit finished(axis);
  emit changed();
}

void PoseTool::leave(Viewport& view) {
  (void)view;
  if (m_hover >= 0) {
    m_hover = -1;
    emit changed();
  }
}

void PoseTool::paintOverlay(Viewport& view, QPainter& painter) {
  if (!m_gizmo || !m_gizmo(view)) return;
  painter.setRenderHint(QPainter::Antialiasing);
  for (int r = 0; r < 3; ++r) {
    const std::vector<QPointF> pts = ringOnScreen(view, r);
    const bool lit = r == m_axis || (m_axis < 0 && r == m_hover);
    QColor c = kRingColours[r];
    if (!lit && m_axis >= 0) c.setAlpha(90);
    painter.setPen(QPen(c, lit ? 3.5 : 2.0));
    painter.setBrush(Qt::NoBrush);
    painter.drawPolyline(QPolygonF(QList<QPointF>(pts.begin(), pts.end())));
  }
}

}  // namespace mien::widgets
